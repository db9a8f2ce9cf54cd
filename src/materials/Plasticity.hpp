#pragma once
/// \file Plasticity.hpp
/// \brief The result of the plastic return of eqs. (118)–(120).

#include "core/Real.hpp"
#include "materials/SolidState.hpp"

namespace cesf::materials {

/// Result of ElasticPlasticSolid::plasticReturn.
struct PlasticReturn {
  SolidState state;     ///< the returned state (g, ρ, v, 𝓔 unchanged; Fᵖ, κ updated)
  bool plastic = false; ///< false: the trial state was inside the yield surface and is returned untouched
  Real dZeta = 0;       ///< ∫ζ dt, the plastic (logarithmic) strain increment of eq. (119a)
  int iterations = 0;   ///< Newton iterations used
  Real fTrial = 0;      ///< yield function of the trial state (eq. 118) [GPa]
};

}  // namespace cesf::materials
