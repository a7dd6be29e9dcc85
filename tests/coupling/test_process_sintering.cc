// The hot-pressing process through run_scene, DEM-only (rigid die), on the
// small specimen with one thread (docs/model.md sections 7 (rigid die), 4 (sintering) and 8 (density)):
//  * heating below the activation temperature leaves the relative density
//    unchanged when the die expands like the powder (the volume grows with the
//    particles, and so does the theoretical density), and the graphite die
//    raises it by its radial misfit;
//  * a short process (fast heating to 1400 degC, short hold, fast cooling):
//    the density rises in the sintering stages, is kept on cooling below the
//    activation temperature, and the bonds stay cohesive.
#include "common/units.h"
#include "scene_run_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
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
  struct History
  {
    CsvTable            table;
    std::vector<double> t, T, rho;
    std::vector<std::string> stage;
  };

  History run_case(const std::string &name, std::vector<std::string> overrides)
  {
    History h;
    h.table = hotpress::testing::run_input("process_I.prm", std::move(overrides), "process/" + name).history();
    h.t     = h.table.numeric_column("time_s");
    h.T     = h.table.numeric_column("temperature_C");
    h.rho   = h.table.numeric_column("relative_density");
    for (const auto &row : h.table.rows)
      h.stage.push_back(row[h.table.column("stage")]);
    return h;
  }
} // namespace

TEST(Process, RelativeDensityUnchangedWhileHeatingBelowActivation)
{
  // die CTE = NiAl CTE (11.5e-6 /K): heating up to 10 K below T_act = 683 degC
  const History h = run_case("heating_below_activation",
                        {"Die/bore expansion=constant", "Die/bore CTE [1/K]=11.5e-6",
                         "Run/stop time [min]=48"});
  const auto rho_env = h.table.numeric_column("envelope_relative_density");
  double rho0 = NAN, env0 = NAN, T0 = NAN, max_dev = 0.0, max_env = 0.0, T_max = 0.0;
  for (std::size_t k = 0; k < h.t.size(); ++k)
    {
      if (h.stage[k] != "heating" || h.T[k] > 673.0) // T_act = 683 degC
        continue;
      if (std::isnan(rho0))
        rho0 = h.rho[k], env0 = rho_env[k], T0 = h.T[k];
      max_dev = std::max(max_dev, std::fabs(h.rho[k] - rho0));
      max_env = std::max(max_env, std::fabs(rho_env[k] - env0));
      T_max   = std::max(T_max, h.T[k]);
    }
  ASSERT_FALSE(std::isnan(rho0)) << "no heating rows";
  std::printf("[process] heating %.0f -> %.0f degC below T_act: relative density %.4f, max "
              "change %.2e (envelope %.4f, max change %.2e)\n",
              T0, T_max, rho0, max_dev, env0, max_env);
  EXPECT_GT(T_max, 600.0);
  // the core holds a few hundred particles: its solid fraction follows their
  // small rearrangements under the load (flat within the 3e-3 of issue 13's
  // target); the envelope, over the whole specimen, within 2e-3
  EXPECT_LT(max_dev, 3e-3);
  EXPECT_LT(max_env, 2e-3);
}

