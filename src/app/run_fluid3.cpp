// The fluid run for D = 3.
#include "app/RunFluidImpl.hpp"
template cesf::app::RunSummary cesf::app::runFluid<3>(const cesf::io::Deck&, const cesf::app::RunOptions&);
