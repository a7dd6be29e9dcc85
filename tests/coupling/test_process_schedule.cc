// Unit tests of the process schedule (coupling/process_schedule.h): the
// stages of hot pressing in order, T(t) and p(t) within each, the loading
// hold that ends at rest (or at its maximum), a stage that starts where the
// last was scheduled to end, the isothermal schedule, and the state a
// checkpoint restores.

#include "coupling/process_schedule.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hotpress::coupling
{
  namespace
  {
    /// A short hot-pressing schedule with round numbers.
    ScheduleParameters short_process()
    {
      ScheduleParameters p;
      p.room_temperature      = 300.0;
      p.pressure              = 30e6;
      p.loading_time          = 100.0;
      p.load_hold_time        = 50.0;
      p.max_load_hold_time    = 200.0;
      p.heating_rate          = 1.0;    // 300 -> 1300 K in 1000 s
      p.sintering_temperature = 1300.0;
      p.holding_time          = 500.0;
      p.cooling_rate          = 2.0;    // 1300 -> 500 K in 400 s
      p.final_temperature     = 500.0;
      p.unloading_time        = 60.0;
      p.unloaded_rest_time    = 30.0;
      return p;
    }
  } // namespace

  TEST(ProcessSchedule, LoadingRampsThePressureAtRoomTemperature)
  {
    const ProcessSchedule s(short_process());
    EXPECT_EQ(s.stage(), Stage::loading);
    EXPECT_DOUBLE_EQ(s.temperature(50.0), 300.0);
    EXPECT_DOUBLE_EQ(s.pressure(0.0), 0.0);
    EXPECT_DOUBLE_EQ(s.pressure(50.0), 15e6); // p t / t_load
    EXPECT_DOUBLE_EQ(s.pressure(150.0), 30e6); // held after the ramp
    EXPECT_TRUE(std::isnan(s.heating_start()));
  }

  TEST(ProcessSchedule, LoadingHoldEndsAtRestOrAtItsMaximum)
  {
    ProcessSchedule s(short_process());
    EXPECT_FALSE(s.update(120.0, true)); // at rest, but the hold is not over
    EXPECT_FALSE(s.update(200.0, false)); // not at rest, below the maximum
    EXPECT_TRUE(s.update(160.0, true));  // loading + hold, at rest
    EXPECT_EQ(s.stage(), Stage::heating);
    EXPECT_DOUBLE_EQ(s.heating_start(), 160.0);

    ProcessSchedule late(short_process());
    EXPECT_TRUE(late.update(300.0, false)); // loading + max hold: heating anyway
    EXPECT_EQ(late.stage(), Stage::heating);
  }

  TEST(ProcessSchedule, StagesFollowInOrderWithContinuousTemperature)
  {
    ProcessSchedule s(short_process());
    ASSERT_TRUE(s.update(150.0, true));
    EXPECT_DOUBLE_EQ(s.temperature(650.0), 800.0); // T_room + rate (t - t_h)
    // a step that overshoots the end of heating: holding starts at the scheduled end
    ASSERT_TRUE(s.update(1150.5, true));
    EXPECT_EQ(s.stage(), Stage::holding);
    EXPECT_DOUBLE_EQ(s.stage_start(), 1150.0);
    EXPECT_DOUBLE_EQ(s.temperature(1200.0), 1300.0);
    EXPECT_FALSE(s.update(1649.0, true));
    ASSERT_TRUE(s.update(1650.0, true));
    EXPECT_EQ(s.stage(), Stage::cooling);
    EXPECT_DOUBLE_EQ(s.temperature(1750.0), 1100.0); // Ts - rate (t - t_c)
    EXPECT_DOUBLE_EQ(s.pressure(1750.0), 30e6);
    ASSERT_TRUE(s.update(2050.0, true));
    EXPECT_EQ(s.stage(), Stage::unloading);
    EXPECT_DOUBLE_EQ(s.temperature(2060.0), 500.0);
    EXPECT_DOUBLE_EQ(s.pressure(2080.0), 15e6); // p (1 - e / t_unload)
    ASSERT_TRUE(s.update(2140.0, true));
    EXPECT_EQ(s.stage(), Stage::finished);
    EXPECT_DOUBLE_EQ(s.pressure(2200.0), 0.0);
    EXPECT_FALSE(s.update(9999.0, true));
  }

  TEST(ProcessSchedule, EstimatedEndIsExactOnceHeatingStarted)
  {
    ProcessSchedule s(short_process());
    const double    tail = 1000.0 + 500.0 + 400.0 + 60.0 + 30.0;
    EXPECT_DOUBLE_EQ(s.estimated_end(), 100.0 + 50.0 + tail);
    ASSERT_TRUE(s.update(170.0, true));
    EXPECT_DOUBLE_EQ(s.estimated_end(), 170.0 + tail);
    EXPECT_DOUBLE_EQ(s.peak_temperature(), 1300.0);
  }

  TEST(ProcessSchedule, IsothermalIsOneHoldingStage)
  {
    ScheduleParameters p;
    p.kind                   = ScheduleKind::isothermal;
    p.isothermal_temperature = 1673.15;
    p.isothermal_duration    = 100.0;
    p.pressure               = 0.0;
    ProcessSchedule s(p);
    EXPECT_EQ(s.stage(), Stage::holding);
    EXPECT_DOUBLE_EQ(s.temperature(10.0), 1673.15);
    EXPECT_DOUBLE_EQ(s.estimated_end(), 100.0);
    EXPECT_FALSE(s.update(99.0, false));
    EXPECT_TRUE(s.update(100.0, false));
    EXPECT_EQ(s.stage(), Stage::finished);
  }

  TEST(ProcessSchedule, StateRoundTripsForCheckpoints)
  {
    ProcessSchedule a(short_process());
    ASSERT_TRUE(a.update(160.0, true));
    ProcessSchedule b(short_process());
    b.set_state(a.state());
    EXPECT_EQ(b.stage(), Stage::heating);
    EXPECT_DOUBLE_EQ(b.stage_start(), 160.0);
    EXPECT_DOUBLE_EQ(b.heating_start(), 160.0);
    EXPECT_DOUBLE_EQ(b.temperature(260.0), a.temperature(260.0));
  }

  TEST(ProcessSchedule, RejectsImpossibleSchedules)
  {
    ScheduleParameters p = short_process();
    p.heating_rate       = 0.0;
    EXPECT_THROW(ProcessSchedule{p}, std::invalid_argument);
    p                       = short_process();
    p.sintering_temperature = 200.0;
    EXPECT_THROW(ProcessSchedule{p}, std::invalid_argument);
    EXPECT_STREQ(stage_name(Stage::cooling), "cooling");
  }
} // namespace hotpress::coupling