TEST(Process, TheGraphiteDieRaisesTheDensityWhileHeatingBelowActivationByItsRadialMisfit)
{
  // docs/model.md 9 (why the tooling matters) and README "Where the model
  // differs": NiAl expands more than graphite, so heating in the graphite
  // die presses the compact radially. Without wall friction (which adds the
  // friction's reversal as the compact rises along the wall) a die expanding
  // like NiAl leaves the density flat, and the graphite die raises it by its
  // radial misfit m: a compact held radially and free axially under constant
  // axial stress changes its volume by -2 (1 - 2 nu)/(1 - nu) m, a density
  // rise of 0.67-1.65 rho m for a packing Poisson ratio of 0.40-0.15. That
  // alone is more than the +-3e-3 of issue 13's target for heating below
  // T_act (measured: +3.6e-3 against +0.7e-3 for the NiAl-like die).
  const std::vector<std::string> base = {"Run/stop time [min]=48", "Die/wall friction coefficient=0"};
  std::vector<std::string>       like = base;
  like.push_back("Die/bore expansion=constant");
  like.push_back("Die/bore CTE [1/K]=11.5e-6");
  struct Rise
  {
    double rho0 = NAN, rise = 0.0, misfit = 0.0, T_end = 0.0;
  };
  auto rise = [](const History &h) {
    const auto scale = h.table.numeric_column("particle_radius_scale");
    const auto bore  = h.table.numeric_column("die_radius_m");
    Rise       out;
    std::size_t first = h.t.size(), last = 0;
    for (std::size_t k = 0; k < h.t.size(); ++k)
      if (h.stage[k] == "heating" && h.T[k] < 673.0)
        first = std::min(first, k), last = k;
    if (first >= h.t.size())
      return out;
    out.rho0   = h.rho[first];
    out.rise   = h.rho[last] - h.rho[first];
    out.misfit = (scale[last] / scale[first] - 1.0) - (bore[last] / bore[first] - 1.0);
    out.T_end  = h.T[last];
    return out;
  };
  const Rise niAl = rise(run_case("heating_frictionless_expanding_bore", like));
  const Rise gr   = rise(run_case("heating_frictionless_graphite_bore", base));
  std::printf("[process] heating to %.0f degC, no wall friction: NiAl-like bore %+.2e, graphite bore %+.2e "
              "(misfit %.2e, rho m %.2e)\n",
              gr.T_end, niAl.rise, gr.rise, gr.misfit, gr.rho0 * gr.misfit);
  ASSERT_FALSE(std::isnan(niAl.rho0) || std::isnan(gr.rho0)) << "no heating rows";
  EXPECT_GT(gr.T_end, 600.0);
  EXPECT_LT(std::fabs(niAl.misfit), 1e-4) << "the NiAl-like bore follows the particles";
  EXPECT_LT(std::fabs(niAl.rise), 1.5e-3);
  EXPECT_GT(gr.misfit, 4e-3);
  const double radial = gr.rise - niAl.rise;
  EXPECT_GT(radial, 0.67 * gr.rho0 * gr.misfit);
  EXPECT_LT(radial, 1.65 * gr.rho0 * gr.misfit);
  EXPECT_GT(gr.rise, 3e-3) << "the misfit alone exceeds issue 13's +-3e-3 (README, docs/model.md 9)";
}

TEST(Process, SlowFlowMassScalingWhileFrozenAndTheRunsOwnThroughActivation)
{
  // docs/model.md section 6.6: heating below T_act the bonds are frozen and
  // beta rises to the cap (100 beta0) under the quasi-static guard; from the
  // last update before T_act through the activation interval (683 -> 833 degC)
  // it is at most beta0 (the guard may take it lower there); the density
  // follows the run at beta0 throughout
  const std::vector<std::string> stop = {"Run/stop time [min]=60"};
  std::vector<std::string>       off  = stop;
  off.push_back("Time integration/slow-flow mass scaling cap=1");
  const History h    = run_case("slow_flow_heating", stop);
  const History ref  = run_case("slow_flow_heating_off", off);
  const auto    beta = h.table.numeric_column("mass_scaling");
  const auto    ke   = h.table.numeric_column("kinetic_elastic_ratio");
  const double  beta0 = 1e17, T_act = 683.0; // inputs/process_I.prm, `hotpress material`
  double        frozen_max = 0.0, active_max = 0.0, ke_frozen = 0.0, d_rho = 0.0;
  ASSERT_EQ(h.t.size(), ref.t.size());
  for (std::size_t k = 0; k < h.t.size(); ++k)
    {
      if (h.stage[k] != "heating")
        continue;
      if (h.T[k] < T_act - 50.0)
        frozen_max = std::max(frozen_max, beta[k] / beta0), ke_frozen = std::max(ke_frozen, ke[k]);
      else if (h.T[k] >= T_act && h.T[k] < T_act + 150.0) // the activation interval
        active_max = std::max(active_max, beta[k] / beta0);
      d_rho = std::max(d_rho, std::fabs(h.rho[k] - ref.rho[k]));
    }
  const auto steps = h.table.numeric_column("steps"), steps_ref = ref.table.numeric_column("steps");
  std::printf("[process] slow-flow mass scaling to 60 min: beta/beta0 up to %.0f below T_act "
              "(kinetic/elastic <= %.1e), %.2f from T_act; %.0f steps against %.0f at beta0, "
              "density within %.1e\n",
              frozen_max, ke_frozen, active_max, steps.back(), steps_ref.back(), d_rho);
  EXPECT_NEAR(frozen_max, 100.0, 1e-9) << "the cap is reached while the bonds are frozen";
  EXPECT_LT(ke_frozen, 1e-2 / 3.0) << "quasi-static while it rises";
  EXPECT_LE(active_max, 1.0 + 1e-12) << "at most beta0 through the activation interval";
  EXPECT_LT(steps.back(), 0.6 * steps_ref.back());
  EXPECT_LT(d_rho, 2e-3) << "the densities of the run at beta0";
}

