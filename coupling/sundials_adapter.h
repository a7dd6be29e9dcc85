#pragma once
// The one place where the simulator talks to deal.II's SUNDIALS wrappers
// (ARCHITECTURE.md 12): the KINSOL fixed point of the iterated coupling.
// deal.II 9.4's KINSOL callbacks return int and do not catch exceptions;
// later releases changed both (void callbacks, recoverable-error exceptions,
// SUNDIALS 7 contexts). Everything that depends on that lives in
// sundials_adapter.cc (with coupling/sundials_support.h, the pieces every
// SUNDIALS user here shares); the interface below is plain C++ with
// std::vector<double>, so a deal.II upgrade changes that file (and, for the
// tests, their ARKode oracle tests/support/ode_oracle.cc).
//
// Errors:
//  * bad arguments: std::invalid_argument naming the argument;
//  * an exception thrown by the user's map G is caught inside the
//    SUNDIALS callback, the solver is stopped, and the same exception is
//    rethrown from solve_fixed_point() (never unwinds through SUNDIALS' C
//    frames);
//  * a SUNDIALS failure never ends in deal.II's Assert() abort (which the
//    debug library would do): solve_fixed_point() reports converged = false
//    with a message.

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

} // namespace hotpress::coupling
