#pragma once
// The one place where hotpress talks to deal.II's SUNDIALS wrappers
// (ARCHITECTURE.md 12). deal.II 9.4's KINSOL and ARKode callbacks return int
// and do not catch exceptions; later releases changed both (void callbacks,
// recoverable-error exceptions, SUNDIALS 7 contexts). Everything that depends
// on that lives in sundials_adapter.cc; the interface below is plain C++ with
// std::vector<double>, so a deal.II upgrade is a change of that one file.
//
// Errors:
//  * bad arguments: std::invalid_argument naming the argument;
//  * an exception thrown by the user's function (G or f) is caught inside the
//    SUNDIALS callback, the solver is stopped, and the same exception is
//    rethrown from solve_fixed_point()/integrate_ode() (never unwinds through
//    SUNDIALS' C frames);
//  * a SUNDIALS failure never ends in deal.II's Assert() abort (which the
//    debug library would do): solve_fixed_point() reports converged = false
//    with a message, integrate_ode() throws std::runtime_error with SUNDIALS'
//    own message and the time reached.

#include <functional>
#include <string>
#include <vector>

namespace hotpress::coupling
{
  // --- fixed point: x = G(x), KINSOL with Anderson acceleration -------------

  struct FixedPointResult
  {
    unsigned    iterations = 0;     ///< evaluations of G
    double      residual   = 0.0;   ///< max_i |G(x)_i - x_i| at the returned x
    bool        converged  = false; ///< residual <= tolerance
    std::string message;            ///< what happened (always set)
  };

  /// G(x) -> g; g has the size of x on entry and must keep it.
  using FixedPointMap =
    std::function<void(const std::vector<double> &x, std::vector<double> &g)>;

  /// Solves x = G(x) with SUNDIALS KINSOL (SolutionStrategy::fixed_point,
  /// Anderson acceleration with min(@p anderson_depth, x.size()) vectors;
  /// 0 = plain Picard iteration x <- G(x)), starting from @p x.
  ///
  /// Convergence test: max_i |G(x)_i - x_i| <= @p tolerance, evaluated by this
  /// adapter at every G evaluation. (KINSOL's own test for fixed point in
  /// SUNDIALS 6.4 is different: ||D_F (x_{k+1} - x_k)||_inf <= fnormtol,
  /// the change between consecutive *accelerated* iterates, which equals
  /// G(x_k) - x_k only without acceleration; and fnormtol = 0 means
  /// uround^{1/3} ~ 6e-6, not zero. So KINSOL's tolerance is set to the
  /// smallest positive double and the adapter stops KINSOL itself.)
  ///
  /// At most @p max_iterations evaluations of G. On return @p x holds the
  /// last iterate at which G was evaluated with a finite result (the
  /// converged one when converged); residual is the residual there.
  FixedPointResult solve_fixed_point(std::vector<double> &x, const FixedPointMap &G,
                                     double tolerance, unsigned max_iterations,
                                     unsigned anderson_depth);

  // --- initial value problems: y' = f(t, y), ARKode ---------------------------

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
} // namespace hotpress::coupling
