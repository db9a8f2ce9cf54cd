#pragma once
/// \file VofDeck.hpp
/// \brief The [vof] deck section (run.physics = "vof"): the phases, their initial
/// shapes, the flooring ε of eq. 27, the facet output.

#include "io/Schema.hpp"

namespace cesf::interface {

/// Adds [vof] and its rules to the schema, and "vof" to run.physics.
void registerVofKeys(io::Schema& s);

}  // namespace cesf::interface
