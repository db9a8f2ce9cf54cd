#pragma once
/// \file CoupledDeck.hpp
/// \brief The deck's `[coupled]` section: phases on one grid (run.physics = "coupled"),
/// posed by the `[riemann]` section — its left material is phase 0, its right one phase 1
/// (a material, "vacuum", or "rigid": a wall at rest), the interface the plane x = x0 —
/// or by two to four `[[coupled.phase]]` entries: a material or "vacuum" with a state,
/// the first filling what the others leave, each later one its `shape`, with
/// `[[coupled.phase.region]]`s of their own state.
///
/// \code
///   [coupled]
///   contact = "stick"     # two solids: "stick" (eq. 132) or "slip" (eq. 131)
///   vof_floor = 1e-7      # ε of eq. (27)
///   velocity_correction = false  # eqs. (50)–(52) on the extended states
///   interface_velocity = "neighbourhood"  # or "cells": where eq. (153) enters (CoupledLevel.hpp)
/// \endcode
/// The phases' schemes are their defaults (the fluid's PPM with the Colella–Glaz solver,
/// the solid's characteristic PLM with its stick solver and corrections).

#include "io/Schema.hpp"

namespace cesf::coupling {

/// Adds `[coupled]` (and run.physics = "coupled") to `s`.
void registerCoupledKeys(io::Schema& s);

}  // namespace cesf::coupling
