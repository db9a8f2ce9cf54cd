#pragma once
/// \file InitialScalars.hpp
/// \brief Initial values of passive scalars from the deck: background, smooth
/// profile (as exact-enough cell averages), then shaped regions in deck order.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "grid/LevelData.hpp"
#include "io/Deck.hpp"

namespace cesf::setup {

/// A scalar's smooth initial profile φ(x) at a physical point (3-vector).
using Profile = std::function<Real(const std::array<Real, 3>&)>;

/// The profile of `scalar[s]` of the deck: background plus `scalar[s].profile`
/// (gaussian, sine, constant), with the domain `lo`, `hi` for the sine's wavelengths.
Profile makeProfile(const io::Deck& deck, std::size_t s);

/// Average of `f` over the cell [lo, lo + h] by tensor Gauss–Legendre quadrature with
/// three points per direction (exact for polynomials of degree 5, error O(h^6) for
/// smooth f: far below the O(h^2) error of the schemes it initializes).
template <int D>
Real cellAverage(const Profile& f, const std::array<Real, 3>& lo, const std::array<Real, 3>& h);

/// Fills components 0..n-1 of `phi` (one per `[[scalar]]`, in deck order): each cell
/// gets the cell average of its profile, then every `[[region]]` in order replaces
/// the fraction f of the cell covered by its shape: φ := (1 − f) φ + f · value.
template <int D>
void fillInitialScalars(LevelData<D>& phi, const io::Deck& deck);

}  // namespace cesf::setup
