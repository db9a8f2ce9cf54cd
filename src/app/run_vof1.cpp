// The volume-of-fluid run for D = 1.
#include "app/RunVofImpl.hpp"
template cesf::app::RunSummary cesf::app::runVof<1>(const cesf::io::Deck&, const cesf::app::RunOptions&);
