// The volume-of-fluid run for D = 3.
#include "app/RunVofImpl.hpp"
template cesf::app::RunSummary cesf::app::runVof<3>(const cesf::io::Deck&, const cesf::app::RunOptions&);
