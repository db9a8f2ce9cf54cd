// Unit tests of passive scalar advection: velocity fields and face velocities,
// orders of accuracy, conservation, boundedness, decomposition independence.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <limits>

#include "advection/FaceVelocityCache.hpp"
#include "advection/FaceVelocityImpl.hpp"
#include "core/Error.hpp"
#include "test_advection_helpers.hpp"

using namespace advtest;

namespace {

constexpr Real kEps = std::numeric_limits<Real>::epsilon();

/// Prints measured numbers when CESF_TEST_VERBOSE is set (they go into reports).
template <typename... A>
void report(const char* fmt, A... a) {
  if (std::getenv("CESF_TEST_VERBOSE")) std::printf(fmt, a...);
}

std::unique_ptr<VelocityField> uniform(Real u, Real v = 0, Real w = 0) {
  VelocitySpec s;
  s.kind = "uniform";
  s.value = {u, v, w};
  return makeVelocityField(s);
}

std::unique_ptr<VelocityField> rotation(std::array<Real, 3> c, std::array<Real, 3> w) {
  VelocitySpec s;
  s.kind = "rotation";
  s.center = c;
  s.omega = w;
  return makeVelocityField(s);
}

std::unique_ptr<VelocityField> analytic(const std::string& name, Real period) {
  VelocitySpec s;
  s.kind = "analytic";
  s.name = name;
  s.period = period;
  return makeVelocityField(s);
}

/// L1 error after advecting 1 + prod sin(2 pi x_d) with the uniform oblique velocity
/// (1, 0.7, 0.4) (first D components) to t = tEnd on n^D cells, against the exact
/// translated cell averages.
template <int D>
Real sineError(int n, AdvectionOptions opt, Real tEnd, Real cfl = 0.8) {
  const std::array<Real, 3> u{1, 0.7, 0.4};
  const auto dom = unitDomain<D>(cube<D>(n), allPeriodic<D>());
  BoxLayout<D> lay(dom, 32, 1);
  LevelData<D> phi(lay, 1, 2);
  setAverages(phi, sineAverage<D>({0, 0, 0}));
  auto field = uniform(u[0], u[1], u[2]);
  const auto bc = allBC<D>(BCKind::Periodic);
  ScalarAdvection<D> adv(*field, opt, bc);
  runTo(adv, phi, tEnd, cfl);
  return l1Error(phi, sineAverage<D>({u[0] * tEnd, u[1] * tEnd, u[2] * tEnd}));
}

template <int D>
std::array<Real, 3> sineErrors(const std::array<int, 3>& ns, AdvectionOptions opt, Real tEnd = 1) {
  std::array<Real, 3> e;
  for (int r = 0; r < 3; ++r) e[r] = sineError<D>(ns[r], opt, tEnd);
  report("  D=%d %s/%s: L1 errors %.3e %.3e %.3e, orders %.3f %.3f\n", D, toString(opt.scheme),
         toString(opt.limiter), e[0], e[1], e[2], std::log2(e[0] / e[1]), std::log2(e[1] / e[2]));
  return e;
}

}  // namespace

TEST_CASE("Advection: velocity field factory and point values", "[advection]") {
  auto u = uniform(1, -2, 3);
  CHECK(u->at({0.3, 0.1, 0.2}, 5.0) == std::array<Real, 3>{1, -2, 3});
  CHECK(u->faceNormal(1, {0, 0, 0}, {0.1, 0.1, 0.1}, 3, 0) == -2);
  CHECK_FALSE(u->timeDependent());

  // v = omega x (x - c) with omega = 2 pi e_z, c = (1/2, 1/2, 0), at (1/2, 3/4, 0).
  auto r = rotation({0.5, 0.5, 0}, {0, 0, 2 * kPi});
  const auto vr = r->at({0.5, 0.75, 0}, 0);
  CHECK(vr[0] == Approx(-0.5 * kPi));
  CHECK(vr[1] == Approx(0).margin(1e-15));

  // Single vortex at (1/2, 1/4): u = sin^2(pi/2) sin(pi/2) cos(pi t/T) = cos(pi t/T).
  auto sv = analytic("single-vortex", 2.0);
  CHECK(sv->at({0.5, 0.25, 0}, 0.5)[0] == Approx(std::cos(kPi * 0.25)));
  CHECK(sv->timeDependent());
  CHECK(sv->divergenceFree());

  VelocitySpec bad;
  bad.kind = "swirl";
  CHECK_THROWS_AS(makeVelocityField(bad), InputError);
  bad.kind = "analytic";
  bad.name = "vortex-street";
  CHECK_THROWS_AS(makeVelocityField(bad), InputError);
  bad.name = "single-vortex";
  bad.period = 0;
  CHECK_THROWS_AS(makeVelocityField(bad), InputError);
  CHECK_THROWS_AS(parseScheme("weno"), InputError);
  CHECK_THROWS_AS(parseLimiter("superbee"), InputError);
  CHECK(parseScheme("donor-cell") == Scheme::Upwind);
  CHECK(parseLimiter("none") == Limiter::None);
}

