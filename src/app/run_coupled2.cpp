// The coupled run for D = 2.
#include "app/RunCoupledImpl.hpp"
template cesf::app::RunSummary cesf::app::runCoupled<2>(const cesf::io::Deck&, const cesf::app::RunOptions&);
