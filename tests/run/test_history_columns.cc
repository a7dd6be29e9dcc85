// Unit tests of the history.csv columns (run/history_columns.h): the names
// and units each kind of run writes, and a row computed from a given state,
// without a run.

#include "run/history_columns.h"

#include "common/csv.h"
#include "material/powder_material.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

namespace hotpress::run
{
  namespace
  {
    std::string num(const double v) { return format_number(v, 10); }

    std::size_t index_of(const std::vector<std::string> &names, const std::string &n)
    {
      const auto it = std::find(names.begin(), names.end(), n);
      EXPECT_NE(it, names.end()) << n;
      return std::size_t(it - names.begin());
    }

    /// Two spheres of radius r touching at the origin, no walls.
    dem::Specimen pair_specimen(const double r)
    {
      dem::Specimen s;
      s.x = {-r, r}, s.y = {0.0, 0.0}, s.z = {0.0, 0.0}, s.radius = {r, r};
      return s;
    }
  } // namespace

  TEST(HistoryColumns, ToolingOnlyColumnsInFileOrder)
  {
    const HistoryTable t(HistoryContent{false, false, false});
    const std::vector<std::string> expected = {
      "time_s", "time_min", "stage", "temperature_C", "target_stress_MPa", "die_radial_stress_MPa",
      "wall_shear_stress_MPa", "tooling_temperature_C", "bore_radial_strain", "bore_radial_displacement_m",
      "ram_travel_m", "max_von_mises_MPa", "max_hoop_stress_MPa"};
    EXPECT_EQ(t.names(), expected);
  }

  TEST(HistoryColumns, ParticleColumnsCarryTheirUnitsAndGrowWithTheRun)
  {
    const HistoryTable plain(HistoryContent{true, false, false});
    const HistoryTable pair(HistoryContent{true, true, false});
    const HistoryTable coupled(HistoryContent{true, false, true});
    const auto         n = plain.names();
    EXPECT_EQ(n.front(), "time_s");
    EXPECT_EQ(n.back(), "wall_time_s");
    EXPECT_EQ(n.size(), 38u); // with the envelope density, radius growth, solid volume error, mass scaling, equal period
    EXPECT_EQ(std::set<std::string>(n.begin(), n.end()).size(), n.size()); // unique
    // stresses in MPa, lengths in m, rates per s
    for (const char *c : {"punch_stress_MPa", "die_radial_stress_MPa", "specimen_height_m", "die_radius_m",
                          "densification_rate_per_s", "relative_density", "envelope_relative_density",
                          "radius_growth", "solid_volume_error", "phi_V", "time_step_s", "equal_period"})
      index_of(n, c);
    const auto np = pair.names();
    EXPECT_EQ(std::vector<std::string>(np.end() - 2, np.end()),
              (std::vector<std::string>{"centre_distance_m", "neck_radius_m"}));
    const auto nc = coupled.names();
    EXPECT_EQ(nc.size(), n.size() + 9);
    EXPECT_EQ(nc.back(), "interface_residual");
    index_of(nc, "bore_radial_strain");
    index_of(nc, "exchanges");
  }

  TEST(HistoryColumns, ToolingRowFromAGivenState)
  {
    coupling::ScheduleParameters p;
    p.room_temperature = 293.15;
    p.pressure         = 30e6;
    p.loading_time     = 100.0;
    const coupling::ProcessSchedule schedule(p);
    LoopState                       loop;
    loop.t = 50.0;
    InterfaceState in;
    in.last_loads.temperature                = 393.15;
    in.last_loads.radial_stress              = 7.5e6;
    in.last_loads.wall_shear_stress          = 1.5e6;
    in.tooling_state.bore_radial_strain      = 2.5e-4;
    in.tooling_state.max_von_mises           = 12e6;
    in.bore                                  = {0.0, 0.0, 100.0, 1.0}; // not used: tooling only
    const HistoryTable               t(HistoryContent{false, false, false});
    const HistoryRowSource           src{loop, in, schedule};
    const std::vector<std::string>   row   = t.row(src);
    const std::vector<std::string>   names = t.names();
    ASSERT_EQ(row.size(), names.size());
    EXPECT_EQ(row[index_of(names, "time_s")], "50");
    EXPECT_EQ(row[index_of(names, "time_min")], num(50.0 / 60.0));
    EXPECT_EQ(row[index_of(names, "stage")], "loading");
    EXPECT_EQ(row[index_of(names, "temperature_C")], "20");
    EXPECT_EQ(row[index_of(names, "target_stress_MPa")], "15"); // halfway up the ramp
    EXPECT_EQ(row[index_of(names, "die_radial_stress_MPa")], "7.5");
    EXPECT_EQ(row[index_of(names, "wall_shear_stress_MPa")], "1.5");
    EXPECT_EQ(row[index_of(names, "tooling_temperature_C")], "120");
    EXPECT_EQ(row[index_of(names, "bore_radial_strain")], num(2.5e-4)); // the tooling's own
    EXPECT_EQ(row[index_of(names, "max_von_mises_MPa")], "12");
  }

  TEST(HistoryColumns, CoupledRowShowsTheInterpolatedBoreStrain)
  {
    const coupling::ProcessSchedule schedule(coupling::ScheduleParameters{});
    LoopState                       loop;
    loop.t = 30.0;
    InterfaceState in;
    in.bore                             = {0.0, 1e-3, 60.0, 3e-3};
    in.tooling_state.bore_radial_strain = 3e-3;
    in.exchanges                        = 4;
    in.last_iterations                  = 3;
    in.last_residual                    = 1e-9;
    const dem::Specimen   specimen = pair_specimen(5e-6);
    const dem::DemSystem  dem(specimen, material::PowderMaterial{}, dem::DemParameters{});
    dem::Measurements     reference = dem::measure(dem);
    loop.current                    = reference;
    const HistoryTable     t(HistoryContent{true, true, true});
    const HistoryRowSource src{loop, in, schedule, &dem, &reference, 0.0, false, 1.0};
    const auto             row = t.row(src), names = t.names();
    EXPECT_EQ(row[index_of(names, "bore_radial_strain")], num(2e-3)); // halfway between the exchanges
    EXPECT_EQ(row[index_of(names, "exchanges")], "4");
    EXPECT_EQ(row[index_of(names, "interface_iterations")], "3");
    EXPECT_EQ(row[index_of(names, "interface_residual")], num(1e-9));
    EXPECT_EQ(row[index_of(names, "phi_V")], "1");   // the initial state: no shrinkage
    EXPECT_EQ(row[index_of(names, "punch_travel_m")], "0"); // no die
    EXPECT_EQ(row[index_of(names, "die_radius_m")], "0");
    EXPECT_EQ(row[index_of(names, "centre_distance_m")], num(1e-5));
    EXPECT_EQ(row[index_of(names, "neck_radius_m")], "0"); // not bonded yet
    EXPECT_EQ(row[index_of(names, "wall_time_s")], "1");
  }
} // namespace hotpress::run
