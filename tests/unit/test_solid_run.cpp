// The solid run from a deck (run.physics = "solid"): the initial data of [solid.init]
// (oblique Riemann states rotated by eq. 126, the acoustic plane wave), and a whole run's
// summary with the constraint histories of §6.2.3–6.2.4.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/ModuleSchemas.hpp"
#include "app/Run.hpp"
#include "app/RunSolidImpl.hpp"
#include "io/Deck.hpp"
#include "io/Plotfile.hpp"
#include "materials/Presets.hpp"

using namespace cesf;
using materials::Mat3;
using materials::Vec3;

namespace {

const char* kHead = R"(
[[material]]
name = "copper"
model = "elastic-plastic-solid"
preset = "copper"

[solid]
material = "copper"
)";

io::Deck deckOf(const std::string& text) {
  app::registerModuleSchemas();
  return io::Deck::fromString(text + kHead, "test.toml");
}

/// Options of a run without progress bar or echo, in a fresh folder `name` under the
/// temporary directory.
app::RunOptions quietRunIn(const std::string& name) {
  app::RunOptions opt;
  opt.outDir = (std::filesystem::temp_directory_path() / name).string();
  std::filesystem::remove_all(opt.outDir);
  opt.progress = false;
  opt.echoLog = false;
  return opt;
}

}  // namespace

TEST_CASE("solid init: an oblique Riemann problem holds the tube's states rotated into the grid", "[solid]") {
  const io::Deck deck = deckOf(R"(
[run]
dim = 2
t_end = 0.1
physics = "solid"
[grid]
cells = [16, 16]
lo = [0.0, 0.0]
hi = [1.0, 1.0]
[riemann]
x0 = 0.7
[riemann.left]
material = "copper"
v = [0.3, 0.1, 0.0]
g = [1.02, 1.0, 1.0]
[riemann.right]
material = "copper"
[solid.init]
kind = "riemann"
normal = [1.0, 1.0, 0.0]
)");
  const auto model = app::solidModel(deck);
  const PhysBC<2> bc = app::makePhysBC<2>(deck, solid::SolidPhysics::parities());
  const ProblemDomain<2> dom = app::makeDomain<2>(deck, bc);
  const BoxLayout<2> layout(dom, 32, 1);
  LevelData<2> U(layout, solid::kNumCons, 0);
  solid::fillSolidInit(U, deck, *model);
  // The tube's left state: ρ = ρ₀ det g, 𝓔 at zero thermal energy; its stress in the tube
  // frame, rotated, must be the model's stress of the grid state (isotropy, eq. 126).
  const Vec3 n = Vec3(1, 1, 0).normalized();
  const Mat3 R = solid::tubeRotation(Vec3(1, 1, 0));
  CHECK((R.col(0) - n).norm() <= 1e-15);
  CHECK((R.transpose() * R - Mat3::Identity()).norm() <= 1e-15);
  materials::SolidState tube;
  tube.g = Vec3(1.02, 1, 1).asDiagonal();
  tube.rho = model->referenceDensity() * tube.g.determinant();
  tube.v = Vec3(0.3, 0.1, 0);
  tube.e = model->energyWithZeroThermal(tube.g, tube.Fp, 0.0);
  const Mat3 sigmaTube = model->stress(tube);
  int left = 0, right = 0, cut = 0;
  const ConstView u = U[0].constView();
  forEachCell(U.validBox(0), [&](int i, int j, int) {
    const Real s = ((i + 0.5) / 16 + (j + 0.5) / 16) / std::sqrt(2.0);  // n·x at the centre
    const materials::SolidState st = materials::toPrimitive(solid::conservedFrom(&u(i, j, 0, 0), u.sn));
    if (s < 0.7 - 0.05) {  // the plane is more than half a cell diagonal away: pure left
      ++left;
      CHECK((st.v - R * tube.v).norm() <= 1e-14);
      CHECK((model->stress(st) - R * sigmaTube * R.transpose()).norm() <= 1e-12 * sigmaTube.norm());
      CHECK(st.rho == Approx(tube.rho).epsilon(1e-14));
    } else if (s > 0.7 + 0.05) {
      ++right;
      CHECK(st.v.norm() <= 1e-15);
      CHECK(st.rho == Approx(model->referenceDensity()).epsilon(1e-15));
    } else {
      ++cut;  // mixed by the half-space's exact fraction
      CHECK(st.rho >= model->referenceDensity() - 1e-12);
      CHECK(st.rho <= tube.rho + 1e-12);
    }
  });
  CHECK(left > 0);
  CHECK(right > 0);
  CHECK(cut > 0);
}

