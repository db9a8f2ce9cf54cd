// The fluid run for D = 2.
#include "app/RunFluidImpl.hpp"
template cesf::app::RunSummary cesf::app::runFluid<2>(const cesf::io::Deck&, const cesf::app::RunOptions&);
