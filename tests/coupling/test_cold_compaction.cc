// The cold compaction scene (inputs/cold_compaction.prm) end to end: the
// pressure servo brings the upper punch to its target along the ramp without
// overshoot and holds it; the density rises a little under the load; the
// bottom punch carries less than the top (wall friction); unloading returns
// the punch stress to zero.
#include "scene_run_utils.h"
#include "tests/history_compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace hotpress;
using namespace hotpress::coupling;

TEST(ColdCompaction, ServoReachesAndHoldsItsTargetAndThePackingDensifies)
{
  const CsvTable h      = hotpress::testing::run_input("cold_compaction.prm", {}, "cold_compaction").history();
  const auto     t      = h.numeric_column("time_s");
  const auto     target = h.numeric_column("target_stress_MPa");
  const auto     top    = h.numeric_column("punch_stress_MPa");
  const auto     bottom = h.numeric_column("bottom_punch_stress_MPa");
  const auto     rho    = h.numeric_column("relative_density");
  const double   p      = 30.0;
  double max_over = 0.0, max_hold_dev = 0.0, rho_loaded = 0.0, bottom_loaded = 0.0;
  std::size_t hold_rows = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    {
      max_over = std::max(max_over, top[k] - target[k]);
      const bool holding = target[k] >= p - 1e-9 && t[k] >= 180.0 + 20.0; // 20 s after the ramp
      if (holding)
        {
          max_hold_dev = std::max(max_hold_dev, std::fabs(top[k] - p));
          rho_loaded = rho[k], bottom_loaded = bottom[k];
          ++hold_rows;
        }
    }
  std::printf("[cold] overshoot over the target %.3f MPa, hold deviation %.3f MPa over %zu rows; "
              "density %.4f -> %.4f loaded -> %.4f unloaded; bottom punch %.1f MPa\n",
              max_over, max_hold_dev, hold_rows, rho.front(), rho_loaded, rho.back(), bottom_loaded);
  ASSERT_GT(hold_rows, 5u);
  EXPECT_LT(max_over, 0.03 * p) << "no overshoot of the punch stress";
  EXPECT_LT(max_hold_dev, 0.02 * p) << "the target is held";
  EXPECT_GT(rho_loaded, rho.front() + 0.005) << "the density rises a little under the load";
  EXPECT_LT(rho_loaded, 0.75);
  EXPECT_LT(bottom_loaded, p) << "wall friction carries part of the load";
  EXPECT_GT(bottom_loaded, 0.5 * p);
  EXPECT_LT(std::fabs(top.back()), 0.5) << "unloaded";
}

TEST(ColdCompaction, SameSceneAndSeedGiveIdenticalHistoriesRunAfterRun)
{
  // two threads (the gather path), twice: every column but the wall clock equal as text
  auto run_once = [](const std::string &name) {
    return hotpress::testing::run_input("cold_compaction.prm", {"Run/threads=2", "Run/stop time [min]=1.5"}, name)
      .history();
  };
  hotpress::testing::expect_same_history(run_once("determinism_a"), run_once("determinism_b"));
}

// Quasi-static loading (docs/model.md sections 6.6 and 7.4): with the loading
// mass scaling, the punch-speed cap while loading and the settling force
// handed over, the kinetic/elastic energy ratio stays below 1e-2 once the
// punch carries half of the load, at 30 MPa as at 5 MPa, the packing is at
// rest when heating starts, and the bottom punch carries 35-75 % of the top
// (the wall-friction loss). The single mass scaling of the reference
// (loading mass scaling = mass scaling, cap = maximum punch speed) fails
// the same check: the loading is then dynamic.
namespace
{
  struct LoadingCheck
  {
    double max_ratio_loaded = 0.0; ///< over rows with the punch at >= half the target
    double ratio_at_end     = 0.0; ///< last loading row
    double top = 0.0, bottom = 0.0;
    bool   heating_started  = false;
  };