TEST_CASE("Advection: stream functions and vector potentials reproduce the velocity", "[advection]") {
  // Central differences with step h: truncation h^2/6 |f'''| <= 4e-10/6 * (2 pi)^3 * 2
  // ~ 2e-8 for these fields, round-off eps |A| / h ~ 1e-11: tolerance 1e-7.
  const Real h = 2e-5, tol = 1e-7;
  std::vector<std::unique_ptr<VelocityField>> fields;
  fields.push_back(rotation({0.4, 0.5, 0.6}, {0.3, -0.5, 1.0}));
  fields.push_back(analytic("single-vortex", 1.0));
  fields.push_back(analytic("deformation", 1.5));
  fields.push_back(analytic("shear", 3.0));
  const std::array<Real, 3> x{0.31, 0.77, 0.18};
  const Real t = 0.2;
  for (const auto& f : fields) {
    REQUIRE(f->hasVectorPotential());
    auto dA = [&](int comp, int dir) {
      auto xp = x, xm = x;
      xp[dir] += h;
      xm[dir] -= h;
      return (f->vectorPotential(xp, t)[comp] - f->vectorPotential(xm, t)[comp]) / (2 * h);
    };
    const auto v = f->at(x, t);
    CHECK(dA(2, 1) - dA(1, 2) == Approx(v[0]).margin(tol));
    CHECK(dA(0, 2) - dA(2, 0) == Approx(v[1]).margin(tol));
    CHECK(dA(1, 0) - dA(0, 1) == Approx(v[2]).margin(tol));
    if (f->hasStreamFunction()) {
      auto dpsi = [&](int dir) {
        auto xp = x, xm = x;
        xp[dir] += h;
        xm[dir] -= h;
        return (f->streamFunction(xp, t) - f->streamFunction(xm, t)) / (2 * h);
      };
      CHECK(dpsi(1) == Approx(v[0]).margin(tol));
      CHECK(-dpsi(0) == Approx(v[1]).margin(tol));
    }
  }
}