TEST(Process, SlowFlowGuardLetsBetaRiseInTheHoldOnceThePackingRests)
{
  // docs/model.md section 6.6: by default the kinetic/elastic guard alone
  // bounds the slow-flow beta, so it rises in the hold once the bonds stop
  // flowing; with the diffusivity bound (the criterion of 2026-12-18) beta
  // stays beta0 where D_eff = D_ref. The density at 120 min is the same
  // within the 2e-3 a speed option may cost there.
  const std::vector<std::string> stop = {"Run/stop time [min]=120"};
  std::vector<std::string>       bound = stop;
  bound.push_back("Time integration/slow-flow diffusivity bound=true");
  const History h   = run_case("slow_flow_hold", stop);
  const History ref = run_case("slow_flow_hold_bounded", bound);
  // the largest value of a column over the rows of the hold
  const auto hold_max_of = [](const History &r, const char *column) {
    const auto v = r.table.numeric_column(column);
    double     m = 0.0;
    for (std::size_t k = 0; k < r.t.size(); ++k)
      if (r.stage[k] == "holding")
        m = std::max(m, v[k]);
    return m;
  };
  const double beta0        = 1e17;
  const double hold_max     = hold_max_of(h, "mass_scaling") / beta0;
  const double hold_max_ref = hold_max_of(ref, "mass_scaling") / beta0;
  const double ke_hold      = hold_max_of(h, "kinetic_elastic_ratio");
  const auto steps = h.table.numeric_column("steps"), steps_ref = ref.table.numeric_column("steps");
  std::printf("[process] slow-flow guard in the hold: beta/beta0 up to %.1f (diffusivity bound: %.2f), "
              "kinetic/elastic <= %.1e, %.0f steps against %.0f, density at 120 min %.4f against %.4f\n",
              hold_max, hold_max_ref, ke_hold, steps.back(), steps_ref.back(), h.rho.back(), ref.rho.back());
  EXPECT_GT(hold_max, 10.0) << "beta rises in the hold";
  EXPECT_LE(hold_max_ref, 1.0 + 1e-12) << "beta0 in the hold with the diffusivity bound";
  EXPECT_LT(steps.back(), 0.95 * steps_ref.back()) << "fewer steps (measured 0.91x by 120 min)";
  EXPECT_NEAR(h.rho.back(), ref.rho.back(), 2e-3);
}

TEST(Process, EqualPeriodMassScalingHoldsWhileNoContactCanFlow)
{
  // docs/model.md section 6.6: 'below activation' (the default) scales the
  // small particles' masses in the loading and while heating below T_act
  // (683 degC) and gives them their own masses before the bonds can flow;
  // the loaded packing is the same within 1e-3 in fewer steps
  const std::vector<std::string> common = {"Process/heating rate [degC/min]=200", "Run/stop time [min]=9"};
  std::vector<std::string>       off    = common;
  off.push_back("Time integration/equal-period mass scaling=off");
  const History h   = run_case("equal_period_below_activation", common);
  const History ref = run_case("equal_period_off", off);
  const auto    on = h.table.numeric_column("equal_period"), on_ref = ref.table.numeric_column("equal_period");
  std::size_t   loading_rows = 0, flowing_rows = 0, end_of_loading = 0;
  for (std::size_t k = 0; k < h.t.size(); ++k)
    {
      if (h.stage[k] == "loading")
        {
          ++loading_rows, end_of_loading = k;
          EXPECT_EQ(on[k], 1.0) << "on while loading, row " << k;
        }
      if (h.T[k] >= 683.0)
        {
          ++flowing_rows;
          EXPECT_EQ(on[k], 0.0) << "off above T_act, row " << k << " at " << h.T[k] << " degC";
        }
    }
  for (const double v : on_ref)
    EXPECT_EQ(v, 0.0);
  const auto steps = h.table.numeric_column("steps"), steps_ref = ref.table.numeric_column("steps");
  std::printf("[process] equal-period below activation: %zu loading rows on, %zu rows above T_act off; "
              "density at the end of loading %.5f against %.5f, %.0f steps against %.0f by 9 min\n",
              loading_rows, flowing_rows, h.rho[end_of_loading], ref.rho[end_of_loading], steps.back(),
              steps_ref.back());
  ASSERT_GT(loading_rows, 3u);
  ASSERT_GT(flowing_rows, 1u);
  EXPECT_NEAR(h.rho[end_of_loading], ref.rho[end_of_loading], 1e-3);
  EXPECT_LT(steps.back(), 0.85 * steps_ref.back()) << "fewer steps (the loading's step is set by the median particles)";
}

