// deal.II 9.4 / SUNDIALS 6.4 behind the plain interface of sundials_adapter.h.
//
// What is version-sensitive here (check these on a deal.II upgrade, together
// with the test oracle tests/support/ode_oracle.cc, which uses ARKode the
// same way):
//  * callbacks return int (0 ok, > 0 recoverable, < 0 fatal); 9.5 made them
//    void and reports errors by exceptions (RecoverableUserCallbackError);
//  * 9.4 checks SUNDIALS return codes with Assert(): a no-op in the release
//    library, std::abort() in the debug library. The adapter therefore (a)
//    never lets KINSOL fail in the first place (it stops the iteration itself,
//    see solve_fixed_point) and (b) makes Assert() throw instead of abort while
//    a SUNDIALS call runs (ThrowingAsserts);
//  * 9.4 does not catch exceptions in callbacks: they are caught here and
//    rethrown after the solver has returned, never unwound through C frames.

#include "coupling/sundials_adapter.h"

#include "coupling/sundials_support.h"

#include <deal.II/sundials/kinsol.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace hotpress::coupling
{
  namespace
  {
    using namespace sundials_support;
  } // namespace

  // ---------------------------------------------------------------------------
  // Fixed point
  // ---------------------------------------------------------------------------

  FixedPointResult solve_fixed_point(std::vector<double> &x, const FixedPointMap &G,
                                     const double tolerance, const unsigned max_iterations,
                                     const unsigned anderson_depth)
  {
    if (x.empty())
      throw std::invalid_argument("solve_fixed_point: the initial guess x is empty");
    if (!G)
      throw std::invalid_argument("solve_fixed_point: no map G given");
    if (!(tolerance > 0.0) || !std::isfinite(tolerance))
      throw std::invalid_argument("solve_fixed_point: tolerance = " + format(tolerance) +
                                  " must be positive and finite");
    if (max_iterations == 0)
      throw std::invalid_argument("solve_fixed_point: max_iterations must be >= 1");
    for (const double v : x)
      if (!std::isfinite(v))
        throw std::invalid_argument("solve_fixed_point: the initial guess is not finite");

    const std::size_t n = x.size();
    using KINSOL        = dealii::SUNDIALS::KINSOL<Vec>;
    // More than n differences of residuals are linearly dependent: KINSOL's QR
    // update would divide by a zero diagonal (NaN iterates). Depth <= n.
    const auto depth = static_cast<unsigned>(std::min<std::size_t>(anderson_depth, n));

    // The adapter decides convergence itself (max |G(x) - x| <= tolerance at
    // every evaluation) and then "freezes" the map: the callback returns
    // G(x) := x, so KINSOL's next change is exactly zero and it returns
    // KIN_SUCCESS with the frozen iterate (with Anderson acceleration too: the
    // residual is zero, so are the least-squares coefficients). KINSOL's own
    // tolerance is the smallest positive double (0 would mean its default
    // uround^{1/3}), so it cannot stop earlier on its step-based test; its
    // iteration cap lies beyond ours, so it does not fail at the cap either.
    KINSOL::AdditionalData data(KINSOL::AdditionalData::fixed_point,
                                /*maximum_non_linear_iterations=*/max_iterations + 2,
                                /*function_tolerance=*/std::numeric_limits<double>::min(),
                                /*step_tolerance=*/0.0,
                                /*no_init_setup=*/false,
                                /*maximum_setup_calls=*/0,
                                /*maximum_newton_step=*/0.0,
                                /*dq_relative_error=*/0.0,
                                /*maximum_beta_failures=*/0,
                                /*anderson_subspace_size=*/depth);

    FixedPointResult    result;
    std::vector<double> x_in(n), g_out(n);
    std::vector<double> x_last = x; // last iterate evaluated with a finite result
    std::vector<double> g_last = x; // G(x_last): where a restart continues
    double              r_last = INFINITY;
    bool                frozen = false;
    std::exception_ptr  user_error;

    const auto iteration_function = [&](const Vec &src, Vec &dst) -> int {
      dst = src; // the frozen map, unless G is evaluated below
      if (frozen)
        return 0;
      copy_in(src, x_in);
      std::fill(g_out.begin(), g_out.end(), 0.0);
      try
        {
          G(x_in, g_out);
          if (g_out.size() != n)
            throw std::invalid_argument("solve_fixed_point: G changed the size of its result from " +
                                        std::to_string(n) + " to " +
                                        std::to_string(g_out.size()));
        }
      catch (...)
        {
          user_error = std::current_exception();
          frozen     = true;
          return 0;
        }
      ++result.iterations;
      double r      = 0.0;
      bool   finite = true;
      for (std::size_t i = 0; i < n; ++i)
        {
          const double d = g_out[i] - x_in[i];
          finite         = finite && std::isfinite(d);
          r              = std::max(r, std::fabs(d));
        }
      if (!finite)
        {
          frozen         = true;
          result.message = "not converged: G(x) is not finite at evaluation " + std::to_string(result.iterations);
          return 0;
        }
      x_last = x_in;
      g_last = g_out;
      r_last = r;
      if (r <= tolerance)
        {
          frozen           = true;
          result.converged = true;
          result.message   = "converged: max|G(x) - x| = " + format(r) + " <= " +
                           format(tolerance) + " after " + std::to_string(result.iterations) +
                           " evaluations of G";
          return 0;
        }
      if (result.iterations >= max_iterations)
        {
          frozen         = true;
          result.message = "not converged: max|G(x) - x| = " + format(r) + " > " +
                           format(tolerance) + " after the maximum of " +
                           std::to_string(max_iterations) + " evaluations of G";
          return 0;
        }
      copy_out(g_out, dst);
      return 0;
    };

    // deal.II 9.4 ignores KINSOL's return code in the release library, and
    // KINSOL's Anderson update can fail internally (a rank-deficient QR of the
    // residual differences) and stop early. Whenever KINSOL returns before the
    // adapter has decided, it is restarted at G of the last finite iterate with a
    // fresh (empty) Anderson history; the budget of evaluations of G is shared.
    std::string kinsol_error;
    unsigned    stalled_restarts = 0;
    while (!frozen)
      {
        const unsigned before = result.iterations;
        KINSOL         solver(data);
        solver.reinit_vector      = [n](Vec &v) { v.reinit(n); };
        solver.iteration_function = iteration_function;
        Vec u(n);
        copy_out(g_last, u); // one plain fixed-point step beyond x_last
        try
          {
            const ThrowingAsserts throwing;
            solver.solve(u);
          }
        catch (const std::exception &e)
          {
            kinsol_error = e.what();
          }
        if (frozen)
          break;
        // a restart that evaluates G at most once more cannot make progress
        stalled_restarts = result.iterations > before + 1 ? 0 : stalled_restarts + 1;
        if (stalled_restarts >= 2)
          break;
      }
    if (user_error)
      std::rethrow_exception(user_error);

    x               = x_last;
    result.residual = r_last;
    if (result.message.empty())
      // KINSOL stopped before the adapter did: only possible if it stagnated
      // (x_{k+1} == x_k bitwise with G(x_k) != x_k) or failed internally
      result.message = "not converged: KINSOL stopped after " +
                       std::to_string(result.iterations) + " evaluations of G with max|G(x) - x| = " +
                       format(r_last) + (kinsol_error.empty() ? "" : " (" + kinsol_error + ")");
    return result;
  }

} // namespace hotpress::coupling
