// The scalar-advection run for D = 3.
#include "app/RunAdvectionImpl.hpp"
template cesf::app::RunSummary cesf::app::runAdvection<3>(const cesf::io::Deck&, const cesf::app::RunOptions&);