TEST_CASE("Advection: face velocities are discretely divergence-free", "[advection]") {
  SECTION("2D single vortex from the stream function") {
    const int n = 32;
    const Real hx = 1.0 / n;
    const auto dom = unitDomain<2>(cube<2>(n), allPeriodic<2>());
    auto f = analytic("single-vortex", 1.0);
    FaceVelocity<2> fv;
    fv.define(dom.box());
    fillFaceVelocity(fv, *f, dom, 0.3);
    const FArray<2> div = faceDivergence(fv, dom, dom.box());
    Real m = 0;
    for (std::size_t c = 0; c < div.size(); ++c) m = std::max(m, std::fabs(div.data()[c]));
    // Round-off only: psi (<= 1/pi) is evaluated to a few ulp, each face velocity
    // is a difference of two psi over h (error <= 8 eps/(pi h)), and the divergence
    // adds four of them over h: <= 32 eps / (pi h^2).
    report("  2D single-vortex max|div u| = %.3e (bound %.3e)\n", m, 32 * kEps / (kPi * hx * hx));
    CHECK(m <= 32 * kEps / (kPi * hx * hx));
    // The face averages agree with the exact averages of u = sin^2(pi x) sin(2 pi y) g
    // over each x-face, g = cos(0.3 pi), to the round-off of the psi difference
    // (<= 8 eps / (pi h), as above). And they differ from the face-centre values
    // by O(h^2) (the face-centre values of this particular field happen to be
    // discretely divergence-free too, so the divergence alone cannot tell them apart).
    const Real g = std::cos(0.3 * kPi);
    Real dex = 0, dmax = 0;
    forEachCell(fv.u[0].box(), [&](int i, int j, int) {
      const Real sx = std::sin(kPi * i * hx);
      const Real exact = sx * sx * (std::cos(2 * kPi * j * hx) - std::cos(2 * kPi * (j + 1) * hx)) / (2 * kPi * hx) * g;
      dex = std::max(dex, std::fabs(fv.u[0](IntVect<2>{i, j}) - exact));
    });
    for (int d = 0; d < 2; ++d)
      forEachCell(fv.u[d].box(), [&](int i, int j, int) {
        const std::array<Real, 3> c{d == 0 ? i * hx : (i + 0.5) * hx, d == 1 ? j * hx : (j + 0.5) * hx, 0};
        dmax = std::max(dmax, std::fabs(fv.u[d](IntVect<2>{i, j}) - f->at(c, 0.3)[d]));
      });
    report("  |average - exact average| = %.3e, max|average - centre| = %.3e\n", dex, dmax);
    CHECK(dex <= 8 * kEps / (kPi * hx));
    // Face average - centre value = h^2/24 d^2u/ds^2 + O(h^4), |d^2u/ds^2| <= 4 pi^2
    // |cos(pi t)|: bound h^2/24 * 4 pi^2 plus 10% for the O(h^4) term.
    CHECK(dmax <= 1.1 * hx * hx / 24 * 4 * kPi * kPi);
  }
  SECTION("3D rotation and deformation from the vector potential") {
    const int n = 16;
    const Real hx = 1.0 / n;
    const auto dom = unitDomain<3>(cube<3>(n), allPeriodic<3>());
    struct Case {
      std::unique_ptr<VelocityField> f;
      Real maxA;  // bound of |A| on the unit cube
    };
    std::vector<Case> cases;
    // |A| = |r|^2/2 |omega| <= (3 * 0.6^2)/2 * 1.16.
    cases.push_back({rotation({0.4, 0.5, 0.6}, {0.3, -0.5, 1.0}), 0.63});
    cases.push_back({analytic("deformation", 1.0), 1 / kPi});
    // |A_y| = |∫ (1 - 2r)^2 dx| <= 1 ((1 - 2r)^2 <= 1 for r <= 1), |A_z| <= 1/pi.
    cases.push_back({analytic("shear", 1.0), 1.1});
    for (auto& c : cases) {
      FaceVelocity<3> fv;
      fv.define(dom.box());
      fillFaceVelocity(fv, *c.f, dom, 0.1);
      const FArray<3> div = faceDivergence(fv, dom, dom.box());
      Real m = 0;
      for (std::size_t q = 0; q < div.size(); ++q) m = std::max(m, std::fabs(div.data()[q]));
      // Round-off only: each circulation sums 4 edges x 3 quadrature terms of
      // size <= |A| h (error ~ 16 eps |A| h), divided by h^2; six faces over h:
      // <= 128 eps |A| / h^2.
      report("  3D max|div u| = %.3e (bound %.3e)\n", m, 128 * kEps * c.maxA / (hx * hx));
      CHECK(m <= 128 * kEps * c.maxA / (hx * hx));
    }
  }
}

namespace {

/// A field separable in time, g(t) = cos(t), whose face averages are counted: the
/// cache must evaluate them once per face for the whole run (its look-ahead asks for
/// several times a step), or once per face and time when `separable` is false.
class CountingField final : public VelocityField {
 public:
  explicit CountingField(bool separable) : separable_(separable) {}
  std::array<Real, 3> at(const std::array<Real, 3>& x, Real t) const override {
    return {std::cos(t) * (1 + x[1]), 0, 0};
  }
  Real faceNormal(int d, const std::array<Real, 3>& lo, const std::array<Real, 3>& h, int D,
                  Real t) const override {
    ++calls;
    return VelocityField::faceNormal(d, lo, h, D, t);
  }
  bool timeDependent() const override { return true; }
  bool separableInTime() const override { return separable_; }
  Real timeFactor(Real t) const override { return std::cos(t); }
  mutable long calls = 0;

 private:
  bool separable_;
};

}  // namespace

