#pragma once
/// \file VelocityField.hpp
/// \brief Prescribed velocity fields v(x, t) for passive advection (and for the
/// volume-of-fluid tests with prescribed face velocities, paper §3.2, Fig. 5).

#include <array>
#include <functional>
#include <memory>
#include <string>

#include "core/Real.hpp"
#include "core/Registry.hpp"

namespace cesf::advection {

/// A plain description of a prescribed velocity field (the deck maps onto it).
///
/// - kind "uniform": v = value.
/// - kind "rotation": solid-body rotation v = omega x (x - center).
/// - kind "analytic", name "single-vortex": the reversed single vortex on the unit
///   square (LeVeque 1996; Rider & Kothe 1998), stream function
///   psi = sin^2(pi x) sin^2(pi y) / pi * cos(pi t / period), flow in the x-y plane.
/// - kind "analytic", name "deformation": LeVeque's 3D deformation field on the unit
///   cube, u = 2 sin^2(pi x) sin(2 pi y) sin(2 pi z) g, v = -sin(2 pi x) sin^2(pi y)
///   sin(2 pi z) g, w = -sin(2 pi x) sin(2 pi y) sin^2(pi z) g, g = cos(pi t / period).
///   It vanishes on the plane z = 0, so in D < 3 runs it is zero.
/// - kind "analytic", name "shear": the 3D shear flow of Liovic et al. (2006), the single
///   vortex's u = sin^2(pi x) sin(2 pi y) g, v = -sin(2 pi x) sin^2(pi y) g and an axial
///   w = (1 - 2r)^2 g, r = sqrt((x - 1/2)^2 + (y - 1/2)^2), g = cos(pi t / period).
struct VelocitySpec {
  std::string kind = "uniform";
  std::array<Real, 3> value{};
  std::array<Real, 3> center{};
  std::array<Real, 3> omega{};
  std::string name;
  Real period = 1;
};

/// A prescribed velocity field. Physics is 3D: positions and velocities are
/// 3-vectors whatever the grid dimension D (unused coordinates are 0).
class VelocityField {
 public:
  virtual ~VelocityField();

  /// The velocity at point x and time t.
  virtual std::array<Real, 3> at(const std::array<Real, 3>& x, Real t) const = 0;

  /// Face-averaged normal velocity (component d) over the face normal to d whose
  /// lower corner is `faceLo` and whose sizes in the other directions are `h`
  /// (h[d] is ignored; directions >= D are ignored), in a D-dimensional grid.
  ///
  /// Default: D = 1: the point value. D = 2: from the stream function when the field
  /// has one, (psi(end) - psi(start)) / length, so the discrete divergence of the
  /// face velocities of every cell vanishes up to round-off. D = 3: from the vector
  /// potential when the field has one, the circulation of A around the face (Stokes)
  /// divided by its area, each edge integral by 3-point Gauss-Legendre quadrature;
  /// an edge shared by two faces of a cell enters both with opposite signs, so the
  /// discrete divergence again vanishes up to round-off (exact quadrature for the
  /// quadratic potential of a rotation; for trigonometric potentials the average
  /// carries an O(h^6) quadrature error, which does not break the divergence).
  /// Otherwise: the value at the face centre.
  virtual Real faceNormal(int d, const std::array<Real, 3>& faceLo, const std::array<Real, 3>& h, int D,
                          Real t) const;

  /// True when div v = 0 everywhere (all built-in fields are).
  virtual bool divergenceFree() const;
  /// True when v depends on t (face velocities must then be recomputed each step).
  virtual bool timeDependent() const;
  /// True when v(x, t) = timeFactor(t) v(x, 0) with timeFactor(0) = 1: the field's shape
  /// is steady and only its amplitude changes (the reversed vortex and the deformation
  /// flow, g = cos(πt/T)). FaceVelocityCache then evaluates the faces once, at t = 0,
  /// and each later time is one product per face (the face averages are linear in v).
  virtual bool separableInTime() const;
  /// The amplitude g(t) of a field separable in time (1 otherwise).
  virtual Real timeFactor(Real t) const;

  /// Whether the x-y flow has a stream function psi (u = dpsi/dy, v = -dpsi/dx) on
  /// the plane z = 0, used for the face averages of D = 2 grids.
  virtual bool hasStreamFunction() const;
  /// The stream function at x (x[2] = 0 in D = 2 use). Throws LogicError if none.
  virtual Real streamFunction(const std::array<Real, 3>& x, Real t) const;
  /// Whether the field has a vector potential A (v = curl A), used in D = 3.
  virtual bool hasVectorPotential() const;
  /// The vector potential at x. Throws LogicError if none.
  virtual std::array<Real, 3> vectorPotential(const std::array<Real, 3>& x, Real t) const;
};

/// A named analytic field (`kind = "analytic"`, `name = ...`): one line about it and its
/// factory from the period T. A new field is its class and one entry in analyticFields()
/// (VelocityField.cpp).
struct AnalyticFieldEntry {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<VelocityField>(Real period)> make;
};

/// Every analytic field, in the order of the deck reference.
Registry<AnalyticFieldEntry>& analyticFields();

/// Builds the field a spec describes; throws cesf::InputError naming the problem
/// (unknown kind or analytic name, non-positive period).
std::unique_ptr<VelocityField> makeVelocityField(const VelocitySpec& spec);

}  // namespace cesf::advection
