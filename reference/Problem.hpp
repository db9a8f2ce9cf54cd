#pragma once
/// \file Problem.hpp
/// \brief A Riemann problem as a deck poses it ([[material]] and [riemann]), turned into
/// the materials and complete states that solveRiemann takes.

#include "PointState.hpp"
#include "Riemann.hpp"
#include "io/Deck.hpp"

namespace cesf::reference {

/// A posed Riemann problem.
struct ExactProblem {
  MaterialSpec leftMaterial, rightMaterial;
  PointState left, right;   ///< complete states (σ, T, 𝓔 from the models)
  Real x0 = 0;
  RiemannOptions options;

  /// Solves it.
  RiemannSolution solve() const {
    return solveRiemann(leftMaterial, left, rightMaterial, right, x0, options);
  }
};

/// The problem of a validated deck. InputError naming the deck key when a material has
/// no exact wave curve (e.g. stiffened gas) or a state is outside the model.
ExactProblem problemFromDeck(const io::Deck& deck);

}  // namespace cesf::reference