TEST(Process, SinteringResultsDoNotDependOnTheThreadCount)
{
  // bonded Maxwell contacts and mass conservation (each contact's lens, then
  // each particle gathers its contacts in a fixed order): one and two threads
  // give the same history, bit for bit, through activation into the hold
  const std::vector<std::string> common = {
    "Process/heating rate [degC/min]=200", "Process/sintering temperature [degC]=1150",
    "Run/stop time [min]=10"};
  std::vector<std::string> one = common, two = common;
  one.push_back("Run/threads=1");
  two.push_back("Run/threads=2");
  const History a = run_case("threads_1", one);
  const History b = run_case("threads_2", two);
  ASSERT_EQ(a.t.size(), b.t.size());
  const auto growth = a.table.numeric_column("radius_growth");
  EXPECT_GT(growth.back(), 1e-4) << "mass conservation was at work";
  for (const std::string column : {"relative_density", "radius_growth", "solid_volume_error",
                                   "punch_stress_MPa", "mean_neck_ratio", "steps"})
    {
      const auto x = a.table.numeric_column(column), y = b.table.numeric_column(column);
      for (std::size_t k = 0; k < x.size(); ++k)
        EXPECT_EQ(x[k], y[k]) << column << " at t = " << a.t[k] << " s";
    }
}

namespace
{
  // the short process, run once for the tests that read it
  const History &short_process()
  {
    static const History h = run_case("short_process", {"Process/heating rate [degC/min]=200",
                                                        "Process/holding time [min]=4",
                                                        "Process/cooling rate [degC/min]=200",
                                                        "Process/final temperature [degC]=400"});
    return h;
  }
} // namespace

TEST(Process, ShortProcessDensifiesAndKeepsItsDensityOnCooling)
{
  const History &h = short_process();
  const double T_act = 683.0; // docs/model.md section 5: T_m/2 = 682.35 degC (reference: 683)
  double rho_heat_start = NAN, rho_end_hold = NAN, rho_below_act = NAN, rho_end_cool = NAN;
  for (std::size_t k = 0; k < h.t.size(); ++k)
    {
      if (h.stage[k] == "heating" && std::isnan(rho_heat_start))
        rho_heat_start = h.rho[k];
      if (h.stage[k] == "holding")
        rho_end_hold = h.rho[k];
      if (h.stage[k] == "cooling" && h.T[k] < T_act - 20.0 && std::isnan(rho_below_act))
        rho_below_act = h.rho[k];
      if (h.stage[k] == "cooling")
        rho_end_cool = h.rho[k];
    }
  ASSERT_FALSE(std::isnan(rho_heat_start) || std::isnan(rho_end_hold) ||
               std::isnan(rho_below_act) || std::isnan(rho_end_cool));
  std::printf("[process] short process: rho %.4f at heating start, %.4f at end of holding, "
              "%.4f below T_act on cooling, %.4f at end of cooling\n",
              rho_heat_start, rho_end_hold, rho_below_act, rho_end_cool);
  EXPECT_GT(rho_end_hold, rho_heat_start + 0.05) << "sintering densifies";
  EXPECT_NEAR(rho_end_cool, rho_below_act, 3e-3) << "no change on cooling below T_act";
  // bonds formed during sintering are still there at the end of cooling
  const auto bonded = h.table.numeric_column("fraction_bonded");
  EXPECT_GT(bonded.back(), 0.5);
}

