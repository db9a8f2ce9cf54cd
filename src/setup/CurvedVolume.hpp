#pragma once
/// \file CurvedVolume.hpp
/// \brief Exact and high-order volumes of a convex polytope (a cell clipped by planes,
/// from ConvexPolytope.hpp) intersected with one curved region: a conic region in 2D
/// (disk, ellipse, strip) and a ball or an infinite circular cylinder in 3D. These are
/// the leaf rules of Shape::fractionEstimate for cells that one curved surface cuts.
///
/// 2D, conicPolygonArea — exact. The polygon is swept along the outer coordinate x; at
/// each x the chord {t : q(x, t) <= 0} = [t-, t+] (q is quadratic in t) is intersected
/// with the polygon's section [L(x), U(x)]. Between breakpoints — the polygon's vertices,
/// the points where t± cross L or U (roots of q(x, L(x)) = 0, q(x, U(x)) = 0) and the
/// roots a < b of the discriminant disc(x) of q in t — the chord length is
/// P(x) + sigma sqrt(disc(x)) / (2 alpha) with P linear and sigma in {0, 1, 2}, whose
/// integral is closed form: with x = a + r (1 - cos theta), r = (b - a)/2,
/// ∫ sqrt(disc) dx = sqrt(-D2) r^2 ∫ sin^2(theta) d theta. Round-off: the decomposition
/// into P and sqrt(disc) loses about log10(R / h) digits when the conic's extent R is
/// much larger than the cell h.
///
/// 3D, roundPolyhedronVolume — adaptive quadrature of exact slice areas. In a frame
/// whose third axis is the cylinder's axis (any axis for a ball) the slice of the
/// polytope at height z is a convex polygon whose vertices move linearly in z between
/// the heights of the polytope's vertices, and the slice of the round region is a disk
/// of radius R (cylinder) or sqrt(R^2 - z^2) (ball); their intersection area A(z) is
/// closed form (triangle and sector pieces per edge). A(z) is analytic between the
/// events where a polygon vertex crosses the circle, a polygon edge is tangent to it,
/// the polygon changes (a vertex height), or the disk vanishes (z = ±R); all are roots
/// of quadratics in z. Each interval between events is integrated by adaptive
/// Gauss–Kronrod (7, 15) in the variable phi of z = p + (r - p) sin^2(phi / 2), which
/// makes the half-integer-power singularities at the events analytic. The returned
/// error estimate is the sum of |K15 - G7| over the accepted intervals: the error of
/// the 7-point rule, a pessimistic estimate of the 15-point result that is returned
/// (not a rigorous bound; in the tests the actual errors are 1e-13 or less where the
/// estimates are 1e-9). Round-off limits: vertex heights within 1e-13 of the height
/// range are merged into one level, tolerances below 1e-13 of the polytope's volume are
/// raised to that floor, and at most 4000 Gauss–Kronrod steps are taken per call.

#include <span>

#include "setup/ConvexPolytope.hpp"

namespace cesf::setup {

/// A conic region q(x) = a00 x0^2 + 2 a01 x0 x1 + a11 x1^2 + b0 x0 + b1 x1 + c <= 0 with
/// a positive semi-definite quadratic part (a convex region: ellipse, strip, parabola
/// interior, half-plane).
struct Conic2 {
  double a00 = 0, a01 = 0, a11 = 0;  ///< quadratic part
  double b0 = 0, b1 = 0;             ///< linear part
  double c = 0;                      ///< constant
};

/// A ball (|x - centre| <= radius) or an infinite circular cylinder (distance to the line
/// through `centre` along the unit vector `axis` <= radius).
struct Round3 {
  bool cylinder = false;          ///< false: ball
  PVec<3> centre{};               ///< ball centre, or a point of the cylinder's axis
  PVec<3> axis{0.0, 0.0, 1.0};    ///< unit axis (cylinder only)
  double radius = 1;              ///< > 0
};

/// A volume with an estimate of its absolute error.
struct VolumeEstimate {
  double volume = 0;    ///< the value
  double error = 0;     ///< estimated absolute error (0 for closed forms)
};

/// Area of the disk of radius r centred at the origin intersected with the convex
/// polygon `poly` (vertices in order, either orientation). Closed form.
double diskPolygonArea(std::span<const PVec<2>> poly, double r);

/// Area of K ∩ {q <= 0} for a convex polygon K (the conic in the same coordinates).
/// Exact up to round-off (see the file comment). A zero quadratic part is a half-plane.
double conicPolygonArea(const ConvexPolytope<2>& K, const Conic2& q);

/// Volume of K ∩ b for a convex polyhedron K (b in the same coordinates), by adaptive
/// quadrature of the exact slice areas to the absolute tolerance `tol` (see the file
/// comment; the estimate is the Gauss–Kronrod one).
VolumeEstimate roundPolyhedronVolume(const ConvexPolytope<3>& K, const Round3& b, double tol);

}  // namespace cesf::setup
