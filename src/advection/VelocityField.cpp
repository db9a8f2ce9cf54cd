#include "advection/VelocityField.hpp"

#include <cmath>
#include <numbers>

#include "core/Error.hpp"

namespace cesf::advection {

using Vec3 = std::array<Real, 3>;

VelocityField::~VelocityField() = default;
bool VelocityField::divergenceFree() const { return true; }
bool VelocityField::timeDependent() const { return false; }
bool VelocityField::separableInTime() const { return false; }
Real VelocityField::timeFactor(Real) const { return 1; }
bool VelocityField::hasStreamFunction() const { return false; }
bool VelocityField::hasVectorPotential() const { return false; }
Real VelocityField::streamFunction(const Vec3&, Real) const {
  throw LogicError("VelocityField::streamFunction: this field has no stream function");
}
Vec3 VelocityField::vectorPotential(const Vec3&, Real) const {
  throw LogicError("VelocityField::vectorPotential: this field has no vector potential");
}

namespace {

/// The integral of A_c along the segment from `p` to `p + len e_c` (direction c) by
/// 3-point Gauss-Legendre quadrature (exact for polynomials of degree <= 5).
Real edgeIntegral(const VelocityField& f, Vec3 p, int c, Real len, Real t) {
  static const Real g = std::sqrt(Real(0.6));
  const Real mid = p[c] + Real(0.5) * len;
  const Real xs[3] = {mid - Real(0.5) * g * len, mid, mid + Real(0.5) * g * len};
  const Real ws[3] = {Real(5) / 18, Real(8) / 18, Real(5) / 18};
  Real s = 0;
  for (int q = 0; q < 3; ++q) {
    p[c] = xs[q];
    s += ws[q] * f.vectorPotential(p, t)[c];
  }
  return s * len;
}

}  // namespace

Real VelocityField::faceNormal(int d, const Vec3& faceLo, const Vec3& h, int D, Real t) const {
  if (D == 1) return at(faceLo, t)[0];
  if (D == 2 && hasStreamFunction()) {
    // u = dpsi/dy, v = -dpsi/dx: the flux through the face is a difference of psi.
    const int e = 1 - d;  // the direction along the face
    Vec3 p1 = faceLo;
    p1[e] += h[e];
    const Real dpsi = streamFunction(p1, t) - streamFunction(faceLo, t);
    return d == 0 ? dpsi / h[e] : -dpsi / h[e];
  }
  if (D == 3 && hasVectorPotential()) {
    // Stokes: the flux through the face is the circulation of A around its edges,
    // walked counter-clockwise seen from +d (e x f = d).
    const int e = (d + 1) % 3, f = (d + 2) % 3;
    Vec3 pe = faceLo, pf = faceLo;
    pe[e] += h[e];  // the corner (e1, f0)
    pf[f] += h[f];  // the corner (e0, f1)
    const Real circ = edgeIntegral(*this, faceLo, e, h[e], t) + edgeIntegral(*this, pe, f, h[f], t) -
                      edgeIntegral(*this, pf, e, h[e], t) - edgeIntegral(*this, faceLo, f, h[f], t);
    return circ / (h[e] * h[f]);
  }
  Vec3 c = faceLo;
  for (int a = 0; a < D; ++a)
    if (a != d) c[a] += Real(0.5) * h[a];
  return at(c, t)[d];
}

namespace {

constexpr Real kPi = std::numbers::pi_v<Real>;

/// v = value everywhere; the face average is the component itself (exact).
class UniformField final : public VelocityField {
 public:
  explicit UniformField(const Vec3& v) : v_(v) {}
  Vec3 at(const Vec3&, Real) const override { return v_; }
  Real faceNormal(int d, const Vec3&, const Vec3&, int, Real) const override { return v_[d]; }

