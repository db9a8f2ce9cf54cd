// The coupled run for D = 1.
#include "app/RunCoupledImpl.hpp"
template cesf::app::RunSummary cesf::app::runCoupled<1>(const cesf::io::Deck&, const cesf::app::RunOptions&);
