// deal.II 9.4 / SUNDIALS 6.4 ARKode behind the plain interface of ode_oracle.h.
//
// What is version-sensitive here (check these on a deal.II upgrade, together
// with coupling/sundials_adapter.cc):
//  * callbacks return int (0 ok, > 0 recoverable, < 0 fatal); 9.5 made them
//    void and reports errors by exceptions (RecoverableUserCallbackError);
//  * 9.4 checks SUNDIALS return codes with Assert(): a no-op in the release
//    library, std::abort() in the debug library. The oracle therefore makes
//    Assert() throw instead of abort while a SUNDIALS call runs
//    (ThrowingAsserts), installs an error handler and stops deal.II's time
//    loop from output_step(), which runs in C++ after every ARKStepEvolve()
//    (the release library would otherwise retry a failed step forever);
//  * 9.4 does not catch exceptions in callbacks: they are caught here and
//    rethrown after the solver has returned, never unwound through C frames;
//  * a Newton solver is used only if jacobian_times_vector is set (else
//    SUNDIALS' fixed-point solver, useless for stiff problems);
//    AdditionalData::minimum_step_size is ignored by 9.4; final_time is only
//    the stop time of the first solve_ode_incrementally(), later calls set the
//    stop time to their own end; ARKStepSetMaxNumSteps and the error handler
//    are set through custom_setup().

#include "ode_oracle.h"

#include "coupling/sundials_support.h"

#include <deal.II/sundials/arkode.h>

