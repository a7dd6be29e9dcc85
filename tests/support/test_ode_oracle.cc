// Unit tests of the ODE oracle of the tests (tests/support/ode_oracle.h):
// ARKode explicit and implicit (stiff) integration against closed forms, and
// the error paths (a throwing right-hand side, an integrator that cannot
// finish).

#include "ode_oracle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace hotpress::testing
{
  TEST(OdeOracle, ExponentialDecayExplicitAndImplicit)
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

  TEST(OdeOracle, ManyOutputTimesAreExact)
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

  TEST(OdeOracle, StiffLinearSystem)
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

  TEST(OdeOracle, RobertsonStiffSmokeTest)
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

  TEST(OdeOracle, ExceptionInTheRightHandSidePropagates)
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

  TEST(OdeOracle, IntegratorFailureIsAnExceptionNotAnAbort)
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

  TEST(OdeOracle, RejectsBadArguments)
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
} // namespace hotpress::testing
