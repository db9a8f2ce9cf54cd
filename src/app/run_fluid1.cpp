// The fluid run for D = 1.
#include "app/RunFluidImpl.hpp"
template cesf::app::RunSummary cesf::app::runFluid<1>(const cesf::io::Deck&, const cesf::app::RunOptions&);
