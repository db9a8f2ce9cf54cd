// exp and cbrt of src/materials/ElementaryFunctions.hpp: their errors in ulps against the
// 64-bit-mantissa (long double) functions, the special values, lanes equal to the double
// bit for bit, and the dual numbers' derivatives.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "materials/ElementaryFunctions.hpp"

using namespace cesf;
using namespace cesf::materials;

namespace {

/// |got − ref| in units of the spacing of doubles at ref (2⁻¹⁰⁷⁴ for subnormal results).
long double ulpError(double got, long double ref) {
  const double r = static_cast<double>(ref);
  if (std::isinf(r)) return std::isinf(got) && (got > 0) == (r > 0) ? 0.0L : 1e300L;
  const double a = std::fabs(r);
  const double spacing = std::nextafter(a, std::numeric_limits<double>::infinity()) - a;
  return std::fabs(static_cast<long double>(got) - ref) / static_cast<long double>(spacing);
}

/// Values across the whole exponent range: m 2^e with m uniform in [1, 2), e uniform.
std::vector<double> acrossExponents(std::mt19937_64& rng, int eLo, int eHi, int n) {
  std::uniform_real_distribution<double> m(1.0, 2.0);
  std::uniform_int_distribution<int> e(eLo, eHi);
  std::vector<double> v(n);
  for (double& x : v) x = std::ldexp(m(rng), e(rng));
  return v;
}

/// The largest ulp error of f against ref over the arguments checked, and where.
template <class F, class Ref>
struct WorstUlp {
  F f;
  Ref ref;
  long double worst = 0;
  double at = 0;
  void operator()(double x) {
    const long double e = ulpError(f(x), ref(static_cast<long double>(x)));
    if (e > worst) {
      worst = e;
      at = x;
    }
  }
};
template <class F, class Ref>
WorstUlp(F, Ref) -> WorstUlp<F, Ref>;

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

}  // namespace

// The bound of 1 ulp is what the file's comment derives (the polynomial's remainder below
// 0.02 ulp, one rounding of the final sum, the Newton step's correction ≈ 1e-14 of the
// root) with room for the rounding of the reduction; glibc's exp is within 1 ulp as well.
TEST_CASE("elementary functions: exp within 1 ulp of the long double exp", "[materials]") {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> wide(-745.0, 709.7), unit(-1.0, 1.0), tiny(-1e-8, 1e-8);
  WorstUlp check{[](double x) { return expT(x); }, [](long double x) { return std::exp(x); }};
  for (int s = 0; s < 200000; ++s) check(wide(rng));
  for (int s = 0; s < 200000; ++s) check(unit(rng));
  for (int s = 0; s < 20000; ++s) check(tiny(rng));
  // The subnormal results (x < −708.4) and the edges of the range.
  std::uniform_real_distribution<double> sub(-745.1, -708.4);
  for (int s = 0; s < 20000; ++s) check(sub(rng));
  for (double x : {-745.13, -708.39, 709.78, 0.5 * std::log(2.0), -0.5 * std::log(2.0), 1.0, -1.0}) check(x);
  INFO("worst " << static_cast<double>(check.worst) << " ulp at x = " << check.at);
  CHECK(check.worst <= 1.0L);

  CHECK(expT(0.0) == 1.0);
  CHECK(expT(-0.0) == 1.0);
  CHECK(expT(std::numeric_limits<double>::infinity()) == std::numeric_limits<double>::infinity());
  CHECK(expT(-std::numeric_limits<double>::infinity()) == 0.0);
  CHECK(expT(710.0) == std::numeric_limits<double>::infinity());
  CHECK(expT(-746.0) == 0.0);
  CHECK(std::isnan(expT(std::numeric_limits<double>::quiet_NaN())));
}

