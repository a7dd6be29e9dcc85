// Unit tests of dem/specimen/random.h and dem/specimen/size_distribution.h against analytic
// results: the inverse normal CDF, the truncated log-normal's moments against
// numerical quadrature, the exact d^-3 conversion of volume tables, and the
// stratified sampling of the reference specimen's 1751 particles.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/physical_constants.h"
#include "common/units.h"
#include "dem/specimen/random.h"
#include "dem/specimen/size_distribution.h"

using hotpress::dem::inverse_standard_normal_cdf;
using hotpress::dem::Random;
using hotpress::dem::sample_diameters;
using hotpress::dem::SizeDistribution;
using hotpress::dem::standard_normal_cdf;
using hotpress::units::micrometre;
using Basis = SizeDistribution::Basis;

namespace
{
  /// Composite Simpson rule of f on [a, b] with n (even) intervals.
  double simpson(const std::function<double(double)> &f, const double a, const double b, const int n)
  {
    const double h   = (b - a) / n;
    double       sum = f(a) + f(b);
    for (int i = 1; i < n; ++i)
      sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
    return sum * h / 3.0;
  }

  /// Kolmogorov-Smirnov statistic sup |F_n - F| of @p samples against @p dist.
  double ks_statistic(std::vector<double> samples, const SizeDistribution &dist)
  {
    std::sort(samples.begin(), samples.end());
    const double n = static_cast<double>(samples.size());
    double       D = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i)
      {
        const double F = dist.number_cdf(samples[i]);
        D              = std::max({D, std::abs(F - i / n), std::abs((i + 1) / n - F)});
      }
    return D;
  }

  /// Runs @p f, expects std::invalid_argument, returns its message.
  template <typename F>
  std::string invalid_argument_message(F &&f)
  {
    try
      {
        f();
      }
    catch (const std::invalid_argument &e)
      {
        return e.what();
      }
    catch (...)
      {
        return "<other exception>";
      }
    return "<no exception>";
  }

  std::string write_file(const std::string &name, const std::string &text)
  {
    const auto path = std::filesystem::path(testing::TempDir()) / name;
    std::ofstream(path) << text;
    return path.string();
  }

  /// gtest-only substring check (no gmock), printing both strings on failure.
  testing::AssertionResult Contains(const std::string &text, const std::string &part)
  {
    if (text.find(part) != std::string::npos)
      return testing::AssertionSuccess();
    return testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
  }
} // namespace

// ----------------------------------------------------------------------------
// Random

