#pragma once
// An ODE oracle for tests: y' = f(t, y) integrated with SUNDIALS ARKode
// through deal.II 9.4's wrapper, to tolerances far below what a test
// compares (tests/coupling/test_two_particle_reference.cc integrates the
// quasi-static two-particle equations with it). Test support, not part of
// the simulator: the simulator's one SUNDIALS adapter is
// coupling/sundials_adapter.h (KINSOL); this file follows its conventions.
//
// Errors:
//  * bad arguments: std::invalid_argument naming the argument;
//  * an exception thrown by f is caught inside the SUNDIALS callback, the
//    integration is stopped, and the same exception is rethrown from
//    integrate_ode() (never unwinds through SUNDIALS' C frames);
//  * an ARKode failure never ends in deal.II's Assert() abort (which the
//    debug library would do): integrate_ode() throws std::runtime_error with
//    SUNDIALS' own message and the time reached.

#include <functional>
#include <vector>

namespace hotpress::testing
{
  struct OdeSolution
  {
    std::vector<double>              times;  ///< the requested output times
    std::vector<std::vector<double>> states; ///< y at each output time
    unsigned long steps           = 0;       ///< ARKode internal steps taken
    unsigned long rhs_evaluations = 0;       ///< calls of f (finite-difference products included)
  };

  /// f(t, y) -> ydot; ydot has the size of y on entry and must keep it.
  using OdeRhs =
    std::function<void(double t, const std::vector<double> &y, std::vector<double> &ydot)>;

  /// Integrates y' = f(t, y), y(t0) = y0 with SUNDIALS ARKode (ARKStep) and
  /// returns y at each of @p output_times (non-decreasing, in [t0, t1]; empty:
  /// just t1). ARKode's stop time is set to each output time in turn, so the
  /// integrator steps exactly onto it (its last step before is shortened): the
  /// outputs are integrated states at exactly those times, neither
  /// interpolated nor the nearest step. Integration ends at the last output
  /// time (t1 bounds the interval).
  ///
  /// !stiff: explicit Runge-Kutta (ERK, order 5, Cash-Karp 6-4-5).
  /// stiff:  diagonally implicit RK (order 5, ARK548L2SA ESDIRK, L-stable) with
  ///         a Newton iteration whose linear systems (I - gamma J) are solved by
  ///         SUNDIALS' GMRES with Jacobian-vector products J v taken by forward
  ///         differences of f: Jacobian-free Newton-Krylov; f is all one gives.
  ///
  /// Local error control: WRMS norm of e_i / (rtol |y_i| + atol_i) <= 1.
  OdeSolution integrate_ode(const std::vector<double> &y0, double t0, double t1,
                            const std::vector<double> &output_times, const OdeRhs &f,
                            double relative_tolerance, double absolute_tolerance,
                            bool stiff);

  /// As above with one absolute tolerance per component (size of y0).
  OdeSolution integrate_ode(const std::vector<double> &y0, double t0, double t1,
                            const std::vector<double> &output_times, const OdeRhs &f,
                            double                     relative_tolerance,
                            const std::vector<double> &absolute_tolerances, bool stiff);
} // namespace hotpress::testing
