// Unit tests of the results and diagnostics of a run (run/run_summary.h),
// from given statistics and rows, without a run.

#include "run/run_summary.h"

#include <gtest/gtest.h>

#include <string>

namespace hotpress::run
{
  namespace
  {
    using coupling::Stage;

    dem::Measurements measured(const double rho, const double top_stress, const double energy_ratio)
    {
      dem::Measurements m;
      m.relative_density = rho;
      m.top_stress       = top_stress;
      m.energy_ratio     = energy_ratio;
      return m;
    }

    bool contains(const std::string &s, const std::string &part) { return s.find(part) != std::string::npos; }
  } // namespace

  TEST(RunSummary, MaximumRateIsTrackedAfterLoadingOnly)
  {
    RunStatistics           s;
    const dem::Measurements m = measured(0.7, 30e6, 1e-4);
    record_row(s, RowInstant{10.0, Stage::loading, 293.15, 30e6, m, 5e-3, true});
    EXPECT_EQ(s.max_rate, 0.0); // compaction on loading does not count
    record_row(s, RowInstant{600.0, Stage::heating, 1200.0, 30e6, m, 2e-4, true});
    record_row(s, RowInstant{700.0, Stage::holding, 1673.15, 30e6, m, 1e-4, true});
    EXPECT_DOUBLE_EQ(s.max_rate, 2e-4);
    EXPECT_DOUBLE_EQ(s.t_max_rate, 600.0);
    EXPECT_DOUBLE_EQ(s.T_max_rate, 1200.0);
    EXPECT_DOUBLE_EQ(s.rho_at_max_rate, 0.7);
    EXPECT_DOUBLE_EQ(s.max_energy_ratio, 1e-4);
    EXPECT_TRUE(diagnostics(s).empty()); // all as asked
  }

  TEST(RunSummary, PunchStressBelowTheTargetIsDiagnosed)
  {
    RunStatistics s;
    record_row(s, RowInstant{1200.0, Stage::heating, 1300.0, 30e6, measured(0.8, 27e6, 0.0), 0.0, true});
    EXPECT_LT(s.worst_pressure_ratio, 0.0); // 90 %: held
    record_row(s, RowInstant{1260.0, Stage::heating, 1350.0, 30e6, measured(0.8, 15e6, 0.0), 0.0, true});
    record_row(s, RowInstant{1320.0, Stage::holding, 1673.15, 30e6, measured(0.8, 21e6, 0.0), 0.0, true});
    EXPECT_DOUBLE_EQ(s.worst_pressure_ratio, 0.5);
    EXPECT_DOUBLE_EQ(s.worst_pressure_time, 1260.0);
    const auto w = diagnostics(s);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_TRUE(contains(w[0], "the punch stress fell to 50 % of the target at t = 21 min")) << w[0];
    EXPECT_TRUE(contains(w[0], "maximum punch speed [um/min]"));
  }

  TEST(RunSummary, DynamicPackingIsFlaggedAfterThreeRowsRunning)
  {
    RunStatistics s;
    for (int k = 0; k < 2; ++k)
      record_row(s, RowInstant{60.0 * (20 + k), Stage::heating, 1000.0, 30e6, measured(0.8, 30e6, 5.0), 0.0, true});
    EXPECT_EQ(s.worst_dynamic_ratio, 0.0); // a transient
    record_row(s, RowInstant{60.0 * 22, Stage::heating, 1000.0, 30e6, measured(0.8, 30e6, 4.0), 0.0, true});
    EXPECT_DOUBLE_EQ(s.worst_dynamic_ratio, 4.0);
    EXPECT_DOUBLE_EQ(s.worst_dynamic_time, 60.0 * 22);
    EXPECT_FALSE(s.dynamic_without_load);
    auto w = diagnostics(s);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_TRUE(contains(w[0], "kinetic/elastic energy ratio 4 under load at t = 22 min")) << w[0];

    s.dynamic_without_load = true;
    w                      = diagnostics(s);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_TRUE(contains(w[0], "without load")) << w[0];
    EXPECT_TRUE(contains(w[0], "'Process/pressure [MPa]'"));
  }

  TEST(RunSummary, StageEndAndNotAtRest)
  {
    const std::string j = stage_end_json(Stage::loading, 240.0, measured(0.65, 0.0, 2e-3), 293.15);
    EXPECT_TRUE(contains(j, "\"stage_ended\""));
    EXPECT_TRUE(contains(j, "loading"));
    EXPECT_TRUE(contains(j, "240"));
    EXPECT_TRUE(contains(not_at_rest_warning(2e-3), "kinetic/elastic energy 0.002"));
  }

  TEST(RunSummary, ResultsFromGivenStatistics)
  {
    LoopState loop;
    loop.t                        = 3600.0;
    loop.steps                    = 1000;
    loop.current.relative_density = 0.9;
    loop.current.volume           = 0.8;
    loop.current.height           = 0.9;
    InterfaceState in;
    in.exchanges                        = 12;
    in.tooling_state.bore_radial_strain = 4e-3;
    RunStatistics st;
    st.max_rate            = 3e-4;
    st.T_max_rate          = 1673.15;
    st.balance_error       = 1e-6;
    st.max_iterations_used = 5;
    st.stages              = {"{\"stage_ended\": \"loading\"}"};
    dem::Measurements ref;
    ref.relative_density = 0.6;
    ref.volume           = 1.0;
    ref.height           = 1.0;

    SummaryInputs particles(loop, in, st);
    particles.reference = &ref;
    particles.threads   = 2;
    const Json p        = results_json(particles);
    EXPECT_EQ(p.at("final_relative_density").number(), 0.9);
    EXPECT_EQ(p.at("final_phi_V").number(), 0.8);
    EXPECT_NEAR(p.at("temperature_at_max_rate_C").number(), 1400.0, 1e-9);
    EXPECT_EQ(p.at("steps").number(), 1000.0);
    EXPECT_EQ(p.at("threads").number(), 2.0);
    EXPECT_FALSE(contains(p.dump(0), "exchanges")); // no tooling

    SummaryInputs coupled(loop, in, st);
    coupled.reference = &ref;
    coupled.tooling   = true;
    coupled.iterated  = true;
    const Json c      = results_json(coupled);
    EXPECT_EQ(c.at("exchanges").number(), 12.0);
    EXPECT_EQ(c.at("final_bore_radial_strain").number(), 4e-3);
    EXPECT_EQ(c.at("interface_balance_rel_error").number(), 1e-6);
    EXPECT_EQ(c.at("max_interface_iterations").number(), 5.0);

    SummaryInputs tooling(loop, in, st);
    tooling.tooling     = true;
    const std::string t = results_json(tooling).dump(0);
    EXPECT_FALSE(contains(t, "final_relative_density")) << t; // no particles
    EXPECT_FALSE(contains(t, "max_interface_iterations")) << t;
    EXPECT_TRUE(contains(t, "final_ram_travel_m")) << t;
  }
} // namespace hotpress::run