  LoadingCheck check_loading(const double p, std::vector<std::string> extra, const std::string &name)
  {
    std::vector<std::string> set = {"Process/pressure [MPa]=" + std::to_string(p), "Run/stop time [min]=4.6",
                                    "Process/max load hold time [min]=1.5", "Output/history interval [min]=0.1"};
    set.insert(set.end(), extra.begin(), extra.end());
    const CsvTable h     = hotpress::testing::run_input("cold_compaction.prm", set, name).history();
    const std::size_t stage_col = h.column("stage");
    const auto     top   = h.numeric_column("punch_stress_MPa");
    const auto     bot   = h.numeric_column("bottom_punch_stress_MPa");
    const auto     ratio = h.numeric_column("kinetic_elastic_ratio");
    LoadingCheck   c;
    for (std::size_t k = 0; k < h.rows.size(); ++k)
      {
        if (h.rows[k][stage_col] != "loading")
          {
            c.heating_started = true;
            break;
          }
        if (top[k] >= 0.5 * p)
          c.max_ratio_loaded = std::max(c.max_ratio_loaded, ratio[k]);
        c.ratio_at_end = ratio[k], c.top = top[k], c.bottom = bot[k];
      }
    std::printf("[loading %.0f MPa%s] kinetic/elastic <= %.3g with the punch at >= half the load, %.3g at the "
                "end; top %.2f MPa, bottom %.2f MPa (%.2f)\n",
                p, extra.empty() ? "" : ", single mass scaling", c.max_ratio_loaded, c.ratio_at_end, c.top, c.bottom,
                c.bottom / c.top);
    return c;
  }
} // namespace

TEST(ColdCompaction, LoadingIsQuasiStaticAt30And5MPa)
{
  for (const double p : {30.0, 5.0})
    {
      const LoadingCheck c = check_loading(p, {}, "quasi_static_" + std::to_string(int(p)));
      EXPECT_LT(c.max_ratio_loaded, 1e-2) << p << " MPa";
      EXPECT_TRUE(c.heating_started) << p << " MPa: the loading hold ends at rest";
      EXPECT_LT(c.ratio_at_end, 1e-3) << p << " MPa";
      EXPECT_NEAR(c.top, p, 0.02 * p);
      EXPECT_GT(c.bottom, 0.35 * c.top);
      EXPECT_LT(c.bottom, 0.75 * c.top);
    }
  const LoadingCheck single =
    check_loading(30.0, {"Time integration/loading mass scaling=1e17", "Pressure control/maximum loading speed [um/min]=6"},
                  "quasi_static_single_beta");
  EXPECT_GT(single.max_ratio_loaded, 1e-2) << "the check sees a dynamic loading";
}

// The load hold's mass scaling (docs/model.md section 6.6): after the ramp,
// beta rises from the loading's own while the packing rests, under the
// kinetic/elastic guard bounded by half the rest criterion. Against the hold
// at the loading's beta: fewer steps, the packing still at rest, heating at
// the same time, the same punch stresses and density to the end of the hold.
TEST(ColdCompaction, LoadHoldRaisesBetaWhileThePackingRests)
{
  struct Hold
  {
    double beta = 0, ratio = 0, top = 0, bottom = 0, rho = 0, t_end = 0, steps = 0;
  };
  auto run = [](const bool on, const std::string &name) {
    const CsvTable h = hotpress::testing::run_input(
                         "cold_compaction.prm",
                         {"Run/stop time [min]=4.6", "Output/history interval [min]=0.1",
                          std::string("Time integration/load hold mass scaling=") + (on ? "true" : "false")},
                         name)
                         .history();
    const std::size_t stage = h.column("stage");
    const auto beta = h.numeric_column("mass_scaling"), ratio = h.numeric_column("kinetic_elastic_ratio");
    const auto top = h.numeric_column("punch_stress_MPa"), bot = h.numeric_column("bottom_punch_stress_MPa");
    const auto rho = h.numeric_column("relative_density"), t = h.numeric_column("time_min");
    const auto steps = h.numeric_column("steps");
    Hold       r;
    for (std::size_t k = 0; k < h.rows.size() && h.rows[k][stage] == "loading"; ++k)
      r = {beta[k], ratio[k], top[k], bot[k], rho[k], t[k], steps[k]};
    return r;
  };
  const Hold on = run(true, "load_hold_on"), off = run(false, "load_hold_off");
  std::printf("[load hold] beta %.3g vs %.3g, kinetic/elastic %.3g vs %.3g, %.0f vs %.0f steps, rho %.5f vs %.5f\n",
              on.beta, off.beta, on.ratio, off.ratio, on.steps, off.steps, on.rho, off.rho);
  EXPECT_GT(on.beta, 10.0 * off.beta) << "beta rose in the hold";
  EXPECT_LT(on.steps, 0.85 * off.steps);
  EXPECT_LT(on.ratio, 0.5e-3) << "at rest: below half the rest criterion (1e-3)";
  EXPECT_NEAR(on.t_end, off.t_end, 0.11) << "min: heating starts at the same time";
  EXPECT_NEAR(on.top, off.top, 0.005 * off.top);
  EXPECT_NEAR(on.bottom, off.bottom, 0.005 * off.bottom);
  EXPECT_NEAR(on.rho, off.rho, 1e-4);
}
