// Consistency of the two-way coupled runs (docs/model.md section 9) on the first 10 min
// of process I (small specimen, one thread): loading to 30 MPa, hold, and the
// start of heating, where the powder is elastic and frictional and the
// tooling carries the load.
//
//  * stiff, non-expanding tooling reproduces the rigid-wall run;
//  * the traction integrated over the FEM interface equals the DEM wall
//    stress times the interface area at every exchange;
//  * staggered: the bore-strain error falls as the coupling interval shrinks
//    (the observed order is printed);
//  * staggered and iterated agree on the graphite die, where staggered is
//    stable; on a die of graphite modulus / 100 staggered is unstable (the
//    bore opens and closes from one exchange to the next) while iterated
//    stays smooth;
//  * with no load and no sintering the bore follows the graphite's and the
//    particles the NiAl's thermal expansion.
#include "common/csv.h"
#include "common/units.h"
#include "run/process_run.h"
#include "scene/scene.h"
#include "coupling/interface_maps.h"
#include "scene_run_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

using namespace hotpress;
using namespace hotpress::coupling;
namespace fs = std::filesystem;

namespace
{
  const std::string inputs = std::string(HOTPRESS_SOURCE_DIR) + "/inputs/";

  struct RunRecord
  {
    Json                                       summary;
    std::vector<std::map<std::string, double>> rows; ///< numeric history columns
    double column(std::size_t row, const std::string &name) const { return rows.at(row).at(name); }
  };

  /// Runs @p scene_file with @p overrides (plus one thread, no plots, 10 min)
  /// into a fresh directory and reads its history back.
  RunRecord run_case(const std::string &name, const std::string &scene_file, std::vector<std::string> overrides,
          const double stop_min = 10.0)
  {
    overrides.push_back("Run/stop time [min]=" + std::to_string(stop_min));
    // these checks compare tooling models and coupling schemes; how
    // quasi-static the loading is does not enter them (test_cold_compaction
    // checks it), and one mass scaling keeps them 3x cheaper
    overrides.push_back("Time integration/loading mass scaling=1e17");
    overrides.push_back("Pressure control/maximum loading speed [um/min]=6");
    // nor does the slow-flow mass scaling: its guard follows the measured
    // kinetic energy, so two tooling models would run at different time
    // steps and their history rows at times up to a step (0.5 s) apart
    overrides.push_back("Time integration/slow-flow mass scaling cap=1");
    const hotpress::testing::SceneRun sr = hotpress::testing::run_input(scene_file, std::move(overrides), "coupled/" + name);
    RunRecord               r;
    r.summary            = sr.result.summary;
    const CsvTable table = sr.history();
    for (const auto &row : table.rows)
      {
        std::map<std::string, double> m;
        for (std::size_t c = 0; c < table.header.size(); ++c)
          {
            char        *end = nullptr;
            const double v   = std::strtod(row[c].c_str(), &end);
            if (!row[c].empty() && end && *end == '\0')
              m[table.header[c]] = v;
          }
        r.rows.push_back(m);
      }
    return r;
  }

  double max_difference(const RunRecord &a, const RunRecord &b, const std::string &column)
  {
    EXPECT_EQ(a.rows.size(), b.rows.size()) << column;
    double d = 0.0;
    for (std::size_t k = 0; k < std::min(a.rows.size(), b.rows.size()); ++k)
      {
        EXPECT_NEAR(a.column(k, "time_s"), b.column(k, "time_s"), 0.2) << "history row " << k;
        d = std::max(d, std::fabs(a.column(k, column) - b.column(k, column)));
      }
    return d;
  }

  // graphite modulus / 100: a test of the coupling's stability, with bore
  // strains of 0.02-0.2, so beyond the small-strain bound a run keeps by default
  const std::vector<std::string> soft_die = {
    "Tooling/Graphite/Young's modulus [GPa]=20:0.105, 1400:0.115", "Coupling/maximum bore strain=1"};
} // namespace

TEST(Coupled, StiffNonExpandingToolingReproducesRigidWalls)
{
  const RunRecord rigid = run_case("rigid", "process_I.prm", {"Die/bore expansion=none"});
  const RunRecord stiff = run_case("stiff", "process_I_coupled.prm",
                        {"Tooling/Graphite/Young's modulus [GPa]=20:1000",
                         "Tooling/Graphite/mean thermal expansion [1/K]=20:0"});
  const double d_rho = max_difference(rigid, stiff, "relative_density");
  std::printf("[coupled] stiff non-expanding tooling vs rigid walls: max |d rho| = %.2e, "
              "max bore strain %.2e\n",
              d_rho, stiff.column(stiff.rows.size() - 1, "bore_radial_strain"));
  EXPECT_LT(d_rho, 1e-3);
  EXPECT_GT(rigid.column(rigid.rows.size() - 1, "punch_stress_MPa"), 25.0) << "loaded";
  // the bore of a ~100 times stiffer die (the largest modulus a scene
  // accepts) moves ~1e-5 under 30 MPa (the graphite die: ~1e-3)
  for (const auto &row : stiff.rows)
    EXPECT_LT(std::fabs(row.at("bore_radial_strain")), 2.5e-5);
  // balance of the interface at every exchange (the run records the worst)
  EXPECT_LT(stiff.summary.at("results").at("interface_balance_rel_error").number(), 1e-10);
  // one exchange at t = 0 and one every 30 s up to 10 min
  EXPECT_EQ(stiff.summary.at("results").at("exchanges").number(), 20.0);
}

