// Unit tests of the SUNDIALS adapter (coupling/sundials_adapter.h): KINSOL
// fixed point with Anderson acceleration and the error paths (a failing map,
// a throwing callback). (The ARKode oracle of the tests has its own:
// tests/support/test_ode_oracle.cc.)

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
} // namespace hotpress::coupling