TEST_CASE("Advection: a field separable in time is its t = 0 faces times g(t), evaluated once",
          "[advection]") {
  SECTION("the values: the cache against the faces filled at t") {
    // 2D single vortex (stream function) and 3D deformation (vector potential). The two
    // differ only in where g enters the rounding: each face average is accurate to its
    // own round-off (2D: 8 eps / (pi h) as above; 3D: 16 eps |A| / h, |A| <= 1/pi, as
    // in the divergence test), so they agree to twice that.
    auto check = [&](auto dimTag, const VelocityField& f, Real bound) {
      constexpr int D = decltype(dimTag)::value;
      const int n = 16;
      const auto dom = unitDomain<D>(cube<D>(n), allPeriodic<D>(false));
      BoxLayout<D> lay(dom, 8, 1);
      LevelData<D> phi(lay, 1, 1);
      FaceVelocityCache<D> cache(f);
      for (Real t : {0.0, 0.3, 0.77, 1.9}) {
        Real m = 0;
        for (int l = 0; l < phi.numLocal(); ++l) {
          const FaceVelocity<D>& got = cache.get(phi, l, 1, t);
          FaceVelocity<D> direct;
          direct.define(got.cells());
          fillFaceVelocity(direct, f, dom, t);
          for (int d = 0; d < D; ++d)
            forEachCell(direct.u[d].box(), [&](int i, int j, int k) {
              const IntVect<D> c = IntVect<D>::fromIJK(i, j, k);
              m = std::max(m, std::fabs(got.u[d](c) - direct.u[d](c)));
            });
        }
        report("  D = %d, t = %.2f: max|g(t) U - u(t)| = %.3e (bound %.3e)\n", D, t, m, bound);
        CHECK(m <= bound);
      }
    };
    const Real h = 1.0 / 16;
    check(std::integral_constant<int, 2>{}, *analytic("single-vortex", 2.0), 2 * 8 * kEps / (kPi * h));
    check(std::integral_constant<int, 3>{}, *analytic("deformation", 3.0), 2 * 16 * kEps / (kPi * h));
  }
  SECTION("the cost: one evaluation per face for any number of times") {
    const auto dom = unitDomain<2>(cube<2>(8), allPeriodic<2>(false));
    BoxLayout<2> lay(dom, 8, 1);
    LevelData<2> phi(lay, 1, 1);
    const long faces = 2 * 11 * 10;  // the 8 x 8 cells grown by 1: 11 x 10 faces in each of 2 directions
    for (bool separable : {true, false}) {
      CountingField f(separable);
      FaceVelocityCache<2> cache(f);
      for (Real t : {0.0, 0.25, 0.5, 0.25}) cache.get(phi, 0, 1, t);
      CHECK(f.calls == (separable ? faces : 4 * faces));  // four fills: t changes at each call
    }
  }
}

TEST_CASE("Advection: CTU is second order, donor cell first order", "[advection][order]") {
  // Smooth periodic data 1 + prod sin(2 pi x_d), uniform oblique velocity, t = 1,
  // three resolutions. Required: observed L1 order >= 1.9 for CTU on the finest
  // pair, with and without the limiter (the van Leer limiter flattens the slopes
  // in the O(1) cells at each extremum, where the error grows to O(h) over the run;
  // those cells have measure O(h), so L1 keeps second order while L-infinity does not);
  // donor cell within 0.1 of first order. Donor cell runs to t = 0.1 only: by t = 1
  // its O(h) diffusion has damped the 2D/3D modes by tens of percent, outside the
  // asymptotic range at these grids.
  const AdvectionOptions unlimited{Scheme::CTU, Limiter::None}, vanLeer{Scheme::CTU, Limiter::VanLeer},
      upwind{Scheme::Upwind, Limiter::None};
  SECTION("1D") {
    const std::array<int, 3> ns{32, 64, 128};
    auto e = sineErrors<1>(ns, unlimited);
    CHECK(std::log2(e[1] / e[2]) >= 1.9);
    e = sineErrors<1>(ns, vanLeer);
    CHECK(std::log2(e[1] / e[2]) >= 1.9);
    e = sineErrors<1>({64, 128, 256}, upwind, 0.1);
    CHECK(std::log2(e[1] / e[2]) == Approx(1).margin(0.1));
  }
  SECTION("2D") {
    const std::array<int, 3> ns{32, 64, 128};
    auto e = sineErrors<2>(ns, unlimited);
    CHECK(std::log2(e[1] / e[2]) >= 1.9);
    e = sineErrors<2>(ns, vanLeer);
    CHECK(std::log2(e[1] / e[2]) >= 1.9);
    e = sineErrors<2>({64, 128, 256}, upwind, 0.1);
    CHECK(std::log2(e[1] / e[2]) == Approx(1).margin(0.1));
  }
  SECTION("3D") {
    const std::array<int, 3> ns{16, 32, 64};
    auto e = sineErrors<3>(ns, unlimited);
    CHECK(std::log2(e[1] / e[2]) >= 1.9);
    e = sineErrors<3>(ns, vanLeer);
    CHECK(std::log2(e[1] / e[2]) >= 1.9);
    e = sineErrors<3>(ns, upwind, 0.1);
    CHECK(std::log2(e[1] / e[2]) == Approx(1).margin(0.1));
  }
}

