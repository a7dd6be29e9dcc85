// Reduced versions of the extreme scenes in inputs/extreme/ (shortened with
// Run/stop time and, where the interesting part comes late, a faster
// heating rate). Each must either run stably -- finite state, relative
// density in [0, 1], mass conserved -- or stop early with a diagnostic
// naming the cause and the entry to change. Every extreme scene sets
// Run/maximum relative density = 1: the relative density (the wall-free core's,
// docs/model.md section 8.6) and the envelope density are checked, and an extreme
// case must never report a compact denser than solid; those that get there
// stop with the diagnostic naming that entry. Where a run completes but did
// not do what was asked (pressure not held, not quasi-static) it must say so
// in its warnings: never a silent wrong result.
#include "scene_run_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

using namespace hotpress;
using namespace hotpress::coupling;
namespace fs = std::filesystem;

namespace
{
  struct Outcome
  {
    bool                     completed = false;
    std::string              error;
    std::vector<std::string> warnings;
    std::vector<double>      rho, rho_envelope;
    double                   mass_change = NAN;
  };

  /// Runs inputs/extreme/<name>.prm into test_output/extreme/<name><suffix>.
  Outcome run_case(const std::string &name, std::vector<std::string> overrides,
                   const std::string &suffix = "")
  {
    const fs::path dir = fs::path(HOTPRESS_BINARY_DIR) / "test_output" / "extreme" / (name + suffix);
    Outcome        o;
    try
      {
        const run::RunResult r =
          hotpress::testing::run_input("extreme/" + name + ".prm", std::move(overrides), "extreme/" + name + suffix).result;
        o.completed       = true;
        o.warnings        = r.warnings;
        o.mass_change     = r.summary.at("results").at("mass_relative_change").number();
      }
    catch (const std::exception &e)
      {
        o.error = e.what();
      }
    if (fs::exists(dir / "history.csv"))
      {
        const CsvTable h = read_csv((dir / "history.csv").string());
        o.rho            = h.numeric_column("relative_density");
        o.rho_envelope   = h.numeric_column("envelope_relative_density");
      }
    std::printf("[extreme] %-18s %s%s; rho %.3f -> %.3f%s\n", name.c_str(),
                o.completed ? "completed" : "stopped: ", o.error.c_str(),
                o.rho.empty() ? NAN : o.rho.front(), o.rho.empty() ? NAN : o.rho.back(),
                o.warnings.empty() ? "" : ("; warning: " + o.warnings.back()).c_str());
    return o;
  }

  /// Stopped where the density passed 1, by the diagnostic that names the entry; every row written is <= 1.
  /// A dense extreme case: with mass conservation and the wall-free core
  /// density (docs/model.md sections 4.8, 8.6) it completes below full
  /// density; the envelope measure of the reference's model passed 1 here and
  /// the run then stopped at 'Run/maximum relative density' = 1, naming it.
  void expect_dense_but_not_beyond_solid(const Outcome &o)
  {
    ASSERT_FALSE(o.rho.empty()) << "history.csv keeps the rows";
    for (const auto *column : {&o.rho, &o.rho_envelope})
      for (const double r : *column)
        EXPECT_LE(r, 1.0);
    if (o.completed)
      EXPECT_GT(o.rho.back(), 0.9) << "the case densifies";
    else
      EXPECT_NE(o.error.find("passes 'Run/maximum relative density' = 1"), std::string::npos) << o.error;
  }

  bool has_warning(const Outcome &o, const std::string &part)
  {
    for (const auto &w : o.warnings)
      if (w.find(part) != std::string::npos)
        return true;
    return false;
  }

  /// Stable (finite, density in range, mass kept) or stopped with a diagnostic.
  void expect_stable_or_diagnosed(const Outcome &o)
  {
    if (!o.completed)
      {
        // a diagnostic names the cause and the entry to change (quoted)
        EXPECT_NE(o.error.find("'"), std::string::npos) << o.error;
        return;
      }
    ASSERT_FALSE(o.rho.empty());
    for (const auto *column : {&o.rho, &o.rho_envelope})
      for (const double r : *column)
        {
          EXPECT_TRUE(std::isfinite(r));
          EXPECT_GE(r, 0.0);
          EXPECT_LE(r, 1.0) << "no relative density above 1";
        }
    EXPECT_EQ(o.mass_change, 0.0) << "mass is conserved";
  }

  const std::string fast = "Process/heating rate [degC/min]=100";
} // namespace

TEST(Extreme, EveryExtremeSceneStopsBeforeADensityAbove1)
{
  std::size_t n = 0;
  for (const auto &e : fs::directory_iterator(fs::path(HOTPRESS_SOURCE_DIR) / "inputs" / "extreme"))
    if (e.path().extension() == ".prm")
      {
        ++n;
        const scene::Scene s = scene::load_scene(e.path().string());
        EXPECT_LE(s.run.max_relative_density, 1.0) << e.path();
      }
  EXPECT_GE(n, 12u);
}

TEST(Extreme, HoldingNearMeltingStaysBelowFullDensity)
{
  // at 1600 degC the density passes 1 a few minutes into holding (D_gb ~6x that at 1400 degC)
  expect_dense_but_not_beyond_solid(run_case("near_melting", {fast, "Run/stop time [min]=30"}));
}

