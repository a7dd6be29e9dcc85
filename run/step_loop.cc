// The DEM loop of a process run. Per DEM step (advance_until):
//   1. schedule      advance the stage (the loading hold ends at rest)
//   2. temperature   the prescribed T(t): radii, moduli, D_gb
//   3. exchange      (coupled) at the interval ends, run by the callers
//                    (particle_loop, coupled_exchange.cc)
//   4. die radius    rigid: the bore model; coupled: interpolated bore strain
//   5. servo         the upper punch towards p(t)
//   6. DEM step
//   7. loads         accumulated for the next exchange
//   8. outputs       history rows, measured instants, VTK, checkpoints, checks
// Side effects go to the OutputSink the caller hands in (a trial's keeps its
// rows and drops VTK and checkpoints).
#include "run/process_run_impl.h"

#include "common/csv.h"
#include "common/units.h"
#include "run/run_summary.h"

#include <algorithm>
#include <stdexcept>

namespace hotpress::run
{
  namespace
  {
    std::string num(const double v) { return format_number(v, 10); }
  } // namespace

  void ProcessRun::particle_loop()
  {
    if (!parsed_)
      {
        if (coupled())
          exchange(0.0, /*initial=*/true);
        history_row(out_); // t = 0
        out_.vtk(true);
        s_.loop.next_history    = scene_.output.history_interval;
        s_.loop.next_checkpoint = scene_.output.checkpoint_interval;
      }
    while (!done())
      {
        if (!coupled())
          advance_until(INFINITY, out_);
        else if (scene_.coupling.scheme == scene::CouplingScheme::staggered)
          {
            if (s_.loop.t >= s_.interface.next_exchange - 1e-9 * scene_.coupling.interval)
              exchange(s_.loop.t, false);
            advance_until(s_.interface.next_exchange, out_);
          }
        else
          {
            iterated_interval();
            out_.vtk(false); // at interval ends: trials write nothing
            out_.checkpoint();
          }
      }
    if (s_.loop.interrupted)
      return; // the checkpoint holds the state; the resumed run writes the rest
    history_row(out_); // the final state
    out_.vtk(true);
  }

  bool ProcessRun::done() const
  {
    return schedule_.stage() == coupling::Stage::finished || s_.loop.stopped_early || s_.loop.interrupted;
  }

  /// Die radius R0 (1 + eps) at time t: the interpolated bore strain of the
  /// tooling (coupled) or the rigid die's (docs/model.md section 7).
  double ProcessRun::die_radius(const double t) const
  {
    if (coupled())
      return coupling::die_radius(R0_, s_.interface.bore.at(t));
    return coupling::die_radius(R0_, rigid_bore_->strain(schedule_.temperature(t)));
  }

