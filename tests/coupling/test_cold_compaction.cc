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
    return hotpress::testing::run_input("cold_compaction.prm", {"Run/threads=2", "Run/stop time [min]=4"}, name)
      .history();
  };
  hotpress::testing::expect_same_history(run_once("determinism_a"), run_once("determinism_b"));
}
