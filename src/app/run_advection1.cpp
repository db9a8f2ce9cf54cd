// The scalar-advection run for D = 1.
#include "app/RunAdvectionImpl.hpp"
template cesf::app::RunSummary cesf::app::runAdvection<1>(const cesf::io::Deck&, const cesf::app::RunOptions&);
