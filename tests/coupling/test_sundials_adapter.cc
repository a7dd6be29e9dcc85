// Unit tests of the SUNDIALS adapter (coupling/sundials_adapter.h): KINSOL
// fixed point with Anderson acceleration, ARKode explicit and implicit
// (stiff) integration, and the error paths (a failing map, a throwing
// callback, an integrator that cannot finish).

#include "coupling/sundials_adapter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace hotpress::coupling
{
  namespace
  {
    double max_abs_diff(const std::vector<double> &a, const std::vector<double> &b)
    {
      double d = 0.0;
      for (std::size_t i = 0; i < a.size(); ++i)
        d = std::max(d, std::fabs(a[i] - b[i]));
      return d;
    }

    /// The 2-D linear contraction x -> A x + b with A = Q diag(0.9, 0.5) Q^T,
    /// spectral radius 0.9 (Q a rotation by 30 degrees), fixed point x* = (1, 2).
    struct LinearMap
    {
      double a11, a12, a21, a22, b1, b2;
      LinearMap()
      {
        const double c = std::cos(M_PI / 6.0), s = std::sin(M_PI / 6.0);
        const double l1 = 0.9, l2 = 0.5;
        a11 = l1 * c * c + l2 * s * s;
        a12 = (l1 - l2) * c * s;
        a21 = a12;
        a22 = l1 * s * s + l2 * c * c;
        // b = (I - A) x*
        b1 = 1.0 - (a11 * 1.0 + a12 * 2.0);
        b2 = 2.0 - (a21 * 1.0 + a22 * 2.0);
      }
      void operator()(const std::vector<double> &x, std::vector<double> &g) const
      {
        g[0] = a11 * x[0] + a12 * x[1] + b1;
        g[1] = a21 * x[0] + a22 * x[1] + b2;
      }
    };
  } // namespace

  // --- fixed point -------------------------------------------------------------

  TEST(SundialsFixedPoint, CosineComponentwiseWithAndersonAndPlain)
  {
    // x = cos(x): the Dottie number 0.7390851332151607 in every component
    const double dottie = 0.7390851332151607;
    auto         G      = [](const std::vector<double> &x, std::vector<double> &g) {
      for (std::size_t i = 0; i < x.size(); ++i)
        g[i] = std::cos(x[i]);
    };
    for (const unsigned depth : {0u, 3u})
      {
        std::vector<double> x = {0.0, 0.5, 1.0, 2.0, -1.0};
        const auto          r = solve_fixed_point(x, G, 1e-12, 500, depth);
        EXPECT_TRUE(r.converged) << r.message;
        EXPECT_LE(r.residual, 1e-12);
        EXPECT_GT(r.iterations, 1u);
        for (const double v : x)
          EXPECT_NEAR(v, dottie, 1e-11) << "depth " << depth;
        // the reported residual is max|G(x) - x| at the returned x
        std::vector<double> g(x.size());
        G(x, g);
        EXPECT_DOUBLE_EQ(max_abs_diff(g, x), r.residual);
      }
  }

  TEST(SundialsFixedPoint, AndersonNeedsFarFewerIterationsThanPlainIteration)
  {
    // Plain iteration contracts the error by 0.9 per step: ~ln(1e-10)/ln(0.9)
    // = 220 evaluations. Anderson acceleration on a linear 2-D map is exact
    // (GMRES-like) after a few steps.
    const LinearMap A;
    auto G = [&A](const std::vector<double> &x, std::vector<double> &g) { A(x, g); };

    std::vector<double> x_plain = {10.0, -7.0};
    const auto          plain   = solve_fixed_point(x_plain, G, 1e-10, 1000, 0);
    ASSERT_TRUE(plain.converged) << plain.message;

    std::vector<double> x_aa = {10.0, -7.0};
    const auto          aa   = solve_fixed_point(x_aa, G, 1e-10, 1000, 2);
    ASSERT_TRUE(aa.converged) << aa.message;

    EXPECT_NEAR(x_plain[0], 1.0, 1e-8);
    EXPECT_NEAR(x_plain[1], 2.0, 1e-8);
    EXPECT_NEAR(x_aa[0], 1.0, 1e-9);
    EXPECT_NEAR(x_aa[1], 2.0, 1e-9);
    EXPECT_GT(plain.iterations, 150u);
    EXPECT_LE(aa.iterations, 10u);
    EXPECT_LT(5 * aa.iterations, plain.iterations);
  }

  TEST(SundialsFixedPoint, ToleranceIsOnTheResidualNotOnTheStep)
  {
    // A slow contraction (factor 0.999) makes steps small long before the
    // residual is: KINSOL's own default test would stop far too early.
    auto G = [](const std::vector<double> &x, std::vector<double> &g) {
      g[0] = 0.999 * x[0] + 0.001 * 3.0; // fixed point 3
    };
    std::vector<double> x = {0.0};
    const auto          r = solve_fixed_point(x, G, 1e-9, 100000, 0);
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_LE(std::fabs(0.001 * (3.0 - x[0])), 1e-9);
    // |x - 3| = residual / 0.001: tight only because the residual test is
    EXPECT_NEAR(x[0], 3.0, 1.1e-6);
    EXPECT_GT(r.iterations, 10000u);
  }

  TEST(SundialsFixedPoint, ExpandingMapReportsNotConverged)
  {
    // x -> 2 x + 1 has the (repelling) fixed point -1; plain iteration diverges
    auto G = [](const std::vector<double> &x, std::vector<double> &g) {
      for (std::size_t i = 0; i < x.size(); ++i)
        g[i] = 2.0 * x[i] + 1.0;
    };
    std::vector<double> x = {0.0, 1.0};
    const auto          r = solve_fixed_point(x, G, 1e-10, 30, 0);
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.iterations, 30u);
    EXPECT_GT(r.residual, 1.0);
    EXPECT_NE(r.message.find("not converged"), std::string::npos) << r.message;

    // an oscillating map that Anderson cannot fix within a tiny budget
    auto H = [](const std::vector<double> &x, std::vector<double> &g) {
      g[0] = std::cos(3.0 * x[0]) + 2.0 * std::sin(7.0 * x[0]);
    };
    std::vector<double> y = {0.3};
    const auto          s = solve_fixed_point(y, H, 1e-14, 3, 1);
    EXPECT_FALSE(s.converged);
    EXPECT_LE(s.iterations, 3u);
    EXPECT_FALSE(s.message.empty());
  }

  TEST(SundialsFixedPoint, NonFiniteMapReportsNotConverged)
  {
    auto G = [](const std::vector<double> &x, std::vector<double> &g) {
      g[0] = x[0] > 1.5 ? NAN : x[0] + 1.0;
    };
    std::vector<double> x = {0.0};
    const auto          r = solve_fixed_point(x, G, 1e-10, 100, 0);
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.iterations, 3u);
    EXPECT_NE(r.message.find("not finite"), std::string::npos) << r.message;
    EXPECT_EQ(x[0], 1.0); // the last iterate with a finite G(x)

    // With acceleration, the constant residual G(x) - x = 1 makes Anderson's
    // least-squares problem singular (df = 0): KINSOL fails inside. That is a
    // clean "not converged", never an abort.
    std::vector<double> y = {0.0};
    const auto          s = solve_fixed_point(y, G, 1e-10, 100, 2);
    EXPECT_FALSE(s.converged);
    EXPECT_NE(s.message.find("not converged"), std::string::npos) << s.message;
    EXPECT_TRUE(std::isfinite(y[0]));
  }

  TEST(SundialsFixedPoint, ExceptionInTheMapPropagates)
  {
    int  calls = 0;
    auto G     = [&calls](const std::vector<double> &x, std::vector<double> &g) {
      if (++calls == 4)
        throw std::domain_error("G failed on purpose");
      g[0] = std::cos(x[0]);
    };
    for (const unsigned depth : {0u, 2u})
      {
        calls                 = 0;
        std::vector<double> x = {1.0};
        EXPECT_THROW(solve_fixed_point(x, G, 1e-12, 100, depth), std::domain_error);
        EXPECT_EQ(calls, 4); // stopped at once
      }
    // and the adapter is usable afterwards
    std::vector<double> x = {1.0};
    calls                 = 100;
    EXPECT_TRUE(solve_fixed_point(x, G, 1e-12, 200, 1).converged);
  }

  TEST(SundialsFixedPoint, RejectsBadArguments)
  {
    auto                G = [](const std::vector<double> &x, std::vector<double> &g) { g = x; };
    std::vector<double> empty;
    std::vector<double> x = {1.0};
    EXPECT_THROW(solve_fixed_point(empty, G, 1e-8, 10, 0), std::invalid_argument);
    EXPECT_THROW(solve_fixed_point(x, G, 0.0, 10, 0), std::invalid_argument);
    EXPECT_THROW(solve_fixed_point(x, G, 1e-8, 0, 0), std::invalid_argument);
    auto bad = [](const std::vector<double> &, std::vector<double> &g) { g.resize(3); };
    EXPECT_THROW(solve_fixed_point(x, bad, 1e-8, 10, 0), std::invalid_argument);
  }

  // --- ODE -----------------------------------------------------------------------

  TEST(SundialsOde, ExponentialDecayExplicitAndImplicit)
  {
    const double k = 2.5;
    auto f = [k](double, const std::vector<double> &y, std::vector<double> &ydot) {
      ydot[0] = -k * y[0];
    };
    const std::vector<double> times = {0.0, 0.1, 0.37, 1.0, 1.5, 2.0, 3.7, 4.0};
    for (const bool stiff : {false, true})
      {
        const auto sol = integrate_ode({1.0}, 0.0, 4.0, times, f, 1e-11, 1e-16, stiff);
        ASSERT_EQ(sol.times.size(), times.size());
        for (std::size_t m = 0; m < times.size(); ++m)
          {
            EXPECT_EQ(sol.times[m], times[m]);
            const double exact = std::exp(-k * times[m]);
            EXPECT_NEAR(sol.states[m][0], exact, 1e-8 * exact)
              << (stiff ? "DIRK" : "ERK") << " at t = " << times[m];
          }
        EXPECT_GT(sol.steps, 5u);
      }
  }

  TEST(SundialsOde, ManyOutputTimesAreExact)
  {
    // Output times much denser than the integrator's natural steps, and
    // irregular: every one must be accurate (a nearest-step answer would be
    // off by ~ y' h).
    auto f = [](double t, const std::vector<double> &y, std::vector<double> &ydot) {
      ydot[0] = -y[0] + std::cos(t); // y = (cos t + sin t)/2 + (y0 - 1/2) e^{-t}
    };
    auto exact = [](double t) { return 0.5 * (std::cos(t) + std::sin(t)) + 0.5 * std::exp(-t); };
    std::vector<double> times;
    for (int m = 0; m <= 300; ++m)
      times.push_back(0.01 * m + 0.003 * std::sin(1.7 * m) * (m > 0 && m < 300));
    for (const bool stiff : {false, true})
      {
        const auto sol = integrate_ode({1.0}, 0.0, 3.0, times, f, 1e-10, 1e-13, stiff);
        ASSERT_EQ(sol.states.size(), times.size());
        for (std::size_t m = 0; m < times.size(); ++m)
          EXPECT_NEAR(sol.states[m][0], exact(times[m]), 1e-8) << "t = " << times[m];
      }
  }

  TEST(SundialsOde, StiffLinearSystem)
  {
    // y' = A y, A = P diag(-1, -1e6) P^{-1} with P = [[1, 1], [1, -1]]:
    // y(t) = c1 e^{-t} (1, 1) + c2 e^{-1e6 t} (1, -1).
    const double l1 = -1.0, l2 = -1.0e6;
    const double a = 0.5 * (l1 + l2), b = 0.5 * (l1 - l2); // A = [[a, b], [b, a]]
    auto f = [a, b](double, const std::vector<double> &y, std::vector<double> &ydot) {
      ydot[0] = a * y[0] + b * y[1];
      ydot[1] = b * y[0] + a * y[1];
    };
    const double              c1 = 1.5, c2 = 0.5; // y0 = (2, 1)
    const std::vector<double> times = {1e-7, 1e-6, 1e-5, 1e-3, 0.1, 0.5, 1.0, 2.0};
    const auto sol = integrate_ode({c1 + c2, c1 - c2}, 0.0, 2.0, times, f, 1e-9, 1e-12, true);
    for (std::size_t m = 0; m < times.size(); ++m)
      {
        const double t = times[m], e1 = c1 * std::exp(l1 * t), e2 = c2 * std::exp(l2 * t);
        const double y0 = e1 + e2, y1 = e1 - e2;
        EXPECT_NEAR(sol.states[m][0], y0, 1e-6 * std::fabs(y0)) << "t = " << t;
        EXPECT_NEAR(sol.states[m][1], y1, 1e-6 * std::fabs(y1)) << "t = " << t;
      }
    // stiffness handled implicitly: an explicit method would need
    // ~ 2 s / (3e-6 s) ~ 7e5 steps for stability alone
    EXPECT_LT(sol.steps, 5000u);
  }

  TEST(SundialsOde, RobertsonStiffSmokeTest)
  {
    // Robertson's chemical kinetics, y(0) = (1, 0, 0), eigenvalues down to
    // ~ -1e4 at t = 40. Reference (Hairer & Wanner's ROBER; CVODE's
    // cvRoberts_dns prints the same to 7 digits):
    //   y(0.4) = (0.98517211386, 3.3863953790e-5, 1.4794022185e-2)
    //   y(40)  = (0.71582706872, 9.1855347646e-6, 0.28416374575)
    auto f = [](double, const std::vector<double> &y, std::vector<double> &ydot) {
      ydot[0] = -0.04 * y[0] + 1.0e4 * y[1] * y[2];
      ydot[2] = 3.0e7 * y[1] * y[1];
      ydot[1] = -ydot[0] - ydot[2];
    };
    const auto sol = integrate_ode({1.0, 0.0, 0.0}, 0.0, 40.0, {0.4, 4.0, 40.0}, f, 1e-8,
                                   std::vector<double>{1e-12, 1e-16, 1e-12}, true);
    const auto &y = sol.states.back();
    EXPECT_NEAR(y[0], 0.71582706872, 1e-8);
    EXPECT_NEAR(y[1], 9.1855347646e-6, 1e-12);
    EXPECT_NEAR(y[2], 0.28416374575, 1e-8);
    EXPECT_NEAR(y[0] + y[1] + y[2], 1.0, 1e-10); // conservation
    EXPECT_NEAR(sol.states[0][0], 0.98517211386, 1e-8);
    EXPECT_NEAR(sol.states[0][1], 3.3863953790e-5, 1e-12);
    EXPECT_NEAR(sol.states[0][2], 1.4794022185e-2, 1e-8);
    EXPECT_LT(sol.steps, 2000u); // ~440 in practice
  }

  TEST(SundialsOde, ExceptionInTheRightHandSidePropagates)
  {
    for (const bool stiff : {false, true})
      {
        auto f = [](double t, const std::vector<double> &y, std::vector<double> &ydot) {
          if (t > 0.5)
            throw std::domain_error("f failed on purpose");
          ydot[0] = -y[0];
        };
        EXPECT_THROW(integrate_ode({1.0}, 0.0, 1.0, {}, f, 1e-8, 1e-10, stiff), std::domain_error);
      }
  }

  TEST(SundialsOde, IntegratorFailureIsAnExceptionNotAnAbort)
  {
    // y' = y^2, y(0) = 1 blows up at t = 1: ARKode cannot reach t = 2
    auto f = [](double, const std::vector<double> &y, std::vector<double> &ydot) {
      ydot[0] = y[0] * y[0];
    };
    for (const bool stiff : {false, true})
      {
        try
          {
            integrate_ode({1.0}, 0.0, 2.0, {0.5, 2.0}, f, 1e-8, 1e-10, stiff);
            ADD_FAILURE() << "no exception";
          }
        catch (const std::runtime_error &e)
          {
            EXPECT_NE(std::string(e.what()).find("ARKode failed"), std::string::npos) << e.what();
          }
      }
  }

  TEST(SundialsOde, RejectsBadArguments)
  {
    auto f = [](double, const std::vector<double> &y, std::vector<double> &ydot) { ydot = y; };
    EXPECT_THROW(integrate_ode({}, 0.0, 1.0, {}, f, 1e-6, 1e-8, false), std::invalid_argument);
    EXPECT_THROW(integrate_ode({1.0}, 1.0, 1.0, {}, f, 1e-6, 1e-8, false), std::invalid_argument);
    EXPECT_THROW(integrate_ode({1.0}, 0.0, 1.0, {2.0}, f, 1e-6, 1e-8, false),
                 std::invalid_argument);
    EXPECT_THROW(integrate_ode({1.0}, 0.0, 1.0, {0.5, 0.2}, f, 1e-6, 1e-8, false),
                 std::invalid_argument);
    EXPECT_THROW(integrate_ode({1.0}, 0.0, 1.0, {}, f, 0.0, 1e-8, false), std::invalid_argument);
    EXPECT_THROW(integrate_ode({1.0, 2.0}, 0.0, 1.0, {}, f, 1e-6, std::vector<double>{1e-8}, false),
                 std::invalid_argument);
  }
} // namespace hotpress::coupling