 private:
  Vec3 v_;
};

/// Solid-body rotation v = omega x (x - c). Stream function on a plane z = const:
/// psi = -omega_z/2 (rx^2 + ry^2) + rz (omega_x rx + omega_y ry); vector potential
/// A = -|r|^2/2 omega (curl(f omega) = grad f x omega = omega x r).
class RotationField final : public VelocityField {
 public:
  RotationField(const Vec3& c, const Vec3& w) : c_(c), w_(w) {}
  Vec3 at(const Vec3& x, Real) const override {
    const Vec3 r = rel(x);
    return {w_[1] * r[2] - w_[2] * r[1], w_[2] * r[0] - w_[0] * r[2], w_[0] * r[1] - w_[1] * r[0]};
  }
  bool hasStreamFunction() const override { return true; }
  Real streamFunction(const Vec3& x, Real) const override {
    const Vec3 r = rel(x);
    return -Real(0.5) * w_[2] * (r[0] * r[0] + r[1] * r[1]) + r[2] * (w_[0] * r[0] + w_[1] * r[1]);
  }
  bool hasVectorPotential() const override { return true; }
  Vec3 vectorPotential(const Vec3& x, Real) const override {
    const Vec3 r = rel(x);
    const Real s = -Real(0.5) * (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    return {s * w_[0], s * w_[1], s * w_[2]};
  }

 private:
  Vec3 rel(const Vec3& x) const { return {x[0] - c_[0], x[1] - c_[1], x[2] - c_[2]}; }
  Vec3 c_, w_;
};

/// A field reversed in time, v(x, t) = cos(πt/T) v(x, 0): the shape returns at t = T.
class ReversedField : public VelocityField {
 public:
  explicit ReversedField(Real period) : period_(period) {}
  bool timeDependent() const override { return true; }
  bool separableInTime() const override { return true; }
  Real timeFactor(Real t) const override { return std::cos(kPi * t / period_); }

 private:
  Real period_;
};

/// The single vortex's (u, v) = (sin²(πx) sin(2πy), −sin(2πx) sin²(πy)) times g.
std::array<Real, 2> vortexXY(const Vec3& x, Real g) {
  const Real sx = std::sin(kPi * x[0]), sy = std::sin(kPi * x[1]);
  return {sx * sx * std::sin(2 * kPi * x[1]) * g, -sy * sy * std::sin(2 * kPi * x[0]) * g};
}

/// The reversed single vortex, psi = sin^2(pi x) sin^2(pi y)/pi cos(pi t/T).
class SingleVortexField final : public ReversedField {
 public:
  using ReversedField::ReversedField;
  Vec3 at(const Vec3& x, Real t) const override {
    const std::array<Real, 2> uv = vortexXY(x, timeFactor(t));
    return {uv[0], uv[1], 0};
  }
  bool hasStreamFunction() const override { return true; }
  Real streamFunction(const Vec3& x, Real t) const override {
    const Real sx = std::sin(kPi * x[0]), sy = std::sin(kPi * x[1]);
    return sx * sx * sy * sy / kPi * timeFactor(t);
  }
  bool hasVectorPotential() const override { return true; }
  Vec3 vectorPotential(const Vec3& x, Real t) const override { return {0, 0, streamFunction(x, t)}; }
};

/// LeVeque's 3D deformation field; A = g/pi (0, -sin^2(pi x) sin^2(pi z) sin(2 pi y),
/// sin^2(pi x) sin^2(pi y) sin(2 pi z)), g = cos(pi t/T).
class DeformationField final : public ReversedField {
 public:
  using ReversedField::ReversedField;
  Vec3 at(const Vec3& x, Real t) const override {
    const Real g = timeFactor(t);
    const Real s1[3] = {std::sin(kPi * x[0]), std::sin(kPi * x[1]), std::sin(kPi * x[2])};
    const Real s2[3] = {std::sin(2 * kPi * x[0]), std::sin(2 * kPi * x[1]), std::sin(2 * kPi * x[2])};
    return {2 * s1[0] * s1[0] * s2[1] * s2[2] * g, -s2[0] * s1[1] * s1[1] * s2[2] * g,
            -s2[0] * s2[1] * s1[2] * s1[2] * g};
  }
  bool hasVectorPotential() const override { return true; }
  Vec3 vectorPotential(const Vec3& x, Real t) const override {
    const Real g = timeFactor(t) / kPi;
    const Real s1[3] = {std::sin(kPi * x[0]), std::sin(kPi * x[1]), std::sin(kPi * x[2])};
    return {0, -g * s1[0] * s1[0] * s1[2] * s1[2] * std::sin(2 * kPi * x[1]),
            g * s1[0] * s1[0] * s1[1] * s1[1] * std::sin(2 * kPi * x[2])};
  }
};

/// The 3D shear flow of Liovic et al. (2006; Owkes & Desjardins 2014): the reversed single
/// vortex in x-y with an axial w = (1 − 2r)² g, r the distance from the axis x = y = ½,
/// g = cos(πt/T). w depends on x, y alone, so ∇·v = 0. Vector potential A = g (0, W, ψ):
/// A_z = ψ = sin²(πx) sin²(πy)/π gives u, v (A_y has no z-dependence); A_y = W(x, y) =
/// ∫ from x = 0 of (1 − 2r)² dx gives ∂A_y/∂x = w. With a = x − ½, b = y − ½,
/// (1 − 2r)² = 1 − 4r + 4a² + 4b², and ∫ √(s² + b²) ds = s r/2 + (b²/2) ln(s + r).
class ShearField final : public ReversedField {
 public:
  using ReversedField::ReversedField;
  Vec3 at(const Vec3& x, Real t) const override {
    const Real g = timeFactor(t);
    const std::array<Real, 2> uv = vortexXY(x, g);
    const Real a = x[0] - Real(0.5), b = x[1] - Real(0.5), q = 1 - 2 * std::sqrt(a * a + b * b);
    return {uv[0], uv[1], q * q * g};
  }
  bool hasVectorPotential() const override { return true; }
  Vec3 vectorPotential(const Vec3& x, Real t) const override {
    const Real g = timeFactor(t);
    const Real sx = std::sin(kPi * x[0]), sy = std::sin(kPi * x[1]);
    const Real b = x[1] - Real(0.5);
    return {0, g * (primitive(x[0] - Real(0.5), b) - primitive(Real(-0.5), b)), g * sx * sx * sy * sy / kPi};
  }