namespace {

/// 2D problem on [0,1]^2 with n^2 cells: phi0 the cell averages of a bump, advanced
/// to t = 1 by `field`; returns the L1 difference to phi0 (the exact solution of a
/// full turn or a full reversal) and, through `drift`, the largest per-step change
/// of the total over the per-step round-off bound.
struct ReturnResult {
  Real error = 0;
  Real worstDriftRatio = 0;
  int steps = 0;
};

ReturnResult returnTest(int n, const VelocityField& field, AdvectionOptions opt, BCKind bcKind, Real cx, Real cy,
                        Real R) {
  const auto dom = unitDomain<2>(cube<2>(n), allPeriodic<2>(bcKind == BCKind::Periodic));
  BoxLayout<2> lay(dom, 32, 1);
  LevelData<2> phi(lay, 1, 2);
  const CellAvg init = gaussAverage<2>(bump2(cx, cy, R));
  setAverages(phi, init);
  const auto bc = allBC<2>(bcKind);
  ScalarAdvection<2> adv(field, opt, bc);
  ReturnResult res;
  long double before = total(phi);
  // Per-step round-off bound of the total: each cell update phi - sum_d a_d dF_d
  // rounds at most (D + 2) times at the size of max|phi| (the flux differences are
  // at most a CFL fraction of it), and the fluxes themselves telescope exactly:
  // 2 (D + 1) eps * cells * max|phi| * V, with max|phi| <= 1.1 (the bump is <= 1).
  const Real bound = 2 * (2 + 1) * kEps * dom.box().numPts() * 1.1 * dom.cellVolume();
  res.steps = runTo(adv, phi, 1.0, 0.9, [&](int) {
    const long double now = total(phi);
    res.worstDriftRatio = std::max(res.worstDriftRatio, static_cast<Real>(std::fabs(now - before)) / bound);
    before = now;
  });
  res.error = l1Error(phi, init);
  return res;
}

}  // namespace

TEST_CASE("Advection: solid-body rotation returns the blob, conservatively", "[advection]") {
  // One turn (omega = 2 pi) of a C^3 bump of radius 0.15 at (0.5, 0.75) about the
  // centre, on a periodic domain (the face velocities are the periodic extension of
  // the rotation, so the seam faces carry one flux for both sides).
  auto f = rotation({0.5, 0.5, 0}, {0, 0, 2 * kPi});
  for (Limiter lim : {Limiter::None, Limiter::VanLeer}) {
    const AdvectionOptions opt{Scheme::CTU, lim};
    const ReturnResult c = returnTest(64, *f, opt, BCKind::Periodic, 0.5, 0.75, 0.15);
    const ReturnResult fi = returnTest(128, *f, opt, BCKind::Periodic, 0.5, 0.75, 0.15);
    report("  rotation %s: L1 %.3e (64^2) %.3e (128^2), ratio %.2f, drift/bound %.2e %.2e\n", toString(lim), c.error,
           fi.error, c.error / fi.error, c.worstDriftRatio, fi.worstDriftRatio);
    // Second order: the error falls by >= 3.5x (observed order >= 1.8).
    CHECK(c.error / fi.error >= 3.5);
    // The 128^2 error bound: the observed 64^2 error divided by 3.5 (what
    // second-order convergence from the coarser grid guarantees).
    CHECK(fi.error <= c.error / 3.5);
    // And in absolute terms: below 5% of the blob's L1 norm (2 pi int_0^R cos^4(pi
    // r/2R) r dr = 0.0191 for R = 0.15) at 128^2; measured 4.6e-4.
    CHECK(fi.error <= 0.05 * 0.0191);
    CHECK(c.worstDriftRatio <= 1);
    CHECK(fi.worstDriftRatio <= 1);
  }
}

TEST_CASE("Advection: single-vortex reversal, variable velocity, walls", "[advection]") {
  // The time-reversed vortex (period 1) brings the bump back at t = 1: this
  // exercises the conservative transverse corrections and the normal
  // compressibility term q du/dx of the predictor (second order needs both).
  auto f = analytic("single-vortex", 1.0);
  const AdvectionOptions opt{Scheme::CTU, Limiter::None};
  SECTION("periodic domain: second order and conservation to round-off") {
    const ReturnResult c = returnTest(64, *f, opt, BCKind::Periodic, 0.5, 0.75, 0.15);
    const ReturnResult fi = returnTest(128, *f, opt, BCKind::Periodic, 0.5, 0.75, 0.15);
    report("  single vortex: L1 %.3e %.3e ratio %.2f drift/bound %.2e %.2e\n", c.error, fi.error, c.error / fi.error,
           c.worstDriftRatio, fi.worstDriftRatio);
    CHECK(c.error / fi.error >= 3.5);
    CHECK(c.worstDriftRatio <= 1);
    CHECK(fi.worstDriftRatio <= 1);
  }
  SECTION("reflecting walls with u.n = 0 on them: no flux, total conserved") {
    // The bump touches the wall region: centre (0.5, 0.2), radius 0.19.
    const ReturnResult w = returnTest(64, *f, {Scheme::CTU, Limiter::VanLeer}, BCKind::Reflecting, 0.5, 0.2, 0.19);
    report("  single vortex, walls: drift/bound %.2e\n", w.worstDriftRatio);
    CHECK(w.worstDriftRatio <= 1);
  }
}