TEST(Random, MatchesReferenceXoshiro256StarStarStream)
{
  // First outputs for seeds 42 and 0, from an independent implementation of
  // splitmix64 seeding + xoshiro256** 1.0 (the reference C code, transcribed):
  // the stream is bit-identical on every platform.
  Random r42(42);
  EXPECT_EQ(r42.next(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(r42.next(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(r42.next(), 0xae17533239e499a1ULL);
  EXPECT_EQ(r42.next(), 0xecb8ad4703b360a1ULL);
  Random r0(0);
  EXPECT_EQ(r0.next(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(r0.next(), 0xbf6e1f784956452aULL);
}

TEST(Random, SameSeedSameStreamDifferentSeedDifferentStream)
{
  Random a(12345), b(12345), c(12346);
  int    equal_to_c = 0;
  for (int i = 0; i < 1000; ++i)
    {
      const auto x = a.next();
      EXPECT_EQ(x, b.next());
      equal_to_c += (x == c.next());
    }
  EXPECT_EQ(equal_to_c, 0);
}

TEST(Random, StateRoundTripsForCheckpoints)
{
  Random r(7);
  for (int i = 0; i < 100; ++i)
    r.normal(); // normals included: no hidden cached variate
  const Random::State saved = r.state();
  std::vector<double>  first;
  for (int i = 0; i < 50; ++i)
    first.push_back(i % 2 ? r.uniform() : r.normal());

  Random restored(999);
  restored.set_state(saved);
  EXPECT_EQ(restored.state(), saved);
  for (int i = 0; i < 50; ++i)
    EXPECT_EQ(first[i], i % 2 ? restored.uniform() : restored.normal()) << "draw " << i;

  // The all-zero state (a fixed point of xoshiro) is refused.
  Random z(1);
  z.set_state({0, 0, 0, 0});
  EXPECT_NE(z.state(), (Random::State{0, 0, 0, 0}));
}

TEST(Random, UniformRangesAndMoments)
{
  Random       r(2024);
  const int    n = 200000;
  double       sum = 0.0, sum2 = 0.0;
  double       lo = 1.0, hi = 0.0;
  for (int i = 0; i < n; ++i)
    {
      const double u = r.uniform();
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      lo = std::min(lo, u);
      hi = std::max(hi, u);
      sum += u;
      sum2 += u * u;
    }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(sum2 / n - mean * mean, 1.0 / 12.0, 2e-3);
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1.0 - 1e-3);

  for (int i = 0; i < 1000; ++i)
    {
      const double x = r.uniform(-3.0, 5.0);
      ASSERT_GE(x, -3.0);
      ASSERT_LT(x, 5.0);
    }
}

TEST(Random, UniformIndexIsInRangeAndBalanced)
{
  Random           r(5);
  std::vector<int> count(7, 0);
  const int        n = 70000;
  for (int i = 0; i < n; ++i)
    {
      const auto k = r.uniform_index(7);
      ASSERT_LT(k, 7u);
      ++count[k];
    }
  for (const int c : count) // binomial sd = sqrt(n p (1-p)) ~ 92
    EXPECT_NEAR(c, n / 7, 5 * 92);
  EXPECT_EQ(r.uniform_index(1), 0u);
  EXPECT_EQ(r.uniform_index(0), 0u);
}

TEST(Random, NormalHasUnitMomentsAndIsSymmetric)
{
  Random    r(31415);
  const int n = 400000;
  double    s1 = 0.0, s2 = 0.0, s3 = 0.0, s4 = 0.0;
  int       below_minus_1_96 = 0;
  for (int i = 0; i < n; ++i)
    {
      const double x = r.normal();
      ASSERT_TRUE(std::isfinite(x));
      s1 += x;
      s2 += x * x;
      s3 += x * x * x;
      s4 += x * x * x * x;
      below_minus_1_96 += (x < -1.959963984540054);
    }
  EXPECT_NEAR(s1 / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(s2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(s3 / n, 0.0, 5.0 * std::sqrt(15.0 / n));
  EXPECT_NEAR(s4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));
  EXPECT_NEAR(below_minus_1_96 / static_cast<double>(n), 0.025, 5.0 * std::sqrt(0.025 * 0.975 / n));
  const double y = Random(1).normal(10.0, 2.0), z = Random(1).normal();
  EXPECT_DOUBLE_EQ(y, 10.0 + 2.0 * z);
}

TEST(InverseNormalCdf, MatchesReferenceQuantilesTo1e14)
{
  // Reference quantiles from Wichura's AS241 (Python statistics.NormalDist).
  const std::vector<std::pair<double, double>> reference = {
    {1e-300, -37.0470962993612},     {1e-10, -6.361340902404056},
    {0.001, -3.090232306167813},     {0.025, -1.9599639845400538},
    {0.3, -0.5244005127080407},      {0.975, 1.9599639845400536},
    {0.999, 3.090232306167813},      {1.0 - 1e-12, 7.0344869100478356}};
  for (const auto &[p, x] : reference)
    EXPECT_NEAR(inverse_standard_normal_cdf(p), x, 1e-14 * std::abs(x)) << "p = " << p;
  EXPECT_EQ(inverse_standard_normal_cdf(0.5), 0.0);
  EXPECT_EQ(inverse_standard_normal_cdf(0.0), -INFINITY);
  EXPECT_EQ(inverse_standard_normal_cdf(1.0), INFINITY);
  EXPECT_TRUE(std::isnan(inverse_standard_normal_cdf(1.5)));
  EXPECT_TRUE(std::isnan(inverse_standard_normal_cdf(-0.1)));
}

TEST(InverseNormalCdf, RoundTripsThroughTheCdf)
{
  // Phi(Phi^-1(p)) = p to ~1e-14 relative on the lower half (where Phi is
  // accurate), and the antisymmetry Phi^-1(1-p) = -Phi^-1(p) is exact.
  for (double p = 1e-15; p <= 0.5; p *= 1.37)
    {
      const double x = inverse_standard_normal_cdf(p);
      EXPECT_NEAR(standard_normal_cdf(x), p, 2e-14 * p) << "p = " << p;
      EXPECT_EQ(inverse_standard_normal_cdf(1.0 - p), -inverse_standard_normal_cdf(1.0 - (1.0 - p)));
    }
  double previous = -INFINITY;
  for (int i = 1; i < 10000; ++i)
    {
      const double x = inverse_standard_normal_cdf(i / 10000.0);
      EXPECT_GT(x, previous);
      previous = x;
    }
}

// ----------------------------------------------------------------------------
// Truncated log-normal

TEST(LogNormal, CdfAndInverseAreConsistent)
{
  const auto dist = SizeDistribution::default_log_normal();
  EXPECT_DOUBLE_EQ(dist.d_min(), micrometre(1.5));
  EXPECT_DOUBLE_EQ(dist.d_max(), micrometre(19.5));
  EXPECT_EQ(dist.number_cdf(dist.d_min()), 0.0);
  EXPECT_EQ(dist.number_cdf(dist.d_max()), 1.0);
  EXPECT_EQ(dist.number_cdf(micrometre(1.0)), 0.0);
  EXPECT_EQ(dist.number_cdf(micrometre(25.0)), 1.0);
  EXPECT_DOUBLE_EQ(dist.inverse_number_cdf(0.0), dist.d_min());
  EXPECT_DOUBLE_EQ(dist.inverse_number_cdf(1.0), dist.d_max());

  for (int i = 1; i < 1000; ++i)
    {
      const double u = i / 1000.0;
      const double d = dist.inverse_number_cdf(u);
      EXPECT_NEAR(dist.number_cdf(d), u, 1e-13) << "u = " << u;
    }
  // Very close to both ends (the upper tail is handled through Q = 1 - Phi).
  for (const double u : {1e-12, 1e-6, 1.0 - 1e-6, 1.0 - 1e-12})
    EXPECT_NEAR(dist.number_cdf(dist.inverse_number_cdf(u)), u, 1e-13) << "u = " << u;

  // Median of the truncated distribution from the untruncated one, analytically.
  const double z_min = std::log(1.5 / 3.35) / 0.6, z_max = std::log(19.5 / 3.35) / 0.6;
  const double mass  = standard_normal_cdf(z_max) - standard_normal_cdf(z_min);
  EXPECT_NEAR(dist.number_cdf(micrometre(3.35)), (0.5 - standard_normal_cdf(z_min)) / mass, 1e-14);
}

TEST(LogNormal, MomentsMatchNumericalQuadrature)
{
  for (const auto &dist : {SizeDistribution::default_log_normal(),
                           SizeDistribution::log_normal(micrometre(9.0), 0.35, micrometre(1.5), micrometre(19.5)),
                           SizeDistribution::log_normal(micrometre(2.0), 1.2, micrometre(1.9), micrometre(60.0))})
    {
      // Integrate in ln d (smooth integrand): dd = d dln d. exp(log(d_max)) may
      // round above d_max, where the pdf is 0: clamp to the support.
      const double a = std::log(dist.d_min()), b = std::log(dist.d_max());
      const auto   pdf = [&dist](const double d) {
        return dist.number_pdf(std::clamp(d, dist.d_min(), dist.d_max()));
      };
      const auto   moment = [&](const int k) {
        return simpson([&](const double s) {
          const double d = std::exp(s);
          return std::pow(d, k) * pdf(d) * d;
        }, a, b, 20000);
      };
      EXPECT_NEAR(moment(0), 1.0, 1e-10) << dist.describe();
      EXPECT_NEAR(moment(1) / dist.mean_diameter(), 1.0, 1e-10) << dist.describe();
      EXPECT_NEAR(moment(3) / dist.mean_cubed_diameter(), 1.0, 1e-10) << dist.describe();

      // The CDF is the integral of the pdf; the volume CDF that of d^3 pdf.
      for (const double u : {0.1, 0.5, 0.9})
        {
          const double d  = dist.inverse_number_cdf(u);
          const double Fn = simpson([&](const double s) {
            const double x = std::exp(s);
            return pdf(x) * x;
          }, a, std::log(d), 20000);
          EXPECT_NEAR(Fn, u, 1e-10);
          const double Fv = simpson([&](const double s) {
            const double x = std::exp(s);
            return x * x * x * pdf(x) * x;
          }, a, std::log(d), 20000) / dist.mean_cubed_diameter();
          EXPECT_NEAR(dist.volume_cdf(d), Fv, 1e-10);
        }
    }
}

TEST(LogNormal, DefaultFitOfTheReferenceSpecimen)
{
  // docs/model.md §2: median 3.35 um, sigma_ln 0.6, [1.5, 19.5] um; 1751 particles
  // at a poured density 0.665 fill a die of 58 um to ~95 um. The solid volume
  // N (pi/6) E[d^3] over pi R^2 H checks E[d^3] against that fill height.
  const auto   dist   = SizeDistribution::default_log_normal();
  const double V_s    = 1751 * hotpress::constants::pi / 6.0 * dist.mean_cubed_diameter();
  const double R      = micrometre(29.0);
  const double height = V_s / (0.665 * hotpress::constants::pi * R * R);
  EXPECT_NEAR(hotpress::units::to_micrometre(height), 95.0, 5.0);
  EXPECT_TRUE(Contains(dist.describe(), "log-normal"));
  EXPECT_TRUE(Contains(dist.describe(), "3.35"));
}

// ----------------------------------------------------------------------------
// Tables

TEST(Table, NumberTableIsPiecewiseUniform)
{
  const double a = micrometre(2.0), b = micrometre(4.0), c = micrometre(10.0);
  const auto   dist = SizeDistribution::table({{a, 0.0}, {b, 0.25}, {c, 1.0}}, Basis::number);
  EXPECT_DOUBLE_EQ(dist.number_cdf(micrometre(3.0)), 0.125);
  EXPECT_DOUBLE_EQ(dist.number_cdf(micrometre(7.0)), 0.25 + 0.75 * 0.5);
  EXPECT_DOUBLE_EQ(dist.inverse_number_cdf(0.125), micrometre(3.0));
  EXPECT_NEAR(dist.inverse_number_cdf(0.625), micrometre(7.0), 1e-18);
  EXPECT_NEAR(dist.mean_diameter(), 0.25 * 0.5 * (a + b) + 0.75 * 0.5 * (b + c), 1e-20);
  const auto cube_mean = [](const double x, const double y) {
    return (std::pow(y, 4) - std::pow(x, 4)) / (4.0 * (y - x));
  };
  EXPECT_NEAR(dist.mean_cubed_diameter() / (0.25 * cube_mean(a, b) + 0.75 * cube_mean(b, c)), 1.0, 1e-14);
  EXPECT_NEAR(dist.volume_cdf(b), 0.25 * cube_mean(a, b) / dist.mean_cubed_diameter(), 1e-14);
  EXPECT_DOUBLE_EQ(dist.number_pdf(micrometre(3.0)), 0.25 / (b - a));
}

TEST(Table, SingleVolumeBinFollowsTheInverseCubeLaw)
{
  // Uniform volume density on [a, b]: number density proportional to d^-3, so
  //   F(d) = (a^-2 - d^-2)/(a^-2 - b^-2),  E[d] = 2ab/(a+b),  E[d^3] = 2a^2 b^2/(a+b).
  const double a = micrometre(1.5), b = micrometre(19.5);
  const auto   dist = SizeDistribution::table({{a, 0.0}, {b, 1.0}}, Basis::volume);
  const auto   F    = [&](const double d) { return (1 / (a * a) - 1 / (d * d)) / (1 / (a * a) - 1 / (b * b)); };
  for (const double d_um : {1.5, 1.6, 2.0, 3.0, 5.0, 10.0, 19.0, 19.5})
    {
      const double d = micrometre(d_um);
      EXPECT_NEAR(dist.number_cdf(d), F(d), 1e-14) << d_um << " um";
      EXPECT_NEAR(dist.volume_cdf(d), (d - a) / (b - a), 1e-14) << d_um << " um";
    }
  EXPECT_NEAR(dist.mean_diameter() / (2 * a * b / (a + b)), 1.0, 1e-14);
  EXPECT_NEAR(dist.mean_cubed_diameter() / (2 * a * a * b * b / (a + b)), 1.0, 1e-14);
  for (int i = 0; i <= 100; ++i)
    {
      const double u = i / 100.0;
      const double d = dist.inverse_number_cdf(u);
      // analytic inverse: d^-2 = a^-2 - u (a^-2 - b^-2)
      EXPECT_NEAR(d, 1.0 / std::sqrt(1 / (a * a) - u * (1 / (a * a) - 1 / (b * b))), 1e-14 * b);
      EXPECT_NEAR(dist.number_cdf(d), u, 1e-14);
    }
  // Most particles are small, most volume is in big particles.
  EXPECT_GT(dist.number_cdf(micrometre(3.0)), 0.7);
}

TEST(Table, TwoBinVolumeTableConvertsExactly)
{
  // 40 % of the volume in [2, 5] um, 60 % in [5, 15] um. Bin numbers are
  // N_k = dV_k (a + b) / (2 a^2 b^2) (integral of the d^-3 density).
  const double a = micrometre(2.0), b = micrometre(5.0), c = micrometre(15.0);
  const auto   dist = SizeDistribution::table({{a, 0.0}, {b, 0.4}, {c, 1.0}}, Basis::volume);
  const double N1 = 0.4 * (a + b) / (2 * a * a * b * b), N2 = 0.6 * (b + c) / (2 * b * b * c * c);
  EXPECT_NEAR(dist.number_cdf(b), N1 / (N1 + N2), 1e-14);
  EXPECT_NEAR(dist.mean_cubed_diameter() / (1.0 / (N1 + N2)), 1.0, 1e-14);
  // The volume CDF reproduces the table at the nodes and is linear between.
  EXPECT_NEAR(dist.volume_cdf(b), 0.4, 1e-14);
  EXPECT_NEAR(dist.volume_cdf(micrometre(10.0)), 0.4 + 0.6 * 0.5, 1e-14);
  // ... and equals the integral of d^3 n(d) / E[d^3] of the number distribution.
  // (number_pdf is the right-hand value at a node: integrate bin 0 up to just below b.)
  const double b_ = std::nextafter(b, 0.0);
  const double Fv = simpson([&](const double d) { return d * d * d * dist.number_pdf(d); }, a, b_, 2000) /
                    dist.mean_cubed_diameter();
  EXPECT_NEAR(Fv, 0.4, 1e-10);
  const double mean = simpson([&](const double d) { return d * dist.number_pdf(d); }, a, b_, 2000) +
                      simpson([&](const double d) { return d * dist.number_pdf(d); }, b, c, 2000);
  EXPECT_NEAR(mean / dist.mean_diameter(), 1.0, 1e-10);
  for (int i = 1; i < 100; ++i)
    EXPECT_NEAR(dist.number_cdf(dist.inverse_number_cdf(i / 100.0)), i / 100.0, 1e-14);
}

TEST(Table, VolumeTableOfALogNormalRecoversItsNumberDistribution)
{
  // Tabulate the volume CDF of a log-normal finely, convert back: the number
  // CDF and moments approach the log-normal's (d^-3 within a bin is the exact
  // counterpart of the piecewise-linear volume CDF).
  const auto                             ln = SizeDistribution::default_log_normal();
  std::vector<std::pair<double, double>> pts;
  const int                              m = 400;
  for (int k = 0; k <= m; ++k)
    {
      const double d = ln.d_min() * std::pow(ln.d_max() / ln.d_min(), k / double(m));
      pts.emplace_back(d, ln.volume_cdf(d));
    }
  const auto tab = SizeDistribution::table(pts, Basis::volume);
  for (const double u : {0.05, 0.25, 0.5, 0.75, 0.95})
    EXPECT_NEAR(tab.number_cdf(ln.inverse_number_cdf(u)), u, 2e-4);
  EXPECT_NEAR(tab.mean_diameter() / ln.mean_diameter(), 1.0, 1e-4);
  EXPECT_NEAR(tab.mean_cubed_diameter() / ln.mean_cubed_diameter(), 1.0, 1e-4);
}

TEST(Table, TruncatesAndRenormalisesAndDropsEmptyEndBins)
{
  const double a = micrometre(1.0), b = micrometre(2.0), c = micrometre(4.0), d = micrometre(8.0),
               e = micrometre(16.0);
  const auto full = SizeDistribution::table({{b, 0.0}, {c, 0.5}, {d, 1.0}}, Basis::number);
  // The same shape given with fractions 0.2 .. 0.6 and empty bins at both ends.
  const auto part = SizeDistribution::table({{a, 0.2}, {b, 0.2}, {c, 0.4}, {d, 0.6}, {e, 0.6}}, Basis::number);
  EXPECT_DOUBLE_EQ(part.d_min(), b);
  EXPECT_DOUBLE_EQ(part.d_max(), d);
  for (const double x_um : {2.5, 4.0, 6.0})
    EXPECT_NEAR(part.number_cdf(micrometre(x_um)), full.number_cdf(micrometre(x_um)), 1e-15);
  EXPECT_NEAR(part.mean_cubed_diameter(), full.mean_cubed_diameter(), 1e-30);
  EXPECT_TRUE(Contains(part.describe(), "renormalised"));
  EXPECT_FALSE(Contains(full.describe(), "renormalised"));
  // Flat stretches inside: the inverse never lands in an empty bin.
  const auto gap = SizeDistribution::table({{a, 0.0}, {b, 0.5}, {c, 0.5}, {d, 1.0}}, Basis::number);
  EXPECT_DOUBLE_EQ(gap.inverse_number_cdf(0.5), c);
  EXPECT_LT(gap.inverse_number_cdf(0.5 - 1e-12), b);
}

TEST(Table, ReadsCsvInMicrometres)
{
  const std::string file = write_file("psd_good.csv",
                                      "# volume-based distribution, laser diffraction\n"
                                      "diameter_um,cumulative_fraction,comment\n"
                                      "2.0,0.0,a\n5.0,0.4,b\n15.0,1.0,c\n");
  const auto from_file = SizeDistribution::from_csv(file, Basis::volume);
  const auto direct    = SizeDistribution::table(
    {{micrometre(2.0), 0.0}, {micrometre(5.0), 0.4}, {micrometre(15.0), 1.0}}, Basis::volume);
  EXPECT_DOUBLE_EQ(from_file.mean_cubed_diameter(), direct.mean_cubed_diameter());
  EXPECT_DOUBLE_EQ(from_file.number_cdf(micrometre(7.0)), direct.number_cdf(micrometre(7.0)));
  EXPECT_TRUE(Contains(from_file.describe(), "psd_good.csv"));
  EXPECT_TRUE(Contains(from_file.describe(), "volume"));
}

// ----------------------------------------------------------------------------
// Sampling

TEST(Sampling, StratifiedSamplesOf1751FollowTheDistribution)
{
  for (const auto &dist :
       {SizeDistribution::default_log_normal(),
        SizeDistribution::table({{micrometre(1.5), 0.0}, {micrometre(5.0), 0.3}, {micrometre(19.5), 1.0}},
                                Basis::volume)})
    {
      Random     rng(20240611);
      const auto d = sample_diameters(dist, 1751, rng);
      ASSERT_EQ(d.size(), 1751u);
      for (const double x : d)
        {
          ASSERT_GE(x, dist.d_min());
          ASSERT_LE(x, dist.d_max());
        }
      EXPECT_LT(ks_statistic(d, dist), 0.01) << dist.describe();
      // One sample per stratum: the sorted CDF values sit in their strata.
      std::vector<double> s = d;
      std::sort(s.begin(), s.end());
      for (std::size_t k = 0; k < s.size(); ++k)
        {
          const double F = dist.number_cdf(s[k]);
          EXPECT_GE(F, k / 1751.0 - 1e-12);
          EXPECT_LE(F, (k + 1) / 1751.0 + 1e-12);
        }
      double m1 = 0.0, m3 = 0.0;
      for (const double x : d)
        {
          m1 += x / d.size();
          m3 += x * x * x / d.size();
        }
      EXPECT_NEAR(m1 / dist.mean_diameter(), 1.0, 0.005) << dist.describe();
      EXPECT_NEAR(m3 / dist.mean_cubed_diameter(), 1.0, 0.02) << dist.describe();
      // Shuffled: not in stratum order.
      EXPECT_FALSE(std::is_sorted(d.begin(), d.end()));
    }
}

TEST(Sampling, SameSeedSameSamplesDifferentSeedDifferentSamples)
{
  const auto dist = SizeDistribution::default_log_normal();
  Random     r1(77), r2(77), r3(78);
  const auto a = sample_diameters(dist, 1751, r1);
  const auto b = sample_diameters(dist, 1751, r2);
  const auto c = sample_diameters(dist, 1751, r3);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(r1.state(), r2.state());
  // A restored state continues identically (checkpoint of a generator run).
  Random     r4(77);
  const auto state = r4.state();
  const auto d     = sample_diameters(dist, 1751, r4);
  Random     r5(1);
  r5.set_state(state);
  EXPECT_EQ(sample_diameters(dist, 1751, r5), d);
  EXPECT_TRUE(sample_diameters(dist, 0, r5).empty());
}

// ----------------------------------------------------------------------------
// Validation

TEST(Validation, LogNormalParametersAreNamedInErrors)
{
  const double um = micrometre(1.0);
  EXPECT_TRUE(Contains(invalid_argument_message([&] { SizeDistribution::log_normal(25 * um, 0.6, 1.5 * um, 19.5 * um); }), "median"));
  EXPECT_TRUE(Contains(invalid_argument_message([&] { SizeDistribution::log_normal(25 * um, 0.6, 1.5 * um, 19.5 * um); }), "[1.5, 19.5] um"));
  EXPECT_TRUE(Contains(invalid_argument_message([&] { SizeDistribution::log_normal(3 * um, 0.0, 1.5 * um, 19.5 * um); }), "sigma_ln"));
  EXPECT_TRUE(Contains(invalid_argument_message([&] { SizeDistribution::log_normal(3 * um, -1.0, 1.5 * um, 19.5 * um); }), "sigma_ln = -1"));
  EXPECT_TRUE(Contains(invalid_argument_message([&] { SizeDistribution::log_normal(3 * um, 0.6, 19.5 * um, 1.5 * um); }), "d_max"));
  EXPECT_TRUE(Contains(invalid_argument_message([&] { SizeDistribution::log_normal(3 * um, 0.6, 0.0, 19.5 * um); }), "d_min"));
  EXPECT_TRUE(Contains(invalid_argument_message([&] { SizeDistribution::log_normal(NAN, 0.6, 1.5 * um, 19.5 * um); }), "median"));
}

TEST(Validation, TableErrorsNameThePointAndTheRule)
{
  const double um = micrometre(1.0);
  EXPECT_TRUE(Contains(invalid_argument_message([&] { SizeDistribution::table({{2 * um, 0.0}}, Basis::number); }), "at least two points"));
  const std::string decreasing = invalid_argument_message(
    [&] { SizeDistribution::table({{2 * um, 0.0}, {5 * um, 0.6}, {8 * um, 0.5}, {9 * um, 1.0}}, Basis::number); });
  EXPECT_TRUE(Contains(decreasing, "point 3"));
  EXPECT_TRUE(Contains(decreasing, "non-decreasing"));
  EXPECT_TRUE(Contains(decreasing, "cumulative fraction 0.5"));
  const std::string unsorted = invalid_argument_message(
    [&] { SizeDistribution::table({{2 * um, 0.0}, {5 * um, 0.5}, {5 * um, 1.0}}, Basis::volume); });
  EXPECT_TRUE(Contains(unsorted, "point 3"));
  EXPECT_TRUE(Contains(unsorted, "strictly increasing"));
  EXPECT_TRUE(Contains(unsorted, "by volume"));
  EXPECT_TRUE(Contains(invalid_argument_message(
                [&] { SizeDistribution::table({{2 * um, 0.0}, {5 * um, 50.0}, {9 * um, 100.0}}, Basis::number); }), "not percent"));
  EXPECT_TRUE(Contains(invalid_argument_message([&] { SizeDistribution::table({{0.0, 0.0}, {5 * um, 1.0}}, Basis::volume); }), "diameter"));
  EXPECT_TRUE(Contains(invalid_argument_message(
                [&] { SizeDistribution::table({{2 * um, 0.3}, {5 * um, 0.3}}, Basis::number); }), "holds no particles"));
}

TEST(Validation, CsvErrorsNameTheFileAndRow)
{
  const std::string bad = write_file("psd_bad.csv", "diameter_um,cumulative_fraction\n2,0\n5,0.7\n4,1\n");
  const std::string msg = invalid_argument_message([&] { SizeDistribution::from_csv(bad, Basis::number); });
  EXPECT_TRUE(Contains(msg, "psd_bad.csv"));
  EXPECT_TRUE(Contains(msg, "data row 3"));
  EXPECT_TRUE(Contains(msg, "strictly increasing"));

  const std::string no_col = write_file("psd_nocol.csv", "d_um,F\n2,0\n5,1\n");
  try
    {
      SizeDistribution::from_csv(no_col, Basis::number);
      ADD_FAILURE() << "no exception";
    }
  catch (const std::runtime_error &e)
    {
      EXPECT_TRUE(Contains(std::string(e.what()), "psd_nocol.csv"));
      EXPECT_TRUE(Contains(std::string(e.what()), "diameter_um"));
    }

  const std::string not_number = write_file("psd_nan.csv", "diameter_um,cumulative_fraction\n2,0\nfive,1\n");
  try
    {
      SizeDistribution::from_csv(not_number, Basis::number);
      ADD_FAILURE() << "no exception";
    }
  catch (const std::runtime_error &e)
    {
      EXPECT_TRUE(Contains(std::string(e.what()), "psd_nan.csv"));
      EXPECT_TRUE(Contains(std::string(e.what()), "data row 2"));
    }

  EXPECT_THROW(SizeDistribution::from_csv("/nonexistent/psd.csv", Basis::number), std::runtime_error);
}