  /// DEM steps until t_end (or the end of the schedule, or an early stop).
  void ProcessRun::advance_until(const double t_end, OutputSink &out)
  {
    dem::DemSystem &s        = *dem_;
    LoopState      &L        = s_.loop;
    const auto     &sched    = scene_.process.schedule;
    const unsigned  dt_every = scene_.dem.dem.integration.time_step_interval;
    const bool      has_top  = s.walls().present[dem::top_punch] && has_die_;
    // the servo's filter follows beta above the beta it was tuned for: the
    // loading's own while loading (the load hold may raise it), beta0 after
    const double    base_beta = scene_.dem.dem.integration.mass_scaling;
    const double    load_beta = scene_.dem.dem.integration.loading_mass_scaling;
    // (t_end may be +infinity: run to the end of the schedule)
    const double t_stop = std::isfinite(t_end) ? t_end - 1e-12 * std::max(1.0, std::fabs(t_end)) : t_end;
    while (L.t < t_stop)
      {
        // 1. schedule: the loading hold ends once the packing is at rest
        if (schedule_.stage() == coupling::Stage::loading &&
            L.t - schedule_.stage_start() >= sched.loading_time + sched.load_hold_time && L.steps % 100 == 0)
          L.at_rest = dem::energy_ratio(s) < sched.rest_energy_ratio;
        const coupling::Stage before = schedule_.stage();
        if (schedule_.update(L.t, L.at_rest))
          on_stage_change(before);
        if (schedule_.stage() == coupling::Stage::finished)
          return;
        // 2. temperature T(t); while loading, the settling force fades out
        s.set_temperature(schedule_.temperature(L.t));
        if (L.settling_gravity > 0.0 && schedule_.stage() == coupling::Stage::loading)
          s.set_gravity(sched.loading_time > 0.0
                          ? L.settling_gravity * std::max(0.0, 1.0 - (L.t - schedule_.stage_start()) / sched.loading_time)
                          : 0.0);
        L.peak_diffusivity = std::max(L.peak_diffusivity, s.effective_diffusivity());
        // 3. (exchanges happen at the interval ends, outside this loop)
        // 4. die radius and its rate over the step
        if (has_die_)
          {
            const double R_now = die_radius(L.t), R_next = die_radius(L.t + L.dt);
            s.walls().radius      = R_now;
            s.walls().radius_rate = (R_next - R_now) / L.dt;
          }
        // 5. servo: pressure control of the upper punch
        double v_top = 0.0;
        if (has_top)
          {
            const auto  &r  = s.reactions();
            const double A  = s.walls().face_area();
            const bool loading = schedule_.stage() == coupling::Stage::loading;
            v_top = servo_.velocity(schedule_.pressure(L.t), r.normal_force[dem::top_punch] / A,
                                    r.stiffness[dem::top_punch], A, L.dt, loading,
                                    std::sqrt(std::max(1.0, s.mass_scaling() / (loading ? load_beta : base_beta))));
            s.walls().v_top = v_top;
          }
        // 6. one DEM step (the engine also moves the punch faces by their velocities)
        s.step(L.dt);
        // 7. wall loads for the next exchange
        if (coupled())
          s_.interface.loads.add(s.walls(), s.reactions(), L.current.height, L.dt);
        L.t += L.dt;
        ++L.steps;
        if (L.steps % dt_every == 0)
          {
            update_slow_flow_mass_scaling();
            update_equal_period();
            L.dt = s.stable_time_step();
          }
        // 8. outputs and checks
        if (L.steps % 200 == 0)
          quick_stability_check();
        if (measured_)
          measured_->check(L.t, schedule_, [&]() { return dem::measure(s, measure_options_).relative_density; });
        if (L.t >= L.next_history)
          {
            history_row(out);
            while (L.next_history <= L.t)
              L.next_history += scene_.output.history_interval;
          }
        out.vtk(false);
        if (out.checkpoint())
          return;
        if ((options_.stop_after_measurements && measured_ && measured_->complete()) ||
            (stop_time_ > 0.0 && L.t >= stop_time_))
          {
            L.stopped_early = true;
            return;
          }
        if (L.steps % 64 == 0)
          progress_.report(coupling::stage_name(schedule_.stage()), L.t,
                           L.t / std::max(schedule_.estimated_end(), 1e-30),
                           "rho = " + format_number(L.current.relative_density, 4));
      }
  }

  void ProcessRun::on_stage_change(const coupling::Stage before)
  {
    const dem::Measurements m = dem::measure(*dem_, measure_options_);
    s_.stats.stages.push_back(stage_end_json(before, s_.loop.t, m, dem_->temperature()));
    if (before == coupling::Stage::loading && m.energy_ratio >= scene_.process.schedule.rest_energy_ratio)
      s_.stats.warnings.push_back(not_at_rest_warning(m.energy_ratio));
    if (before == coupling::Stage::loading)
      {
        dem_->set_gravity(0.0);
        s_.loop.slow_flow_limit = 1.0; // the load hold's guard hands over to the slow-flow one at beta0
      }
    if (before == coupling::Stage::loading || schedule_.stage() == coupling::Stage::unloading)
      {
        // the run's own mass scaling after loading and for unloading (docs/model.md section 6.6)
        dem_->set_mass_scaling(scene_.dem.dem.integration.mass_scaling);
        s_.loop.dt = dem_->stable_time_step();
      }
  }