TEST(Process, ShortProcessConservesTheSolidVolumeAndNeverPassesFullDensity)
{
  // mass conservation (docs/model.md section 4.8): the particles' radii grow so
  // that the spheres less their lenses keep the volume of their mass. A short
  // process to 1150 degC (up to rho ~ 0.84, before the pores close) with the
  // per-step growth limiter idle: the solid volume is kept to the lag of the
  // Newton sweep, one every 'mass conservation interval' steps (default 30),
  // while the bonds sinter; with a sweep every step, to the lag of one step
  const std::vector<std::string> process = {
    "Process/heating rate [degC/min]=200", "Process/holding time [min]=4",
    "Process/cooling rate [degC/min]=200", "Process/final temperature [degC]=400",
    "Process/sintering temperature [degC]=1150"};
  std::vector<std::string> with_mc = process;
  with_mc.push_back("Sintering/maximum growth per step=1e-2");
  const History h       = run_case("short_process_mass", with_mc);
  const auto    err     = h.table.numeric_column("solid_volume_error");
  const auto    growth  = h.table.numeric_column("radius_growth");
  const auto    rho_env = h.table.numeric_column("envelope_relative_density");
  double        worst = 0.0, g_max = 0.0;
  for (std::size_t k = 0; k < err.size(); ++k)
    {
      EXPECT_LE(h.rho[k], 1.0) << "relative density above 1 at t = " << h.t[k] << " s";
      EXPECT_LE(rho_env[k], 1.0) << "envelope density above 1 at t = " << h.t[k] << " s";
      g_max = std::max(g_max, growth[k]);
      if (h.stage[k] == "heating" || h.stage[k] == "holding")
        worst = std::max(worst, std::fabs(err[k]));
    }
  std::printf("[process] short process to 1150 degC: largest solid volume error %.2e while "
              "sintering, mean radius growth up to %.4f, relative density %.4f (envelope %.4f)\n",
              worst, g_max, h.rho.back(), rho_env.back());
  EXPECT_GT(g_max, 3e-3) << "the bonded particles grew";
  // a Newton sweep lags by a part of the lens growth since the last one
  // (docs/model.md section 4.8), against -1e-2 lost without mass conservation
  // the default interval lags by up to thirty steps' growth: measured 1.7e-4
  // (4.2e-5 with a sweep every 10 steps)
  EXPECT_LT(worst, 3e-4) << "the solid volume is conserved while sintering (a sweep every 30 steps)";
  std::vector<std::string> every_step = with_mc;
  every_step.push_back("Sintering/mass conservation interval=1");
  const History h1     = run_case("short_process_mass_every_step", every_step);
  const auto    err1   = h1.table.numeric_column("solid_volume_error");
  double        worst1 = 0.0;
  for (std::size_t k = 0; k < err1.size(); ++k)
    if (h1.stage[k] == "heating" || h1.stage[k] == "holding")
      worst1 = std::max(worst1, std::fabs(err1[k]));
  std::printf("[process] the same with a sweep every step: largest solid volume error %.2e\n", worst1);
  EXPECT_LT(worst1, 1e-6) << "the solid volume is conserved while sintering (a sweep every step)";
  // the reference's model (overlaps counted twice) loses solid volume into lenses
  std::vector<std::string> without = process;
  without.push_back("Sintering/mass conservation=false");
  const History ref  = run_case("short_process_reference", without);
  const double  lost = ref.table.numeric_column("solid_volume_error").back();
  std::printf("[process] without mass conservation: solid volume error %.3e at the end\n", lost);
  EXPECT_LT(lost, -5e-3);
}

TEST(Process, ActivationIsSmoothForThePackingAndThePunches)
{
  // heating through T_act = 683 degC into the activation interval (150 degC) at
  // 15 degC/min: the sintering law comes in without a shock (docs/model.md
  // section 4, smooth activation). Without wall friction: with it, the bottom
  // punch follows the reversal of the wall friction when the powder's thermal
  // expansion turns into shrinkage (53 -> 20 MPa over 8 min), the physics of
  // the wall and not of the activation (docs/model.md section 4).
  const std::vector<std::string> common = {"Die/wall friction coefficient=0", "Run/stop time [min]=57"};
  const History h   = run_case("activation", common);
  const auto    ke  = h.table.numeric_column("kinetic_elastic_ratio");
  const auto    top = h.table.numeric_column("punch_stress_MPa");
  const auto    bot = h.table.numeric_column("bottom_punch_stress_MPa");
  const double  T_act = 683.0;
  double        top_before = NAN, bot_before = NAN, ke_max = 0.0, dev = 0.0, T_last = 0.0;
  for (std::size_t k = 0; k < h.t.size(); ++k)
    {
      if (h.stage[k] != "heating")
        continue;
      if (h.T[k] < T_act)
        top_before = top[k], bot_before = bot[k];
      else
        {
          ke_max = std::max(ke_max, ke[k]);
          dev    = std::max({dev, std::fabs(top[k] / top_before - 1.0), std::fabs(bot[k] / bot_before - 1.0)});
          T_last = h.T[k];
        }
    }
  ASSERT_FALSE(std::isnan(top_before));
  std::printf("[process] activation %.0f -> %.0f degC: kinetic/elastic energy <= %.2e, punches "
              "within %.1f %% of %.2f (top) and %.2f MPa (bottom)\n",
              T_act, T_last, ke_max, 100 * dev, top_before, bot_before);
  EXPECT_GT(T_last, T_act + 50.0);
  EXPECT_LT(ke_max, 1e-2);
  EXPECT_LT(dev, 0.10);
  // the reference's switch at T_act (activation interval 0) is the shock it replaces
  std::vector<std::string> at_once = common;
  at_once.push_back("Sintering/activation interval [degC]=0");
  const History r  = run_case("activation_at_once", at_once);
  const auto    kr = r.table.numeric_column("kinetic_elastic_ratio");
  double        kr_max = 0.0;
  for (std::size_t k = 0; k < r.t.size(); ++k)
    if (r.stage[k] == "heating" && r.T[k] >= T_act)
      kr_max = std::max(kr_max, kr[k]);
  std::printf("[process] activation at once: kinetic/elastic energy up to %.2e\n", kr_max);
  EXPECT_GT(kr_max, 2.0 * ke_max);
}

