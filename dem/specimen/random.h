#pragma once
// Deterministic, platform-independent random numbers for specimen generation
// and anything else that must be reproducible from a seed.
//
// Why not <random>: the engines are specified, but the distributions
// (std::uniform_real_distribution, std::normal_distribution, ...) are
// implementation-defined, so the same seed gives different specimens with
// libstdc++, libc++ and MSVC. Everything here is written out:
//
//   - engine: xoshiro256** 1.0 (Blackman & Vigna, "Scrambled linear
//     pseudorandom number generators", ACM TOMS 47(4), 2021; reference code
//     https://prng.di.unimi.it/xoshiro256starstar.c), 256 bits of state;
//   - seeding: the 4 state words are 4 successive outputs of splitmix64
//     (Steele, Lea & Flood 2014) started at the 64-bit seed, as recommended by
//     the xoshiro authors (never an all-zero state);
//   - uniform(): the top 53 bits of next() times 2^-53, exactly representable;
//   - uniform_index(n): unbiased integer in [0, n) by rejection (no modulo bias);
//   - normal(): inverse-CDF transform of one uniform in (0, 1), so that one
//     normal costs exactly one next() and there is no cached second variate:
//     state() is the complete state and a checkpoint round-trips exactly.
//
// The integer and uniform streams are bit-identical on every platform. The
// normal stream goes through std::log and std::erfc (in the quantile below);
// those are not required by the C++ standard to be correctly rounded, so a
// different libm may differ in the last bit or so of a normal variate, never
// in the integer stream or the state sequence.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace hotpress::dem
{
  /// Standard normal cumulative distribution Phi(x) = P(Z <= x), through
  /// erfc so that the lower tail keeps its relative accuracy:
  /// Phi(x) = erfc(-x/sqrt 2)/2.
  inline double standard_normal_cdf(const double x)
  {
    constexpr double inv_sqrt2 = 0.70710678118654752440; // 1/sqrt(2)
    return 0.5 * std::erfc(-x * inv_sqrt2);
  }

  /// Upper tail Q(x) = 1 - Phi(x) = erfc(x/sqrt 2)/2, accurate for large x.
  inline double standard_normal_upper_tail(const double x)
  {
    return standard_normal_cdf(-x);
  }

  /// Inverse of the standard normal CDF, x = Phi^-1(p), for p in [0, 1]
  /// (p = 0 gives -inf, p = 1 gives +inf, anything else outside [0, 1] NaN).
  ///
  /// Method: P. J. Acklam's rational approximation (2003; relative error
  /// below 1.15e-9 over the whole range), followed by one Halley step on
  /// Phi(x) - p evaluated with std::erfc (the refinement Acklam proposes),
  /// which brings the error to the level of the erfc evaluation, ~1e-15
  /// relative. The upper half p > 0.5 is mapped to the lower half by the
  /// symmetry Phi^-1(p) = -Phi^-1(1 - p), where 1 - p is exact (Sterbenz), so
  /// the Halley step always works on a lower-tail probability without
  /// cancellation.
  inline double inverse_standard_normal_cdf(const double p)
  {
    if (!(p >= 0.0 && p <= 1.0))
      return std::numeric_limits<double>::quiet_NaN();
    if (p == 0.0)
      return -std::numeric_limits<double>::infinity();
    if (p == 1.0)
      return std::numeric_limits<double>::infinity();
    if (p > 0.5)
      return -inverse_standard_normal_cdf(1.0 - p);

    // Acklam's coefficients: central region (a/b), tails (c/d).
    constexpr double a[6] = {-3.969683028665376e+01, 2.209460984245205e+02,
                             -2.759285104469687e+02, 1.383577518672690e+02,
                             -3.066479806614716e+01, 2.506628277459239e+00};
    constexpr double b[5] = {-5.447609879822406e+01, 1.615858368580409e+02,
                             -1.556989798598866e+02, 6.680131188771972e+01,
                             -1.328068155288572e+01};
    constexpr double c[6] = {-7.784894002430293e-03, -3.223964580411365e-01,
                             -2.400758277161838e+00, -2.549732539343734e+00,
                             4.374664141464968e+00,  2.938163982698783e+00};
    constexpr double d[4] = {7.784695709041462e-03, 3.224671290700398e-01,
                             2.445134137142996e+00, 3.754408661907416e+00};
    constexpr double p_low = 0.02425; // boundary between tail and central fits

    double x;
    if (p < p_low)
      {
        const double q = std::sqrt(-2.0 * std::log(p));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
      }
    else
      {
        const double q = p - 0.5;
        const double r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
      }

    // One Halley step on g(x) = Phi(x) - p, g' = phi(x), g''/g' = -x:
    //   u = g/g' = (Phi(x) - p) sqrt(2 pi) exp(x^2/2),  x <- x - u/(1 + x u/2).
    constexpr double sqrt_2pi = 2.50662827463100050242; // sqrt(2 pi)
    const double     e        = standard_normal_cdf(x) - p;
    const double     u        = e * sqrt_2pi * std::exp(0.5 * x * x);
    if (std::isfinite(u)) // exp overflows only for p below ~1e-308 (subnormal)
      x = x - u / (1.0 + 0.5 * x * u);
    return x;
  }

  /// xoshiro256** seeded through splitmix64 (see the file comment).
  class Random
  {
  public:
    using State = std::array<std::uint64_t, 4>;

    explicit Random(const std::uint64_t seed = 0) { reseed(seed); }

    /// Restarts the stream from @p seed (the state a new Random(seed) has).
    void reseed(std::uint64_t seed)
    {
      for (auto &word : s_)
        word = splitmix64(seed);
    }

    /// The next 64 random bits (xoshiro256** 1.0).
    std::uint64_t next()
    {
      const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
      const std::uint64_t t      = s_[1] << 17;
      s_[2] ^= s_[0];
      s_[3] ^= s_[1];
      s_[1] ^= s_[2];
      s_[0] ^= s_[3];
      s_[2] ^= t;
      s_[3] = rotl(s_[3], 45);
      return result;
    }

    /// Uniform in [0, 1): the top 53 bits of next() times 2^-53 (every value
    /// is a multiple of 2^-53; 1 is never returned).
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

    /// Uniform in [a, b) (for a < b; a + (b - a) U).
    double uniform(const double a, const double b) { return a + (b - a) * uniform(); }

    /// Uniform in the open interval (0, 1): (k + 1/2) 2^-53, k the top 53 bits.
    double uniform_open()
    {
      return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53;
    }

    /// Unbiased integer in [0, n) for n >= 1 (n = 0 returns 0). Rejection of the
    /// 2^64 mod n lowest raw values, so each result has probability exactly 1/n.
    std::uint64_t uniform_index(const std::uint64_t n)
    {
      if (n <= 1)
        return 0;
      const std::uint64_t threshold = (0 - n) % n; // = 2^64 mod n
      for (;;)
        {
          const std::uint64_t r = next();
          if (r >= threshold)
            return r % n;
        }
    }

    /// Standard normal variate N(0, 1): Phi^-1 of one uniform in (0, 1).
    double normal() { return inverse_standard_normal_cdf(uniform_open()); }

    /// Normal variate with mean @p mean and standard deviation @p sd.
    double normal(const double mean, const double sd) { return mean + sd * normal(); }

    /// The complete generator state, for checkpoints.
    State state() const { return s_; }

    /// Restores a state from state(). An all-zero state is a fixed point of
    /// xoshiro and is never produced by seeding; it is replaced by the state of
    /// seed 0 rather than accepted.
    void set_state(const State &s)
    {
      if (s[0] == 0 && s[1] == 0 && s[2] == 0 && s[3] == 0)
        reseed(0);
      else
        s_ = s;
    }

  private:
    static constexpr std::uint64_t rotl(const std::uint64_t x, const int k)
    {
      return (x << k) | (x >> (64 - k));
    }

    /// splitmix64: advances @p x by the golden-ratio increment and returns its
    /// mixed value (Steele, Lea & Flood, OOPSLA 2014; Vigna's reference code).
    static std::uint64_t splitmix64(std::uint64_t &x)
    {
      std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
      z               = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z               = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      return z ^ (z >> 31);
    }

    State s_{};
  };
} // namespace hotpress::dem