  /// The slow-flow mass scaling (docs/model.md section 6.6): after loading
  /// (heating, holding, cooling), beta = beta0 min(cap, limit): the limit is
  /// the quasi-static guard's (below), which lets beta rise while the
  /// measured kinetic/elastic ratio stays a third of the bound and cuts it
  /// when the packing moves. With 'slow-flow diffusivity bound' beta is also
  /// at most beta0 (D_ref/D_eff)^2, so that a bond's viscous relaxation time
  /// (~ 1/D_eff) over the inertial time (~ sqrt(beta)) never falls below its
  /// value at the hottest point of the run: D_ref the larger of the largest
  /// D_eff so far and the D_eff of the schedule's peak temperature; frozen
  /// (D_eff = 0), the cap. While the contact law changes (the activation
  /// interval, heating) beta is at most beta0 and the guard may take it down
  /// to beta0 times the activation floor. In the load hold ('load hold mass
  /// scaling') the same guard, with half the rest criterion as its bound,
  /// lets beta rise from the loading's own up to beta0. Updated with the time
  /// step.
  void ProcessRun::update_slow_flow_mass_scaling()
  {
    const auto  &in    = scene_.dem.dem.integration;
    const double cap   = in.slow_flow_mass_scaling_cap;
    const double floor = in.activation_mass_scaling_floor;
    const auto   stage = schedule_.stage();
    LoopState   &L     = s_.loop;
    // the load hold: after the ramp, while the packing comes to rest under
    // the load, beta may rise from the loading's own towards beta0
    const bool hold = stage == coupling::Stage::loading && in.load_hold_mass_scaling &&
                      L.t - schedule_.stage_start() >= scene_.process.schedule.loading_time &&
                      in.loading_mass_scaling < in.mass_scaling;
    const bool off = !(cap > 1.0) && !(floor < 1.0);
    if (stage == coupling::Stage::loading ? !hold
                                          : off || stage == coupling::Stage::unloading ||
                                              stage == coupling::Stage::finished)
      return;
    const double D_ref = std::max(L.peak_diffusivity, dem_->effective_diffusivity_at(schedule_.peak_temperature()));
    if (!hold && !(D_ref > 0.0))
      return;
    // the contact law changes from the last update before T_act to the end of
    // the activation interval, while heating: the friction springs let go and
    // the driving force comes in, the packing rearranges at a pace of its own
    bool activating = false;
    if (stage == coupling::Stage::heating)
      activating = next_update_temperature() >= dem_->material().activation_temperature &&
                   dem_->activation_weight(dem_->temperature()) < 1.0;
    const double lowest  = hold ? in.loading_mass_scaling / in.mass_scaling : activating ? floor : 1.0;
    const double highest = hold || activating ? 1.0 : cap;
    if (hold && L.slow_flow_updates == 0)
      L.slow_flow_limit = lowest; // the hold starts from the loading's beta
    // the guard: beta rises only while the packing is quasi-static. The
    // kinetic/elastic ratio is measured at every update; where the packing
    // moves at a pace the flow sets, the kinetic energy grows as beta, so
    // above the bound (1e-2; half of it while activating, so that the reactive
    // cut keeps the ratio below 1e-2) the limit falls at once to the beta that
    // gives a third of it (a quarter while activating), down to 'lowest';
    // below that (a sixteenth while activating, where 4x lands on the quarter)
    // it may grow 4x, every 10th update
    ++L.slow_flow_updates;
    {
      // (the hold: half the rest criterion, so that the packing still counts as at rest)
      const double bound  = hold ? 0.5 * scene_.process.schedule.rest_energy_ratio : activating ? 0.5e-2 : 1e-2;
      const double target = activating ? 0.25e-2 : bound / 3.0;
      const double ratio = dem::energy_ratio(*dem_);
      const double now   = dem_->mass_scaling() / in.mass_scaling;
      if (ratio > bound)
        L.slow_flow_limit = std::min(L.slow_flow_limit, now * target / ratio);
      else if (ratio < (activating ? target / 4.0 : target) && L.slow_flow_updates % 10 == 1)
        L.slow_flow_limit = 4.0 * L.slow_flow_limit;
      L.slow_flow_limit = std::clamp(L.slow_flow_limit, lowest, highest);
    }
    // (in the hold the limit is at most 1, below the cap and (D_ref/D_eff)^2 >= 1:
    // the factor is the limit)
    const double D      = dem_->effective_diffusivity();
    // the guard's limit; bounded by (D_ref/D_eff)^2 only with the diffusivity criterion
    const double factor = in.slow_flow_diffusivity_bound
                            ? std::min(L.slow_flow_limit, D > 0.0 ? std::pow(D_ref / D, 2) : cap)
                            : L.slow_flow_limit;
    const double beta   = in.mass_scaling * std::max(lowest, factor);
    // in steps of at least 2 % (each switch keeps the momenta)
    if (beta > 1.02 * dem_->mass_scaling() || beta < dem_->mass_scaling() / 1.02)
      dem_->set_mass_scaling(beta);
  }

  void ProcessRun::update_equal_period()
  {
    const auto &in = scene_.dem.dem.integration;
    if (in.equal_period_mass_scaling != dem::IntegrationParameters::EqualPeriod::frozen)
      return;
    // frozen: no diffusion now, and the temperature stays below T_act until
    // the next update (the same look-ahead as the activation's guard)
    const bool frozen = !(dem_->effective_diffusivity() > 0.0) &&
                        !(dem_->effective_diffusivity_at(next_update_temperature()) > 0.0);
    dem_->set_equal_period(frozen);
  }

  double ProcessRun::next_update_temperature() const
  {
    const auto &in = scene_.dem.dem.integration;
    return schedule_.temperature(s_.loop.t + in.time_step_interval * s_.loop.dt);
  }