TEST_CASE("elementary functions: cbrt within 1 ulp of the long double cbrt, exact on cubes", "[materials]") {
  std::mt19937_64 rng(1224);
  WorstUlp check{[](double x) { return cbrtT(x); }, [](long double x) { return std::cbrt(x); }};
  for (double x : acrossExponents(rng, -1022, 1023, 200000)) {
    check(x);
    check(-x);
  }
  std::uniform_real_distribution<double> nearOne(0.3, 3.0);  // the solid's J = det Fᵉ
  for (int s = 0; s < 200000; ++s) check(nearOne(rng));
  for (int s = 0; s < 20000; ++s) check(std::ldexp(nearOne(rng), -1070));  // subnormals
  check(std::numeric_limits<double>::denorm_min());
  check(std::numeric_limits<double>::max());
  INFO("worst " << static_cast<double>(check.worst) << " ulp at x = " << check.at);
  CHECK(check.worst <= 1.0L);

  // Exact cubes give their roots exactly (J = 1 at the unstrained state must give x = 1:
  // the stress there is then zero to the last bit, as with std::cbrt).
  for (int k = 1; k <= 100; ++k) {
    const double c = static_cast<double>(k) * k * k;
    CHECK(cbrtT(c) == static_cast<double>(k));
    CHECK(cbrtT(-c) == -static_cast<double>(k));
    CHECK(cbrtT(c / 1024.0 / 1024.0 / 1024.0) == static_cast<double>(k) / 1024.0);
  }
  CHECK(cbrtT(1.0) == 1.0);
  CHECK(sameBits(cbrtT(0.0), 0.0));
  CHECK(sameBits(cbrtT(-0.0), -0.0));
  CHECK(cbrtT(std::numeric_limits<double>::infinity()) == std::numeric_limits<double>::infinity());
  CHECK(cbrtT(-std::numeric_limits<double>::infinity()) == -std::numeric_limits<double>::infinity());
  CHECK(std::isnan(cbrtT(std::numeric_limits<double>::quiet_NaN())));
}

TEST_CASE("elementary functions: SIMD lanes equal the double bit for bit", "[materials]") {
  std::mt19937_64 rng(7);
  std::vector<double> xs = acrossExponents(rng, -1074 + 52, 1023, 4000);
  std::uniform_real_distribution<double> wide(-800.0, 800.0), nearOne(0.3, 3.0);
  for (int s = 0; s < 4000; ++s) xs.push_back(wide(rng));
  for (int s = 0; s < 4000; ++s) xs.push_back(-nearOne(rng));
  for (double x : {0.0, -0.0, 1.0, -1.0, std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::denorm_min(), 1e-310, -745.0, 709.0})
    xs.push_back(x);
  while (xs.size() % RealLanes::size() != 0) xs.push_back(2.0);
  int mismatches = 0;
  for (std::size_t s = 0; s < xs.size(); s += RealLanes::size()) {
    const RealLanes x([&](auto i) { return xs[s + i]; });
    const RealLanes e = expT(x), c = cbrtT(x);
    for (std::size_t i = 0; i < RealLanes::size(); ++i) {
      const double xi = xs[s + i];
      const bool okE = sameBits(e[i], expT(xi)) || (std::isnan(e[i]) && std::isnan(expT(xi)));
      const bool okC = sameBits(c[i], cbrtT(xi)) || (std::isnan(c[i]) && std::isnan(cbrtT(xi)));
      if (!okE || !okC) {
        ++mismatches;
        UNSCOPED_INFO("x = " << xi << ": exp " << e[i] << " vs " << expT(xi) << ", cbrt " << c[i] << " vs "
                             << cbrtT(xi));
      }
    }
  }
  CHECK(mismatches == 0);
}

TEST_CASE("elementary functions: dual numbers carry the derivatives", "[materials]") {
  for (double x : {0.37, 1.0, 2.5, -1.7}) {
    DualN<1, double> z(x);
    z.d[0] = 1.0;
    const DualN<1, double> e = expT(z), c = cbrtT(z);
    CHECK(e.v == expT(x));
    CHECK(e.d[0] == expT(x));
    CHECK(c.v == cbrtT(x));
    // d∛x/dx = 1/(3 ∛x²), to round-off (a few operations of relative error ε each).
    CHECK(c.d[0] == Approx(1.0 / (3.0 * std::cbrt(x) * std::cbrt(x))).epsilon(1e-15));
  }
}
