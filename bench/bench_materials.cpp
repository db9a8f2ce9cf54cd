// Material-model kernels on one core: stress evaluations (eq. 101), acoustic-tensor
// eigen-decompositions (eqs. 135, 139) and plastic returns (eqs. 118–120) per second,
// for the copper preset over a set of compressed, sheared and plastically deformed states;
// and the solid's characteristic decomposition (eqs. 134, 138) per cell and direction.
#include <benchmark/benchmark.h>

#include <vector>

#include "materials/ElasticSolid.hpp"
#include "materials/IdealGas.hpp"
#include "materials/Presets.hpp"
#include "solid/SolidEigen.hpp"

using namespace cesf;
using namespace cesf::materials;

namespace {

/// 64 states: ρ/ρ₀ in [0.8, 1.6], simple shears up to `shear`, Fᵖ ≠ I, 𝓔 with 𝓔_t > 0.
std::vector<SolidState> states(const ElasticPlasticSolid& m, double shear) {
  std::vector<SolidState> v;
  for (int k = 0; k < 64; ++k) {
    const double r = 0.8 + 0.8 * (k % 8) / 7.0, s = shear * (k / 8) / 7.0;
    Mat3 F = std::cbrt(1.0 / r) * Mat3::Identity();
    F(0, 1) += s;
    F(2, 0) += 0.3 * s;
    Mat3 Fp = Mat3::Identity();
    Fp(1, 2) = 0.05 * (k % 3);
    SolidState st;
    st.Fp = Fp;
    st.g = (F * Fp).inverse();
    st.rho = m.params().rho0 * st.g.determinant();
    st.kappa = 0.1 * (k % 4);
    st.e = m.energy(st.g, st.Fp, st.kappa, 2e-4);
    v.push_back(st);
  }
  return v;
}

/// Cauchy stress (closed form, with state checks and the eq. 121 energy split).
void BM_SolidStress(benchmark::State& state) {
  const ElasticPlasticSolid cu(copperSolid());
  const auto v = states(cu, 0.01);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cu.stress(v[i++ & 63]));
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()));
}
BENCHMARK(BM_SolidStress);

/// Acoustic tensor 𝒜_nn (3 complex-step stress evaluations) and its eigen-decomposition.
void BM_AcousticModes(benchmark::State& state) {
  const ElasticPlasticSolid cu(copperSolid());
  const auto v = states(cu, 0.01);
  const Vec3 n = Vec3(0.3, -0.5, 0.81).normalized();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cu.acousticModes(v[i++ & 63], n));
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()));
}
BENCHMARK(BM_AcousticModes);

/// The per-cell wave data of a direction (σ e_d, acoustic decomposition, speeds), eq. (139).
void BM_SolidMakeWaves(benchmark::State& state) {
  const ElasticPlasticSolid cu(copperSolid());
  const auto v = states(cu, 0.01);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solid::makeWaves(cu, v[i & 63], static_cast<int>(i % 3)));
    ++i;
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()));
}
BENCHMARK(BM_SolidMakeWaves);

/// Wave amplitudes α = L dq and back, dq = X α (eq. 138), of one cell: the closed forms
/// the tracing applies per cell and direction.
void BM_SolidAmplitudesSynthesize(benchmark::State& state) {
  const ElasticPlasticSolid cu(copperSolid());
  const auto v = states(cu, 0.01);
  std::vector<solid::SolidWaves> w;
  for (std::size_t k = 0; k < v.size(); ++k) w.push_back(solid::makeWaves(cu, v[k], static_cast<int>(k % 3)));
  Real dq[solid::kNumPrim], alpha[solid::kNumWaves];
  for (int c = 0; c < solid::kNumPrim; ++c) dq[c] = 1e-3 * (c + 1);
  std::size_t i = 0;
  for (auto _ : state) {
    solid::amplitudes(w[i++ & 63], dq, alpha);
    solid::synthesize(w[i & 63], alpha, dq);
    benchmark::DoNotOptimize(dq);
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()));
}
BENCHMARK(BM_SolidAmplitudesSynthesize);

/// Bulk modulus of eqs. (155)–(156): 9 complex-step stress evaluations and a 6×6 inverse.
void BM_BulkModulus(benchmark::State& state) {
  const ElasticPlasticSolid cu(copperSolid());
  const auto v = states(cu, 0.01);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cu.bulkModulus(v[i++ & 63]));
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()));
}
BENCHMARK(BM_BulkModulus);

/// Plastic return of trial states outside the yield surface (shears up to 5 %).
void BM_PlasticReturn(benchmark::State& state) {
  const ElasticPlasticSolid cu(copperSolid());
  auto v = states(cu, 0.05);
  std::vector<SolidState> plastic;
  for (const auto& s : v)
    if (cu.yieldFunction(s) > 0) plastic.push_back(s);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cu.plasticReturn(plastic[i++ % plastic.size()]));
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()));
  state.counters["states"] = static_cast<double>(plastic.size());
}
BENCHMARK(BM_PlasticReturn);

/// Ideal-gas pressure and sound speed (eqs. 103, c² = γP/ρ), the fluid's EOS call.
void BM_GasPressureSoundSpeed(benchmark::State& state) {
  const ReactingIdealGas gas(pbx9404LikeGas());
  double rho = 1.84, e = 3.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gas.pressure(rho, e) + gas.soundSpeedSquared(rho, e));
    rho += 1e-9;
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations()));
}
BENCHMARK(BM_GasPressureSoundSpeed);

}  // namespace