namespace {

/// Overshoot of a 0/1 profile after advection: max(phi - 1, -phi, 0) over the run.
template <int D>
Real stepOvershoot(int n, const VelocityField& field, AdvectionOptions opt, Real tEnd,
                   const std::function<bool(const std::array<Real, 3>&)>& inside) {
  const auto dom = unitDomain<D>(cube<D>(n), allPeriodic<D>());
  BoxLayout<D> lay(dom, 32, 1);
  LevelData<D> phi(lay, 1, 2);
  // Cells whose centre is inside get 1 (exact 0/1 cell averages of a staircase).
  setAverages(phi, [&](const std::array<Real, 3>& lo, const std::array<Real, 3>& hi) {
    std::array<Real, 3> c{0, 0, 0};
    for (int d = 0; d < D; ++d) c[d] = 0.5 * (lo[d] + hi[d]);
    return inside(c) ? Real(1) : Real(0);
  });
  const auto bc = allBC<D>(BCKind::Periodic);
  ScalarAdvection<D> adv(field, opt, bc);
  Real over = 0;
  runTo(adv, phi, tEnd, 0.9, [&](int) {
    const auto r = range(phi);
    over = std::max({over, r[1] - 1, -r[0]});
  });
  return over;
}

}  // namespace

TEST_CASE("Advection: max principle of the limited schemes", "[advection]") {
  const AdvectionOptions vl{Scheme::CTU, Limiter::VanLeer}, up{Scheme::Upwind, Limiter::None};
  // Round-off allowance: the update of a value in [0, 1] rounds a few times at ulp(1).
  const Real roundoff = 4 * kEps;
  auto slab = [](const std::array<Real, 3>& x) { return x[0] > 0.25 && x[0] < 0.5; };
  auto square = [](const std::array<Real, 3>& x) {
    return std::fabs(x[0] - 0.5) < 0.15 && std::fabs(x[1] - 0.7) < 0.15;
  };
  auto cubeIn = [](const std::array<Real, 3>& x) {
    return std::fabs(x[0] - 0.5) < 0.2 && std::fabs(x[1] - 0.5) < 0.2 && std::fabs(x[2] - 0.5) < 0.2;
  };
  auto u1 = uniform(1);
  auto u2 = uniform(1, 0.6);
  auto u3 = uniform(1, 0.6, -0.3);
  auto rot = rotation({0.5, 0.5, 0}, {0, 0, 2 * kPi});
  SECTION("1D: van Leer CTU (MUSCL-Hancock, TVD for CFL <= 1) and donor cell stay in [0, 1]") {
    const Real o = stepOvershoot<1>(64, *u1, vl, 1.0, slab);
    report("  1D van Leer overshoot %.3e\n", o);
    CHECK(o <= roundoff);
    CHECK(stepOvershoot<1>(64, *u1, up, 1.0, slab) <= roundoff);
  }
  SECTION("donor cell is monotone in 2D and 3D (a convex combination for sum CFL <= 1)") {
    CHECK(stepOvershoot<2>(48, *u2, up, 0.5, square) <= roundoff);
    CHECK(stepOvershoot<2>(48, *rot, up, 0.25, square) <= roundoff);
    CHECK(stepOvershoot<3>(16, *u3, up, 0.5, cubeIn) <= roundoff);
  }
  SECTION("2D and 3D CTU with van Leer slopes: measured overshoot") {
    // The limiter bounds the normal predictor, but the transverse corrections are
    // not limited, so unsplit CTU is not bounded in 2D/3D: a 0/1 square or cube
    // overshoots by a few percent at its corners (measured 4.0e-2 2D uniform, 1.5e-2
    // 2D rotation, 2.6e-2 3D uniform). Asserted: below 0.05 (a regression bound
    // 1.25x the worst measured), while unlimited slopes overshoot by 0.14 (> 0.1),
    // so the check does see the limiter.
    const Real o2 = stepOvershoot<2>(48, *u2, vl, 0.5, square);
    const Real or2 = stepOvershoot<2>(48, *rot, vl, 0.25, square);
    const Real o3 = stepOvershoot<3>(16, *u3, vl, 0.5, cubeIn);
    const Real on2 = stepOvershoot<2>(48, *u2, {Scheme::CTU, Limiter::None}, 0.5, square);
    report("  CTU van Leer overshoot: 2D uniform %.3e, 2D rotation %.3e, 3D uniform %.3e; unlimited 2D %.3e\n", o2,
           or2, o3, on2);
    CHECK(o2 <= 0.05);
    CHECK(or2 <= 0.05);
    CHECK(o3 <= 0.05);
    CHECK(on2 > 0.1);
  }
}

