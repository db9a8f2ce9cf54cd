// The scalar-advection run for D = 2.
#include "app/RunAdvectionImpl.hpp"
template cesf::app::RunSummary cesf::app::runAdvection<2>(const cesf::io::Deck&, const cesf::app::RunOptions&);
