// The coupled run for D = 3.
#include "app/RunCoupledImpl.hpp"
template cesf::app::RunSummary cesf::app::runCoupled<3>(const cesf::io::Deck&, const cesf::app::RunOptions&);