namespace {

/// phi after `steps` CTU steps of a 2D or 3D problem cut into boxes of at most
/// `maxBox` cells (walls in the last direction, periodic otherwise), gathered.
template <int D>
FArray<D> decomposedRun(int n, int maxBox, const VelocityField& field, int steps, int nRanks = 1) {
  std::array<bool, D> per = allPeriodic<D>();
  per[D - 1] = false;
  const auto dom = unitDomain<D>(cube<D>(n), per);
  BoxLayout<D> lay(dom, maxBox, nRanks);
  LevelData<D> phi(lay, 2, 2);
  setAverages(phi, gaussAverage<D>([](const std::array<Real, 3>& x) {
    return std::exp(-20 * ((x[0] - 0.4) * (x[0] - 0.4) + (x[1] - 0.6) * (x[1] - 0.6) + (x[2] - 0.5) * (x[2] - 0.5)));
  }));
  // Component 1: a step, so that the limiter is active.
  for (int l = 0; l < phi.numLocal(); ++l) {
    View v = phi[l].view();
    forEachCell(phi.validBox(l), [&](int i, int j, int k) { v(i, j, k, 1) = (i + 2 * j + 3 * k) % 7 < 3 ? 1.0 : 0.0; });
  }
  std::array<std::array<BCKind, 2>, D> kinds;
  for (auto& s : kinds) s = {BCKind::Periodic, BCKind::Periodic};
  kinds[D - 1] = {BCKind::Reflecting, BCKind::Outflow};
  const PhysBC<D> bc(kinds, {});
  ScalarAdvection<D> adv(field, {Scheme::CTU, Limiter::VanLeer}, bc);
  const Real dt = adv.stableDt(phi, 0, 0.9);
  for (int s = 0; s < steps; ++s) adv.advance(phi, s * dt, dt);
  return gatherToRoot(phi);
}

template <int D>
bool bitwiseEqual(const FArray<D>& a, const FArray<D>& b) {
  if (a.size() != b.size() || a.box() != b.box()) return false;
  for (std::size_t c = 0; c < a.size(); ++c)
    if (a.data()[c] != b.data()[c]) return false;
  return true;
}

}  // namespace

TEST_CASE("Advection: results do not depend on the box decomposition (bitwise)", "[advection]") {
  SECTION("2D, rotation") {
    auto f = rotation({0.45, 0.5, 0}, {0, 0, 2 * kPi});
    const FArray<2> a = decomposedRun<2>(64, 64, *f, 12);
    CHECK(bitwiseEqual(a, decomposedRun<2>(64, 16, *f, 12)));
    CHECK(bitwiseEqual(a, decomposedRun<2>(64, 8, *f, 12)));
  }
  SECTION("3D, deformation (time-dependent)") {
    auto f = analytic("deformation", 1.0);
    const FArray<3> a = decomposedRun<3>(24, 64, *f, 6);
    CHECK(bitwiseEqual(a, decomposedRun<3>(24, 16, *f, 6)));
    CHECK(bitwiseEqual(a, decomposedRun<3>(24, 8, *f, 6)));
  }
}

TEST_CASE("Advection: a 1D problem embedded in 2D gives the 1D values exactly", "[advection]") {
  // With data uniform in y, the y-slopes, y-predictor differences and y-flux
  // differences are exactly zero, the update adds the directions in order and x + 0
  // = x, so the 2D run repeats the 1D arithmetic bit for bit; this holds for v = 0
  // and also for v != 0 (the y-fluxes are equal on both faces of every cell).
  const int n = 64;
  auto init = [](const std::array<Real, 3>& lo, const std::array<Real, 3>& hi) {
    const Real c = 0.5 * (lo[0] + hi[0]);
    return (c > 0.2 && c < 0.45 ? 1.0 : 0.0) + sineAverage<1>({0, 0, 0})(lo, hi);
  };
  for (Scheme sch : {Scheme::CTU, Scheme::Upwind})
    for (Real v : {0.0, 0.3}) {
      const Real u = 0.8, dt = 0.9 / (n * u);
      const auto d1 = unitDomain<1>({n}, {true});
      LevelData<1> p1(BoxLayout<1>(d1, 16, 1), 1, 2);
      setAverages(p1, init);
      auto f = uniform(u, v);
      const auto bc1 = allBC<1>(BCKind::Periodic);
      ScalarAdvection<1> a1(*f, {sch, Limiter::VanLeer}, bc1);
      const auto d2 = unitDomain<2>({n, 8}, {true, true});
      LevelData<2> p2(BoxLayout<2>(d2, 16, 1), 1, 2);
      setAverages(p2, init);
      const auto bc2 = allBC<2>(BCKind::Periodic);
      ScalarAdvection<2> a2(*f, {sch, Limiter::VanLeer}, bc2);
      for (int s = 0; s < 50; ++s) {
        a1.advance(p1, s * dt, dt);
        a2.advance(p2, s * dt, dt);
      }
      const FArray<1> g1 = gatherToRoot(p1);
      const FArray<2> g2 = gatherToRoot(p2);
      bool same = true;
      forEachCell(d2.box(), [&](int i, int j, int) { same = same && g2(IntVect<2>{i, j}) == g1(IntVect<1>{i}); });
      CAPTURE(toString(sch), v);
      CHECK(same);
    }
}

