// The exchanges of a coupled run with the tooling (docs/model.md section 9):
// staggered (one tooling solve per interval, the bore strain one interval
// behind the loads) or iterated (the bore strain at the end of an interval
// converged with the loads of the same interval, KINSOL fixed point).
#include "run/process_run_impl.h"

#include "common/csv.h"
#include "coupling/sundials_adapter.h"

#include <algorithm>
#include <cmath>

namespace hotpress::run
{
  /// The powder's loads on the tooling over the interval just ended (none at
  /// the initial exchange), at the real compact's scale, at temperature T.
  coupling::PowderLoads ProcessRun::interval_loads(const double T, const bool initial) const
  {
    return coupling::powder_loads(initial ? coupling::WallLoadAccumulator{} : s_.interface.loads, T,
                                  scene_.tooling.geometry.compact_height, s_.loop.current.height,
                                  reference_.height);
  }

  coupling::ToolingState ProcessRun::solve_tooling(const coupling::PowderLoads &l)
  {
    const coupling::ToolingState ts = tooling_->solve(l);
    // a degenerate die (e.g. dimensions of 1e-300 mm) solves to NaN: never
    // into history.csv as a result
    if (!std::isfinite(ts.bore_radial_strain) || !std::isfinite(ts.ram_travel) ||
        !std::isfinite(ts.max_von_mises) || !std::isfinite(ts.max_hoop_stress))
      stop_run("the tooling solution is not finite (bore strain " + format_number(ts.bore_radial_strain, 6) +
                 ", largest von Mises stress " + format_number(ts.max_von_mises, 6) + " Pa at t = " +
                 format_number(s_.loop.t, 6) + " s): the die cannot be computed",
               "Check 'Tooling/Geometry' (every dimension of a real die, millimetres) and "
               "'Tooling/Graphite' (Young's modulus, Poisson's ratio)");
    // balance of the interface: applied traction integral vs DEM stress x area
    s_.stats.balance_error = std::max(s_.stats.balance_error, coupling::interface_balance_error(l, ts));
    return ts;
  }

  void ProcessRun::check_bore_strain(const coupling::ToolingState &ts) const
  {
    const double limit = scene_.coupling.max_bore_strain;
    if (std::fabs(ts.bore_radial_strain) > limit)
      stop_run("the die's bore radial strain reached " + format_number(ts.bore_radial_strain, 4) + " at t = " +
                 format_number(s_.loop.t / 60.0, 5) + " min, beyond 'Coupling/maximum bore strain' = " +
                 format_number(limit, 4) +
                 ": the tooling is modelled as linear, small-strain elasticity, which does not hold there "
                 "(the DEM die would follow a bore the model cannot describe)",
               "Make the die stiffer ('Tooling/Graphite/Young's modulus [GPa]') or the pressure lower; raise "
               "'Coupling/maximum bore strain' only to explore beyond the model's validity");
  }

  /// Staggered exchange at time t: the wall stresses averaged over the
  /// interval just ended and the temperature at the end of the next give
  /// the bore strain there; the DEM die radius is interpolated between.
  void ProcessRun::exchange(const double t, const bool initial)
  {
    InterfaceState              &I      = s_.interface;
    const double                 t_next = t + scene_.coupling.interval;
    const coupling::PowderLoads  l      = interval_loads(schedule_.temperature(t_next), initial);
    const coupling::ToolingState ts     = solve_tooling(l);
    check_bore_strain(ts);
    // (e0 is read after t0 has moved to t: the strain held at t1 when t >= t1)
    I.bore.t0 = t, I.bore.e0 = initial ? ts.bore_radial_strain : I.bore.at(t);
    I.bore.t1 = t_next, I.bore.e1 = ts.bore_radial_strain;
    I.tooling_state   = ts;
    I.last_loads      = l;
    I.last_iterations = 1;
    I.last_residual   = 0.0;
    ++I.exchanges;
    I.next_exchange = t_next;
    I.loads.reset();
  }

  /// Iterated interval: the bore strain at the end of the interval is
  /// converged with the loads of the same interval (KINSOL fixed point
  /// with Anderson acceleration). Each iteration restores the committed
  /// state and runs the interval as a trial into a TrialSink; the trial of
  /// the iterate evaluated last is committed (its history rows are written
  /// then; trials write no VTK and no checkpoint).
  void ProcessRun::iterated_interval()
  {
    const double t0 = s_.loop.t, t1 = t0 + scene_.coupling.interval;
    const double e0 = s_.interface.bore.at(t0);
    // predictor: the staggered value (loads of the interval just ended)
    const coupling::PowderLoads  lp        = interval_loads(schedule_.temperature(t1), false);
    const coupling::ToolingState tp        = solve_tooling(lp);
    const Snapshot               committed = snapshot();
    Snapshot                     last_trial;
    coupling::ToolingState       last_ts;
    coupling::PowderLoads        last_l;
    double                       last_x = NAN;
    TrialSink                    trial(history_.rows_written());
    auto G = [&](const std::vector<double> &x, std::vector<double> &g) {
      restore(committed);
      s_.interface.loads.reset();
      s_.interface.bore = {t0, e0, t1, x[0]};
      trial.clear();
      advance_until(t1, trial);
      const coupling::PowderLoads  l  = interval_loads(schedule_.temperature(t1), false);
      const coupling::ToolingState ts = solve_tooling(l);
      g.assign(1, ts.bore_radial_strain);
      last_trial = snapshot();
      last_ts = ts, last_l = l, last_x = x[0];
    };
    std::vector<double>              x{tp.bore_radial_strain};
    const coupling::FixedPointResult fp = coupling::solve_fixed_point(
      x, G, scene_.coupling.tolerance, scene_.coupling.max_iterations, scene_.coupling.anderson_depth);
    // commit the trial whose iterate was evaluated last
    restore(last_trial);
    for (const auto &row : trial.rows())
      out_.history_row(row);
    InterfaceState &I     = s_.interface;
    check_bore_strain(last_ts);
    I.tooling_state       = last_ts;
    I.last_loads          = last_l;
    I.last_iterations     = fp.iterations;
    I.last_residual       = fp.residual;
    s_.stats.max_iterations_used = std::max(s_.stats.max_iterations_used, fp.iterations);
    if (!fp.converged)
      ++s_.stats.unconverged_intervals;
    I.bore.e1 = last_x;
    ++I.exchanges;
    I.next_exchange = t1;
    I.loads.reset();
  }
} // namespace hotpress::run