TEST(Coupled, StaggeredErrorFallsWithTheCouplingInterval)
{
  // reference: the shortest interval; errors in the bore strain history
  const RunRecord ref = run_case("interval_3.75", "process_I_coupled.prm", {"Coupling/interval [s]=3.75"});
  std::vector<double> intervals = {60.0, 30.0, 15.0}, errors;
  for (const double h : intervals)
    {
      const RunRecord r = run_case("interval_" + std::to_string(int(h)), "process_I_coupled.prm",
                        {"Coupling/interval [s]=" + std::to_string(h)});
      errors.push_back(max_difference(r, ref, "bore_radial_strain"));
    }
  const double scale = ref.column(ref.rows.size() - 1, "bore_radial_strain");
  for (std::size_t k = 0; k < intervals.size(); ++k)
    std::printf("[coupled] staggered, interval %5.1f s: max bore-strain error %.3e (%.2f %%)\n",
                intervals[k], errors[k], 100.0 * errors[k] / scale);
  const double order = std::log(errors[0] / errors[2]) / std::log(intervals[0] / intervals[2]);
  std::printf("[coupled] observed order of the staggered scheme: %.2f\n", order);
  EXPECT_GT(errors[0], errors[2]);
  EXPECT_GT(order, 0.5);
  // the staggered bore strain lags the load by about one interval: during
  // the 3 min load ramp that is ~1/12 of the load per 15 s
  EXPECT_LT(errors[2], 0.25 * scale);
  // the iterated scheme converges the loads within each interval: at 30 s it
  // is closer to the reference than staggered at 30 s
  const RunRecord it = run_case("interval_iterated_30", "process_I_coupled.prm",
                           {"Coupling/scheme=iterated", "Coupling/tolerance=1e-7"});
  const double e_it = max_difference(it, ref, "bore_radial_strain");
  std::printf("[coupled] iterated, interval  30.0 s: max bore-strain error %.3e (%.2f %%), "
              "iterations <= %g\n",
              e_it, 100.0 * e_it / scale, it.summary.at("results").at("max_interface_iterations").number());
  EXPECT_LT(e_it, errors[1]);
}

TEST(Coupled, StaggeredAndIteratedAgreeOnTheGraphiteDie)
{
  const RunRecord st = run_case("graphite_staggered", "process_I_coupled.prm", {"Coupling/scheme=staggered"});
  const RunRecord it = run_case("graphite_iterated", "process_I_coupled.prm",
                     {"Coupling/scheme=iterated", "Coupling/tolerance=1e-7"});
  const double d_rho  = max_difference(st, it, "relative_density");
  const double d_bore = max_difference(st, it, "bore_radial_strain");
  const double scale  = it.column(it.rows.size() - 1, "bore_radial_strain");
  std::printf("[coupled] graphite die, 30 s: staggered vs iterated max |d rho| = %.2e, max |d "
              "bore strain| = %.2e (final %.3e), iterations <= %g\n",
              d_rho, d_bore, scale, it.summary.at("results").at("max_interface_iterations").number());
  EXPECT_LT(d_rho, 2e-3);
  // the bore strains differ by staggered's lag of one interval (the
  // interval test above): within 40 % of the final strain during the ramp
  EXPECT_LT(d_bore, 0.4 * std::fabs(scale));
  EXPECT_EQ(it.summary.at("results").at("unconverged_intervals").number(), 0.0);
}