TEST_CASE("Advection: linear stability at the stated CFL limits", "[advection]") {
  // For constant coefficients and periodic data a von Neumann stable scheme has
  // |amplification| <= 1 for every mode, so the discrete L2 norm cannot grow. Random
  // data (all modes) at 0.95 of the limit: the norm must not increase by more than
  // round-off (relative 1e-13) in any step. At 1.3 x the limit the unlimited CTU
  // grows (so the check can fail).
  auto l2 = [](const auto& phi) {
    long double s = 0;
    for (int l = 0; l < phi.numLocal(); ++l) {
      ConstView v = phi[l].view();
      forEachCell(phi.validBox(l), [&](int i, int j, int k) { s += v(i, j, k, 0) * v(i, j, k, 0); });
    }
    return std::sqrt(static_cast<Real>(s));
  };
  auto growth = [&](auto tag, Scheme sch, Real cfl, int steps) {
    constexpr int D = decltype(tag)::value;
    const int n = D == 2 ? 32 : 12;
    const auto dom = unitDomain<D>(cube<D>(n), allPeriodic<D>());
    LevelData<D> phi(BoxLayout<D>(dom, 32, 1), 1, 2);
    unsigned s = 12345u;
    setAverages(phi, [&](const std::array<Real, 3>&, const std::array<Real, 3>&) {
      s = s * 1664525u + 1013904223u;
      return Real(s >> 8) / Real(1u << 24) - 0.5;
    });
    auto f = uniform(1, -0.8, 0.6);
    const auto bc = allBC<D>(BCKind::Periodic);
    ScalarAdvection<D> adv(*f, {sch, Limiter::None}, bc);
    const Real dt = adv.stableDt(phi, 0, cfl);
    Real worst = 0, prev = l2(phi);
    for (int k = 0; k < steps; ++k) {
      adv.advance(phi, k * dt, dt);
      const Real now = l2(phi);
      worst = std::max(worst, now / prev - 1);
      prev = now;
    }
    return worst;
  };
  using I2 = std::integral_constant<int, 2>;
  using I3 = std::integral_constant<int, 3>;
  const Real g2 = growth(I2{}, Scheme::CTU, 0.95, 40), g3 = growth(I3{}, Scheme::CTU, 0.95, 40);
  const Real u2 = growth(I2{}, Scheme::Upwind, 0.95, 40), u3 = growth(I3{}, Scheme::Upwind, 0.95, 40);
  const Real b3 = growth(I3{}, Scheme::CTU, 1.3, 40);
  report("  L2 growth per step: CTU 2D %.2e 3D %.2e, upwind 2D %.2e 3D %.2e; CTU 3D at CFL 1.3: %.2e\n", g2, g3, u2,
         u3, b3);
  CHECK(g2 <= 1e-13);
  CHECK(g3 <= 1e-13);
  CHECK(u2 <= 1e-13);
  CHECK(u3 <= 1e-13);
  CHECK(b3 > 1e-3);
}

TEST_CASE("Advection: ghost width and argument checks", "[advection]") {
  auto f = uniform(1, 1);
  const auto bc = allBC<2>(BCKind::Periodic);
  ScalarAdvection<2> ctu(*f, {Scheme::CTU, Limiter::VanLeer}, bc);
  ScalarAdvection<2> up(*f, {Scheme::Upwind, Limiter::None}, bc);
  CHECK(ctu.ghostWidth() == 2);
  CHECK(up.ghostWidth() == 1);
  const auto dom = unitDomain<2>(cube<2>(8), allPeriodic<2>());
  LevelData<2> thin(BoxLayout<2>(dom, 8, 1), 1, 1);
  CHECK_THROWS_AS(ctu.advance(thin, 0, 0.01), LogicError);
  CHECK_NOTHROW(up.advance(thin, 0, 0.01));
  // CFL rules: CTU uses max_d |u_d|/dx_d, donor cell the sum over d.
  CHECK(ctu.stableDt(thin, 0, 0.5) == Approx(0.5 / 8));
  CHECK(up.stableDt(thin, 0, 0.5) == Approx(0.5 / 16));
}