TEST_CASE("solid init: the plane wave is a right-going acoustic wave of its family", "[solid]") {
  for (const char* family : {"longitudinal", "shear"}) {
    const io::Deck deck = deckOf(std::string(R"(
[run]
dim = 2
t_end = 0.1
physics = "solid"
[grid]
cells = [8, 8]
lo = [0.0, 0.0]
hi = [1.0, 2.0]
[boundary]
x_lo = "periodic"
x_hi = "periodic"
y_lo = "periodic"
y_hi = "periodic"
[solid.init]
kind = "wave"
amplitude = 1e-6
wavevector = [1, 1, 0]
wave = ")") + family + "\"\n");
    const auto model = app::solidModel(deck);
    const solid::SolidWave w = solid::solidWave(*model, deck, Vec3::Zero(), Vec3(1, 2, 1));
    const Vec3 n = w.k.normalized();
    INFO(family << ": c = " << w.c << ", p = " << w.p.transpose());
    if (std::string(family) == "longitudinal") {
      CHECK(std::fabs(std::fabs(w.p.dot(n)) - 1) <= 1e-12);  // undeformed isotropic: p ∥ n
    } else {
      CHECK(std::fabs(w.p.dot(n)) <= 1e-12);  // p ⟂ n, in the plane (default e_z × n)
      CHECK(std::fabs(w.p(2)) <= 1e-12);
    }
    // A right-going simple wave carries δ(σn) = −ρ₀ c δv (the characteristic relation of
    // ρ v_t = ∂_s(σ n)): with δv = −ε c sin θ p, δ(σn) = ρ₀ c² ε sin θ p, to O(ε²).
    materials::SolidState s0 = w.background;
    const Mat3 sig0 = model->stress(s0);
    const Vec3 x(0.1, 0.2, 0);
    const materials::SolidState s = w.at(*model, x, 0.0);
    const Real sn = std::sin(w.k.dot(x));
    const Vec3 dTraction = (model->stress(s) - sig0) * n;
    const Vec3 expect = s0.rho * w.c * w.c * w.eps * sn * w.p;
    INFO("relative deviation " << (dTraction - expect).norm() / expect.norm());
    // The deviation is the second-order elastic response, O(ε) relative with a coefficient
    // of a few for copper (K′₀S ≈ 5; measured 1.8ε longitudinal, 1.0ε shear): bound 10ε.
    // A wrong speed, sign or polarization would be O(1).
    CHECK((dTraction - expect).norm() <= 10 * w.eps * expect.norm());
    CHECK((s.v + w.eps * w.c * sn * w.p).norm() <= 1e-15);
  }
}