#include <arkode/arkode_arkstep.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hotpress::testing
{
  namespace
  {
    using namespace coupling::sundials_support;
  } // namespace

  namespace
  {
    /// The first error ARKode reported through its error handler.
    struct ArkodeErrors
    {
      bool        failed = false;
      int         code   = 0;
      std::string message;
    };

    void record_arkode_error(const int code, const char *module, const char *function, char *msg,
                             void *data)
    {
      if (code >= 0) // warnings (ARK_WARNING) are not failures
        return;
      auto &e = *static_cast<ArkodeErrors *>(data);
      if (e.failed)
        return;
      e.failed  = true;
      e.code    = code;
      e.message = std::string(module ? module : "ARKode") + "::" + (function ? function : "") +
                  ": " + (msg ? msg : "") + " (" + ARKStepGetReturnFlagName(code) + ")";
    }

    /// Thrown from output_step() to leave deal.II's time loop after a failure.
    struct StopIntegration
    {};

    /// Internal steps allowed per output interval (ARKode's default is 500).
    constexpr long max_steps_per_output = 1000000;
  } // namespace

  OdeSolution integrate_ode(const std::vector<double> &y0, const double t0, const double t1,
                            const std::vector<double> &output_times, const OdeRhs &f,
                            const double relative_tolerance, const double absolute_tolerance,
                            const bool stiff)
  {
    return integrate_ode(y0, t0, t1, output_times, f, relative_tolerance,
                         std::vector<double>(y0.size(), absolute_tolerance), stiff);
  }

  OdeSolution integrate_ode(const std::vector<double> &y0, const double t0, const double t1,
                            const std::vector<double> &output_times, const OdeRhs &f,
                            const double               relative_tolerance,
                            const std::vector<double> &absolute_tolerances, const bool stiff)
  {
    const std::size_t n = y0.size();
    if (n == 0)
      throw std::invalid_argument("integrate_ode: the initial state y0 is empty");
    if (!f)
      throw std::invalid_argument("integrate_ode: no right-hand side f given");
    if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 > t0))
      throw std::invalid_argument("integrate_ode: need finite t0 < t1 (t0 = " + format(t0) +
                                  ", t1 = " + format(t1) + ")");
    if (!(relative_tolerance > 0.0) || !(relative_tolerance < 1.0))
      throw std::invalid_argument("integrate_ode: relative tolerance = " +
                                  format(relative_tolerance) + " must be in (0, 1)");
    if (absolute_tolerances.size() != n)
      throw std::invalid_argument("integrate_ode: " + std::to_string(absolute_tolerances.size()) +
                                  " absolute tolerances for " + std::to_string(n) + " components");
    for (const double a : absolute_tolerances)
      if (!(a >= 0.0) || !std::isfinite(a))
        throw std::invalid_argument("integrate_ode: absolute tolerance = " + format(a) +
                                    " must be >= 0 and finite");
    for (const double v : y0)
      if (!std::isfinite(v))
        throw std::invalid_argument("integrate_ode: the initial state is not finite");
    std::vector<double> outputs = output_times.empty() ? std::vector<double>{t1} : output_times;
    for (std::size_t k = 0; k < outputs.size(); ++k)
      if (!(outputs[k] >= t0 && outputs[k] <= t1) || (k > 0 && outputs[k] < outputs[k - 1]))
        throw std::invalid_argument("integrate_ode: output time " + format(outputs[k]) +
                                    " is not in [t0, t1] = [" + format(t0) + ", " + format(t1) +
                                    "] or not in increasing order");

    // The first output time after t0: ARKode's first stop time (see below).
    const auto first_out = std::upper_bound(outputs.begin(), outputs.end(), t0);
    const double t_first = first_out == outputs.end() ? t1 : *first_out;

    using ARKode = dealii::SUNDIALS::ARKode<Vec>;
    // final_time is only used by 9.4 as ARKode's stop time at the first
    // solve_ode_incrementally(); each later call sets the stop time to its own
    // end. Starting with the first output time, ARKode thus steps exactly onto
    // every output time (ARK_TSTOP_RETURN): outputs are integrated states, not
    // interpolated and not the nearest step, and it never steps past the last.
    ARKode::AdditionalData data(
      t0, t_first,
      /*initial_step_size=*/0.0, // ARKode estimates h0
      /*output_period=*/t1 - t0, // one ARKStepEvolve() per requested output
      /*minimum_step_size=*/0.0, // (not used by 9.4)
      /*maximum_order=*/5, // ERK: Cash-Karp 6-4-5; DIRK: ARK548L2SA ESDIRK (L-stable)
      /*maximum_non_linear_iterations=*/10,
      /*implicit_function_is_linear=*/false,
      /*implicit_function_is_time_independent=*/false,
      /*mass_is_time_independent=*/false,
      /*anderson_acceleration_subspace=*/3,
      /*absolute_tolerance=*/*std::max_element(absolute_tolerances.begin(),
                                               absolute_tolerances.end()),
      /*relative_tolerance=*/relative_tolerance);

    OdeSolution        solution;
    ArkodeErrors       errors;
    std::exception_ptr user_error;
    Vec                atol(n);
    copy_out(absolute_tolerances, atol);
    std::vector<double> y_buf(n), f_buf(n), v_buf(n);
    Vec                 y_pert(n), f_pert(n);

    // f with the adapter's conventions: exceptions are stored and turned into
    // a fatal return code; a non-finite result is recoverable (ARKode retries
    // with a smaller step).
    auto rhs = [&](const double t, const Vec &y, Vec &ydot) -> int {
      if (user_error)
        return -1;
      copy_in(y, y_buf);
      std::fill(f_buf.begin(), f_buf.end(), 0.0);
      try
        {
          f(t, y_buf, f_buf);
          if (f_buf.size() != n)
            throw std::invalid_argument("integrate_ode: f changed the size of ydot from " +
                                        std::to_string(n) + " to " + std::to_string(f_buf.size()));
        }
      catch (...)
        {
          user_error = std::current_exception();
          return -1;
        }
      ++solution.rhs_evaluations;
      for (const double v : f_buf)
        if (!std::isfinite(v))
          return 1;
      copy_out(f_buf, ydot);
      return 0;
    };

    ARKode ode(data);
    if (stiff)
      {
        ode.implicit_function = rhs;
        // J v by a forward difference, J v ~ (f(t, y + sigma v) - f(t, y)) / sigma.
        // sigma makes the perturbation ~sqrt(eps) relative to each component's
        // scale |y_i| (floored by atol_i / rtol, where a component is "zero").
        ode.jacobian_times_vector =
          [&](const Vec &v, Vec &Jv, const double t, const Vec &y, const Vec &fy) -> int {
          double norm2 = 0.0;
          for (std::size_t i = 0; i < n; ++i)
            {
              const double scale = std::max(std::fabs(y[i]), atol[i] / relative_tolerance);
              const double w     = scale > 0.0 ? v[i] / scale : v[i];
              norm2 += w * w;
            }
          const double norm = std::sqrt(norm2 / static_cast<double>(n));
          if (norm == 0.0)
            {
              Jv = 0.0;
              return 0;
            }
          const double sigma = std::sqrt(std::numeric_limits<double>::epsilon()) / norm;
          for (std::size_t i = 0; i < n; ++i)
            y_pert[i] = y[i] + sigma * v[i];
          const int status = rhs(t, y_pert, f_pert);
          if (status != 0)
            return status;
          for (std::size_t i = 0; i < n; ++i)
            Jv[i] = (f_pert[i] - fy[i]) / sigma;
          return 0;
        };
      }
    else
      ode.explicit_function = rhs;
    ode.get_local_tolerances = [&atol]() -> Vec & { return atol; };
    ode.custom_setup         = [&](void *arkode_mem) {
      ARKStepSetErrHandlerFn(arkode_mem, record_arkode_error, &errors);
      ARKStepSetMaxNumSteps(arkode_mem, max_steps_per_output);
    };
    // runs in deal.II's C++ loop after every ARKStepEvolve(): leave it there
    ode.output_step = [&](const double, const Vec &, const unsigned int) {
      if (errors.failed || user_error)
        throw StopIntegration{};
    };

    Vec         y(n);
    copy_out(y0, y);
    double      t_reached = t0;
    std::string failure;
    try
      {
        const ThrowingAsserts throwing;
        for (const double t_out : outputs)
          {
            if (t_out > t_reached)
              {
                ode.solve_ode_incrementally(y, t_out);
                t_reached = t_out;
              }
            solution.times.push_back(t_out);
            solution.states.emplace_back(y.begin(), y.end());
          }
      }
    catch (const StopIntegration &)
      {}
    catch (const std::exception &e)
      {
        failure = e.what();
      }
    if (user_error)
      std::rethrow_exception(user_error);
    if (errors.failed || !failure.empty())
      {
        double t_now = t_reached;
        if (void *mem = ode.get_arkode_memory())
          ARKStepGetCurrentTime(mem, &t_now);
        throw std::runtime_error("integrate_ode: ARKode failed at t = " + format(t_now) +
                                 " on the way to t = " +
                                 format(outputs[std::min(solution.times.size(), outputs.size() - 1)]) +
                                 ": " +
                                 (errors.failed ? errors.message : failure));
      }
    if (void *mem = ode.get_arkode_memory())
      {
        long steps = 0;
        ARKStepGetNumSteps(mem, &steps);
        solution.steps = static_cast<unsigned long>(steps);
      }
    return solution;
  }
} // namespace hotpress::testing
