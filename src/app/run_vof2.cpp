// The volume-of-fluid run for D = 2.
#include "app/RunVofImpl.hpp"
template cesf::app::RunSummary cesf::app::runVof<2>(const cesf::io::Deck&, const cesf::app::RunOptions&);