  /// Cheap checks every few steps: non-finite state, particles escaping.
  void ProcessRun::quick_stability_check() const
  {
    const double t = s_.loop.t;
    if (!(t + s_.loop.dt > t))
      stop_run("the time step " + num(s_.loop.dt) + " s no longer advances the clock at t = " + num(t) +
             " s (the contacts are too stiff for the particle masses)",
           "Raise 'Time integration/mass scaling' or lower the particles' 'Powder/Young's modulus [GPa]'.");
    const double v = dem_->max_speed();
    if (!std::isfinite(v))
      stop_run("non-finite particle velocities at t = " + num(t) +
             " s (the explicit integration "
             "became unstable)",
           "Reduce 'Time integration/safety factor' or raise 'Time integration/mass scaling'.");
    if (has_die_)
      {
        const auto &P = dem_->particles();
        const auto &w = dem_->walls();
        for (std::size_t p = 0; p < P.size(); ++p)
          {
            const double rho = std::hypot(P.x[p], P.y[p]);
            if (rho > w.radius + P.r[p] || P.z[p] < w.z_bottom - P.r[p] ||
                (w.present[dem::top_punch] && P.z[p] > w.z_top + P.r[p]))
              stop_run("particle " + std::to_string(P.id[p]) + " left the die at t = " + num(t) +
                     " s (contacts too soft or too fast for the time step)",
                   "Reduce 'Time integration/safety factor' or 'Pressure control/maximum punch speed [um/min]'.");
          }
      }
  }

  /// A history row now: measures, checks the state, updates the statistics
  /// and hands the row to @p out.
  void ProcessRun::history_row(OutputSink &out)
  {
    LoopState   &L        = s_.loop;
    const double rho_prev = L.current.relative_density, t_prev = L.last_row_time;
    L.current             = dem::measure(*dem_, measure_options_);
    if (!L.current.finite)
      stop_run("the state became non-finite at t = " + num(L.t) + " s", "Reduce 'Time integration/safety factor'.");
    // The envelope density counts overlapping volume twice: without mass
    // conservation (the reference's model) the neck cap a_max = rbar sin(Psi/2)
    // allows overlaps of ~0.45 rbar, a packing at ~1.1 "envelope density":
    // beyond 1.25 the state is not what the model describes.
    const double rho_env = L.current.envelope_relative_density;
    if (rho_env > 1.25 || rho_env <= 0.0 || !(L.current.relative_density > 0.0))
      stop_run("envelope relative density " + num(rho_env) + " at t = " + num(L.t) +
             " s is outside [0, 1.25]: overlaps have grown beyond what the sintering model describes",
           "Check the Powder entries (GB activation enthalpy, bond strength) and the Process pressure.");
    // a scene may stop earlier (Run/maximum relative density, e.g. 1): on the
    // larger of the core and the envelope density (without mass conservation
    // the envelope passes 1 by counting sintering overlaps twice)
    const double rho_max = std::max(L.current.relative_density, rho_env);
    if (rho_max > scene_.run.max_relative_density)
      {
        const coupling::Stage stage = schedule_.stage();
        stop_run("relative density " + num(rho_max) + " at t = " + num(L.t) + " s (" +
               coupling::stage_name(stage) + ", " + format_number(units::kelvin_to_celsius(schedule_.temperature(L.t)), 5) +
               " degC) passes 'Run/maximum relative density' = " + num(scene_.run.max_relative_density) +
               " (docs/model.md sections 4.8 and 8.6); "
               "history.csv holds the rows up to here",
             std::string("To end below it ") +
               (stage == coupling::Stage::holding
                  ? "shorten 'Process/holding time [min]' or lower 'Process/pressure [MPa]'"
                  : "lower 'Process/pressure [MPa]' or 'Process/sintering temperature [degC]'") +
               "; to follow the model further raise 'Run/maximum relative density' (at most 1.25).");
      }
    // d rho / dt between rows
    L.densification_rate =
      out.history_rows() > 0 && L.t > t_prev ? (L.current.relative_density - rho_prev) / (L.t - t_prev) : 0.0;
    L.last_row_time = L.t;
    record_row(s_.stats, RowInstant{L.t, schedule_.stage(), schedule_.temperature(L.t), schedule_.pressure(L.t),
                                    L.current, L.densification_rate, has_die_});
    out.history_row(table_->row(row_source()));
  }

  HistoryRowSource ProcessRun::row_source() const
  {
    return HistoryRowSource{s_.loop, s_.interface, schedule_, dem_.get(), &reference_, z_top0_, has_die_,
                            progress_.elapsed()};
  }
} // namespace hotpress::run