 private:
  /// P(s) = s + 4b²s + 4s³/3 − 4 (s r/2 + (b²/2) ln(s + r)), r = √(s² + b²): the
  /// antiderivative in s of (1 − 2r)². For s < 0, s + r = b²/(r − s) (no cancellation);
  /// at b = 0 the logarithm's term is its limit 0.
  static Real primitive(Real s, Real b) {
    const Real b2 = b * b, r = std::sqrt(s * s + b2);
    Real logTerm = 0;
    if (b2 > 0) logTerm = Real(0.5) * b2 * (s >= 0 ? std::log(s + r) : std::log(b2) - std::log(r - s));
    return s + 4 * b2 * s + Real(4) / 3 * s * s * s - 4 * (Real(0.5) * s * r + logTerm);
  }
};

}  // namespace

Registry<AnalyticFieldEntry>& analyticFields() {
  static Registry<AnalyticFieldEntry> r(
      "analytic field",
      {
          {"single-vortex", "LeVeque's swirl on the unit square",
           [](Real T) { return std::make_unique<SingleVortexField>(T); }},
          {"deformation", "LeVeque's 3D deformation flow in the unit cube (zero on z = 0)",
           [](Real T) { return std::make_unique<DeformationField>(T); }},
          {"shear", "Liovic et al.'s 3D shear flow: the single vortex in x-y and w = (1 - 2r)^2 along z",
           [](Real T) { return std::make_unique<ShearField>(T); }},
      });
  return r;
}

std::unique_ptr<VelocityField> makeVelocityField(const VelocitySpec& s) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(s.value[a]) || !std::isfinite(s.center[a]) || !std::isfinite(s.omega[a]))
      throw InputError("velocity: value, center and omega must be finite numbers");
  if (s.kind == "uniform") return std::make_unique<UniformField>(s.value);
  if (s.kind == "rotation") return std::make_unique<RotationField>(s.center, s.omega);
  if (s.kind == "analytic") {
    if (!(s.period > 0) || !std::isfinite(s.period))
      throw InputError("velocity: analytic field \"" + s.name + "\" needs period > 0");
    return analyticFields().get(s.name).make(s.period);
  }
  throw InputError("velocity: unknown kind \"" + s.kind + "\": allowed uniform, rotation, analytic");
}

}  // namespace cesf::advection