TEST_CASE("solid run: a deck's run reports the constraints per step and conserves on a periodic bar", "[solid]") {
  const std::string text = R"(
[run]
dim = 1
t_end = 0.02
cfl = 0.5
physics = "solid"
[grid]
cells = [64]
lo = [0.0]
hi = [1.0]
[boundary]
x_lo = "periodic"
x_hi = "periodic"
[output]
plot_interval = 0
[solid.init]
kind = "regions"
v = [-0.05, 0.0, 0.0]
[[solid.init.region]]
shape = { type = "box", lo = [0.25], hi = [0.75] }
v = [0.05, 0.0, 0.0]
)";
  const io::Deck deck = deckOf(text);
  const app::RunOptions opt = quietRunIn("cesf_test_solid_run");
  const std::string dir = opt.outDir;
  const app::RunSummary s = app::runDeck(deck, opt);
  REQUIRE(s.steps > 0);
  REQUIRE(s.series.size() == 3);
  for (const auto& [name, h] : s.series) CHECK(h.size() == static_cast<std::size_t>(s.steps) + 1);
  // Uniaxial strain along x: ρ = ρ₀ g₁₁ is kept exactly by the two conservation laws with
  // the same flux (eq. 93), so det g − ρ/ρ₀ and ∇×gᵀ (no transverse variation) stay at
  // round-off; det Fᵖ is rescaled to 1 after each plastic return (§6.2.3).
  for (const auto& [name, v] : s.metrics) {
    INFO(name << " = " << v);
    if (name.rfind("constraint.", 0) == 0) CHECK(std::fabs(v) <= 1e-13);
  }
  // Mass, momentum and energy: periodic, flux form; a few n·1e-16 relative.
  for (const auto& t : s.totals) {
    if (t.name != "density" && t.name != "energy_density" && t.name != "momentum_x") continue;
    INFO(t.name << ": " << t.initial << " -> " << t.final);
    CHECK(std::fabs(t.final - t.initial) <= 1e-13 * std::max(std::fabs(t.initial), 0.05 * 8.93));
  }
  std::ifstream in(dir + "/summary.json");
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK(ss.str().find("\"constraint.detg_error\": [") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("solid run: a state that loses hyperbolicity stops the run with a diagnosis, the plotfiles intact",
          "[solid]") {
  // Halves of a copper bar pulled apart at 1.5 km/s each: the tension runs past the end of
  // the model's hyperbolic range (c² = 0, the tensile limit of docs/reference.md) within
  // a few steps, and 𝒜_xx gets a negative eigenvalue. The run must stop with the step,
  // the cell and its state, and keep the plotfiles written before (every 5 steps).
  const std::string text = R"(
[run]
dim = 1
t_end = 1.0
cfl = 0.7
physics = "solid"
[grid]
cells = [200]
lo = [0.0]
hi = [10.0]
[output]
plot_interval = 5
[riemann]
x0 = 5.0
[riemann.left]
material = "copper"
v = [-1.5, 0.0, 0.0]
[riemann.right]
material = "copper"
v = [1.5, 0.0, 0.0]
[solid.init]
kind = "riemann"
)";
  const io::Deck deck = deckOf(text);
  const app::RunOptions opt = quietRunIn("cesf_test_solid_fail");
  const std::string dir = opt.outDir;
  std::string msg;
  try {
    app::runDeck(deck, opt);
  } catch (const RunError& e) {
    msg = e.what();
  }
  INFO(msg);
  REQUIRE(!msg.empty());
  CHECK(msg.find("step ") != std::string::npos);
  CHECK(msg.find("cell (") != std::string::npos);
  CHECK(msg.find("rho = ") != std::string::npos);   // the state
  CHECK(msg.find("eigenvalue") != std::string::npos);  // what went wrong
  // The plotfiles written before the failure are whole (written to a temporary name and
  // renamed): the last one reads back with every field and its step.
  // The failing state has a plotfile of its own (plt<step>_failed.h5, stresses NaN where
  // the state has none), and summary.json the failure record.
  std::vector<std::string> plots, failed;
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    const std::string name = f.path().filename().string();
    CHECK(name.find(".tmp") == std::string::npos);
    if (name.rfind("plt", 0) != 0) continue;
    (name.find("_failed") != std::string::npos ? failed : plots).push_back(f.path().string());
  }
  std::sort(plots.begin(), plots.end());
  REQUIRE(plots.size() >= 2);
  const io::PlotfileContents last = io::readPlotfile(plots.back());
  CHECK(last.iteration > 0);
  CHECK(last.iteration % 5 == 0);
  CHECK(last.components.size() == solid::conservedNames().size() + solid::derivedNames().size());
  REQUIRE(failed.size() == 1);
  CHECK(io::readPlotfile(failed[0]).iteration > last.iteration);
  std::ifstream sj(dir + "/summary.json");
  const std::string summary((std::istreambuf_iterator<char>(sj)), std::istreambuf_iterator<char>());
  CHECK(summary.find("\"status\": \"failed\"") != std::string::npos);
  CHECK(summary.find("\"phase\": \"solid\"") != std::string::npos);
  CHECK(summary.find("\"cell\": [") != std::string::npos);
  std::filesystem::remove_all(dir);
}