TEST(Coupled, OnASoftDieIteratedStaysStableWhereStaggeredDoesNot)
{
  // staggered at 2 s: the bore strain jumps between ~0 and ~0.2 from one
  // exchange to the next (or the run stops with particles outside the die)
  bool   staggered_stopped = false;
  double staggered_jump    = 0.0;
  try
    {
      const RunRecord st = run_case("soft_staggered", "process_I_coupled.prm",
                         [] {
                           auto o = soft_die;
                           o.push_back("Coupling/interval [s]=2");
                           return o;
                         }());
      for (std::size_t k = 2; k < st.rows.size(); ++k)
        staggered_jump = std::max(staggered_jump, std::fabs(st.column(k, "bore_radial_strain") -
                                                            st.column(k - 1, "bore_radial_strain")));
    }
  catch (const std::exception &e)
    {
      staggered_stopped = true;
      std::printf("[coupled] soft die, staggered 2 s: %s\n", e.what());
    }
  const RunRecord it = run_case("soft_iterated", "process_I_coupled.prm", [] {
    auto o = soft_die;
    o.push_back("Coupling/scheme=iterated");
    o.push_back("Coupling/interval [s]=30");
    o.push_back("Coupling/tolerance=1e-7");
    return o;
  }());
  double iterated_jump = 0.0;
  for (std::size_t k = 2; k < it.rows.size(); ++k)
    iterated_jump = std::max(iterated_jump, std::fabs(it.column(k, "bore_radial_strain") -
                                                      it.column(k - 1, "bore_radial_strain")));
  const double final_strain = it.column(it.rows.size() - 1, "bore_radial_strain");
  const double final_radial = it.column(it.rows.size() - 1, "die_radial_stress_MPa");
  std::printf("[coupled] soft die: staggered 2 s %s, max bore-strain jump between rows %.3f; "
              "iterated 30 s: max jump %.4f, final bore strain %.4f, radial stress %.2f MPa\n",
              staggered_stopped ? "stopped" : "ran", staggered_jump, iterated_jump, final_strain,
              final_radial);
  EXPECT_TRUE(staggered_stopped || staggered_jump > 0.05);
  // iterated: smooth, the die stays loaded, the strain is that of a loaded soft die
  EXPECT_LT(iterated_jump, 0.03);
  EXPECT_GT(final_radial, 5.0);
  EXPECT_GT(final_strain, 0.02);
  EXPECT_LT(final_strain, 0.2);
}

TEST(Coupled, WithoutLoadTheBoreAndTheParticlesFollowTheirThermalExpansion)
{
  // no pressure, stopped before the activation temperature: the poured
  // specimen relaxes its initial die stress (~0.4 MPa) until at rest, then
  // heats at 15 degC/min; checked during heating (up to ~550 degC)
  const RunRecord r = run_case("free_expansion", "process_I_coupled.prm",
                    {"Process/pressure [MPa]=0", "Powder/activation temperature [degC]=1000"}, 50.0);
  const scene::Scene scene = scene::load_scene(inputs + "process_I_coupled.prm");
  const auto &g     = scene.tooling.graphite;
  const auto &mat   = scene.powder.material;
  ASSERT_GT(r.rows.size(), 10u);
  double max_bore = 0.0, max_particles = 0.0, T_max = 0.0;
  for (const auto &row : r.rows)
    {
      const double T = units::celsius_to_kelvin(row.at("temperature_C"));
      if (T < scene.process.schedule.room_temperature + 5.0)
        continue; // before heating: the relaxing poured packing still loads the die
      // the interface strain at the row's time, interpolated between
      // exchanges: the free strain, plus the bore's elastic response to the
      // light touch of the unloaded packing, which drifts (kinetic/elastic
      // ~1e2) and presses on the bore by a few kPa: (1 + nu) sigma / E for a
      // bore far smaller than the die (Lame), twice for the row's stress
      // against the load of the exchanges it lies between
      const double touch = 2.0 * (1.0 + g.nu(T)) * std::fabs(row.at("die_radial_stress_MPa")) * 1e6 / g.E(T);
      EXPECT_NEAR(row.at("bore_radial_strain"), graphite_free_strain(g, T),
                  1e-3 * std::fabs(graphite_free_strain(g, T)) + 1e-7 + touch)
        << "at T = " << T << " K, die radial stress " << row.at("die_radial_stress_MPa") << " MPa";
      // (the row follows the step that used T one step (~0.02 K) earlier)
      EXPECT_NEAR(row.at("particle_radius_scale"), mat.radius_scale(T), 1e-6);
      max_bore      = std::max(max_bore, row.at("bore_radial_strain"));
      max_particles = std::max(max_particles, row.at("particle_radius_scale") - 1.0);
      T_max         = std::max(T_max, T);
      // NiAl expands more than graphite: the particles touch the die, lightly
      EXPECT_LT(std::fabs(row.at("die_radial_stress_MPa")), 0.01);
    }
  std::printf("[coupled] free expansion up to %.0f degC: bore strain %.3e, particle strain %.3e\n",
              units::kelvin_to_celsius(T_max), max_bore, max_particles);
  EXPECT_GT(units::kelvin_to_celsius(T_max), 450.0);
  EXPECT_EQ(r.summary.at("results").at("bonds_formed").number(), 0.0);
}