TEST(Process, ActivationWithWallFrictionAt5MPaIsQuasiStatic)
{
  // the scene as shipped (wall friction 0.2) at 5 MPa, the hardest case of
  // processes I-VI: through the activation interval the slow-flow guard
  // lowers beta below 'mass scaling' where the bonds' first flow would carry
  // kinetic energy (docs/model.md section 6.6; measured 8.9e-2 at beta0
  // alone): kinetic/elastic below 1e-2, the top punch within 10 % of its
  // 5 MPa. The bottom punch follows the wall friction's reversal (16.9 ->
  // 3.9 MPa): that course is the quasi-static physics of the wall, the same
  // with ten times lighter particles.
  const double T_act = 683.0, T_end = T_act + 150.0;
  struct Course
  {
    double ke_max = 0.0, top_dev = 0.0, bot_before = NAN, bot_min = INFINITY;
    std::vector<double> bot;
  };
  auto course = [&](const std::string &name, const std::vector<std::string> &extra) {
    std::vector<std::string> o = {"Process/pressure [MPa]=5", "Run/stop time [min]=57"};
    o.insert(o.end(), extra.begin(), extra.end());
    const History h   = run_case(name, o);
    const auto    ke  = h.table.numeric_column("kinetic_elastic_ratio");
    const auto    top = h.table.numeric_column("punch_stress_MPa");
    const auto    bot = h.table.numeric_column("bottom_punch_stress_MPa");
    Course        c;
    for (std::size_t k = 0; k < h.t.size(); ++k)
      {
        if (h.stage[k] != "heating")
          continue;
        if (h.T[k] < T_act)
          c.bot_before = bot[k];
        else if (h.T[k] <= T_end)
          {
            c.ke_max  = std::max(c.ke_max, ke[k]);
            c.top_dev = std::max(c.top_dev, std::fabs(top[k] / 5.0 - 1.0));
            c.bot_min = std::min(c.bot_min, bot[k]);
            c.bot.push_back(bot[k]);
          }
      }
    return c;
  };
  const Course a = course("activation_5MPa", {});
  std::printf("[process] activation at 5 MPa with wall friction: kinetic/elastic <= %.2e, top punch "
              "within %.1f %% of 5 MPa, bottom punch %.2f -> min %.2f MPa\n",
              a.ke_max, 100 * a.top_dev, a.bot_before, a.bot_min);
  ASSERT_GT(a.bot.size(), 10u) << "the run went through the activation interval";
  EXPECT_LT(a.ke_max, 1e-2);
  EXPECT_LT(a.top_dev, 0.10);
  EXPECT_LT(a.bot_min, 0.5 * a.bot_before) << "the wall friction reverses";
  const Course b = course("activation_5MPa_light", {"Time integration/mass scaling=1e16"});
  double       apart = 0.0;
  for (std::size_t k = 0; k < std::min(a.bot.size(), b.bot.size()); ++k)
    apart = std::max(apart, std::fabs(a.bot[k] - b.bot[k]));
  std::printf("[process] with beta0 / 10: kinetic/elastic <= %.2e, bottom punch within %.2f MPa\n",
              b.ke_max, apart);
  EXPECT_LT(apart, 0.5) << "the bottom punch's course does not depend on the inertia (10 % of 5 MPa)";
}