TEST(Extreme, HeatingAt500DegreesPerMinuteSaysThePressureWasNotHeld)
{
  // with the fitted 181.9 kJ/mol the default cap (6 um/min) keeps the punch at
  // >= 86 % of its target through the 500 degC/min ramp; half of it makes the
  // specimen outrun the punch (13 % of the target at 7 min), which the run must say
  const Outcome o =
    run_case("fast_heating", {"Run/stop time [min]=12", "Pressure control/maximum punch speed [um/min]=3"});
  expect_stable_or_diagnosed(o);
  ASSERT_TRUE(o.completed) << o.error;
  EXPECT_TRUE(has_warning(o, "maximum punch speed")) << "the punch could not follow";
}

TEST(Extreme, ThreeHundredMegapascals)
{
  const Outcome o = run_case("high_pressure", {fast, "Run/stop time [min]=25"});
  expect_stable_or_diagnosed(o);
  expect_dense_but_not_beyond_solid(o);
}

TEST(Extreme, RigidWallsWithFriction08)
{
  // the stiffest contacts of the run (rigid die and punches); friction holds the powder at the bore
  const Outcome o = run_case("rigid_walls", {"Run/stop time [min]=6"});
  expect_stable_or_diagnosed(o);
  ASSERT_TRUE(o.completed) << o.error;
  EXPECT_GT(o.rho.back(), o.rho.front()) << "compacted by 100 MPa";
}

TEST(Extreme, SizeRatio50LoadsStably)
{
  // 0.4 to 20 um: the smallest particles set a time step ~8x that of the small specimen's smaller
  const Outcome o = run_case("size_ratio_50", {"Run/stop time [min]=3"});
  expect_stable_or_diagnosed(o);
  ASSERT_TRUE(o.completed) << o.error;
  const auto h = read_csv((fs::path(HOTPRESS_BINARY_DIR) / "test_output/extreme/size_ratio_50/history.csv").string());
  EXPECT_NEAR(h.numeric_column("punch_stress_MPa").back(), 30.0, 3.0) << "loaded to the target";
  EXPECT_LT(h.numeric_column("time_step_s").back(), 0.02) << "the 0.4 um particles set the step";
  EXPECT_GT(o.rho.back(), o.rho.front());
}

TEST(Extreme, UndampedAtSafetyFactor1)
{
  // no contact damping at the largest time step allowed: the explicit integration stays stable
  const Outcome o = run_case("undamped_safety_1", {"Run/stop time [min]=6"});
  expect_stable_or_diagnosed(o);
  ASSERT_TRUE(o.completed) << o.error;
}

TEST(Extreme, YoungsModulusTimesHundred)
{
  const Outcome o = run_case("stiff_particles", {"Run/stop time [min]=5"});
  expect_stable_or_diagnosed(o);
  ASSERT_TRUE(o.completed) << o.error;
}

TEST(Extreme, BarelyTouchingAtActivation)
{
  const Outcome o = run_case("barely_touching", {fast, "Run/stop time [min]=30"});
  expect_stable_or_diagnosed(o);
  ASSERT_TRUE(o.completed) << o.error;
}

TEST(Extreme, MassScaling1e20SaysItIsNotQuasiStatic)
{
  const Outcome o = run_case("beta_1e20", {fast, "Run/stop time [min]=30"});
  expect_stable_or_diagnosed(o);
  ASSERT_TRUE(o.completed) << o.error;
  EXPECT_TRUE(has_warning(o, "mass scaling")) << "inertia matters at beta = 1e20";
}

TEST(Extreme, SoftDieCoupledIteratedIsStable)
{
  const Outcome o = run_case("soft_die_coupled", {"Run/stop time [min]=5"});
  expect_stable_or_diagnosed(o);
  ASSERT_TRUE(o.completed) << o.error;
}

TEST(Extreme, SoftDieBeyondTheSmallStrainToolingModelStopsNamingTheBoreStrain)
{
  // the soft die's bore strain is ~0.02 at 4 min of loading (0.05 at 8 min in
  // the full scene): with the validity bound set below it, the run stops at an
  // exchange and says why, instead of running on with a bore the linear
  // tooling model cannot describe
  const Outcome o = run_case("soft_die_coupled",
                             {"Run/stop time [min]=5", "Coupling/maximum bore strain=0.01"}, "_bound");
  ASSERT_FALSE(o.completed);
  EXPECT_NE(o.error.find("bore radial strain"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("'Coupling/maximum bore strain' = 0.01"), std::string::npos) << o.error;
}

TEST(Extreme, FreeSinteringWithoutLoadSaysNothingHoldsThePacking)
{
  const Outcome o = run_case("free_sintering", {fast, "Run/stop time [min]=25"});
  expect_stable_or_diagnosed(o);
  ASSERT_TRUE(o.completed) << o.error;
  EXPECT_TRUE(has_warning(o, "without load"));
}

TEST(Extreme, SingleParticle)
{
  const Outcome o = run_case("single_particle", {"Process/isothermal duration [min]=2"});
  expect_stable_or_diagnosed(o);
  ASSERT_TRUE(o.completed) << o.error;
}

TEST(Extreme, TwoParticles)
{
  const Outcome o = run_case("two_particles", {"Process/isothermal duration [min]=5"});
  ASSERT_TRUE(o.completed) << o.error;
  EXPECT_EQ(o.mass_change, 0.0);
  EXPECT_TRUE(o.warnings.empty()) << o.warnings.front();
  EXPECT_GT(o.rho.back(), o.rho.front()) << "the pair approaches";
}
