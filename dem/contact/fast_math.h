#pragma once
// Elementary functions for the force loop where the C library is too slow or
// cannot be vectorised. Each is exact to a few ulp, tested against the
// library function (tests/dem/contact/test_fast_math.cc), and written
// without branches or library calls, so that the contact kernel
// (dem/engine/pair_kernel.cc) and the triple kernel
// (dem/engine/triple_kernel.cc) run them on whole vector registers.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

/// For the laws' per-contact updates: always inlined into the loops that
/// call them, so that the contact kernel's loop stays one vectorisable body
/// (GCC's size heuristics otherwise keep the Maxwell update out of line).
#define HOTPRESS_LANE inline __attribute__((always_inline))

namespace hotpress::dem
{
  /// Cube root of x >= 0 (0 for x <= 0 or NaN), without a division. glibc's
  /// cbrt goes through frexp/scalbn and was a third of the run time of the
  /// sintering stage (the inverse of the Hertz spring,
  /// MaxwellSintering::spring_overlap). The inverse cube root y = x^(-1/3)
  /// starts from the exponent bits, K - bits/3 (K = 0x553ef1a9fbe76c00:
  /// 3.4 % error at most; bits/3 is taken as a double product, which
  /// changes only bits of the guess that the first step discards), then four
  /// Newton steps y <- y (4/3 - (x/3) y^3) (quadratic: 3.4e-2 -> 3.5e-3 ->
  /// 3.7e-5 -> 4e-9 -> 1e-16), and cbrt(x) = x y^2: relative error <= 2e-15
  /// over 1e-300..1e300.
  HOTPRESS_LANE double cbrt_fast(const double x)
  {
    std::int64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    bits = std::int64_t(0x553ef1a9fbe76c00) - static_cast<std::int64_t>(static_cast<double>(bits) * (1.0 / 3.0));
    double y;
    std::memcpy(&y, &bits, sizeof y);
    const double x3 = x * (1.0 / 3.0);
    // (written out: a loop here would keep the contact kernel's loop from vectorising)
    y *= 4.0 / 3.0 - x3 * (y * y * y);
    y *= 4.0 / 3.0 - x3 * (y * y * y);
    y *= 4.0 / 3.0 - x3 * (y * y * y);
    y *= 4.0 / 3.0 - x3 * (y * y * y);
    return x > 0.0 ? x * y * y : 0.0;
  }

  /// 1 - exp(-h) for h >= 0 (+inf: 1), without cancellation for small h
  /// (the fraction of a Maxwell element's force that relaxes over a step,
  /// -expm1(-h), MaxwellSintering::flowed). -h = n ln2 + r with
  /// |r| <= ln2/2 (n by the 1.5 2^52 shift, ln2 in two parts), expm1(r) by
  /// its Taylor series to r^13 (truncation <= 2e-17 relative), then
  /// 1 - 2^n (1 + expm1(r)) = (1 - 2^n) - 2^n expm1(r), exact for n = 0.
  /// Relative error <= 4e-16 against expm1 over 1e-300..700 (the test).
  HOTPRESS_LANE double one_minus_exp_neg(const double h)
  {
    const double x     = -std::min(h, 708.0); // 1 - e^-708 is 1 in double; 2^n stays normal
    const double shift = 6755399441055744.0;   // 1.5 2^52: rounds to an integer
    const double n     = (x * 1.4426950408889634 + shift) - shift;
    const double r     = (x - n * 6.93147180369123816490e-01) - n * 1.90821492927058770002e-10;
    double       p     = 1.0 / 6227020800.0; // 1/13!
    p                  = p * r + 1.0 / 479001600.0;
    p                  = p * r + 1.0 / 39916800.0;
    p                  = p * r + 1.0 / 3628800.0;
    p                  = p * r + 1.0 / 362880.0;
    p                  = p * r + 1.0 / 40320.0;
    p                  = p * r + 1.0 / 5040.0;
    p                  = p * r + 1.0 / 720.0;
    p                  = p * r + 1.0 / 120.0;
    p                  = p * r + 1.0 / 24.0;
    p                  = p * r + 1.0 / 6.0;
    p                  = p * r + 0.5;
    const double em    = r + (r * r) * p; // expm1(r)
    const std::int64_t e = (static_cast<std::int64_t>(n) + 1023) << 52;
    double             two_n;
    std::memcpy(&two_n, &e, sizeof two_n);
    return (1.0 - two_n) - two_n * em;
  }

  /// arcsin z for |z| <= 1/2: z + z^3 g(z^2), g the Chebyshev interpolant of
  /// degree 11 on [0, 1/4] of (arcsin z - z)/z^3 (coefficients from its
  /// Taylor series in 50-digit arithmetic; the next Chebyshev coefficient is
  /// 2e-16 of g, below a rounding of arcsin).
  HOTPRESS_LANE double arcsin_half(const double z)
  {
    const double u = z * z;
    const double g =
      ((((((((((0.028285381520428275 * u - 0.010908304349000406) * u + 0.016129764409156828) * u +
              0.0077714397645414456) * u + 0.011882032645784928) * u + 0.013928781847841392) * u +
           0.017355334434132383) * u + 0.022372043664706378) * u + 0.030381947490254527) * u +
        0.04464285710146497) * u + 0.07500000000021978) * u + 0.16666666666666646;
    return z + z * u * g;
  }

  /// arccos x on [-1, 1], within one rounding of pi (4.4e-16 rad, tested
  /// against the library's): pi/2 - arcsin x for |x| <= 1/2, 2 arcsin
  /// sqrt((1 - |x|)/2) beyond (reflected for x < 0), without branches: 11
  /// against 15 ns a call for the library's on this machine, and it runs on
  /// vector lanes (the triple kernel, dem/engine/triple_kernel.cc). The
  /// triple overlaps' closed form (triple_faces, triple_overlap.h) subtracts
  /// terms of the order of r^3 to leave a small volume: with an approximate
  /// arccos (Abramowitz-Stegun 4.4.46, 2.2e-8 rad) its error reached
  /// 8e-7 r^3.
  HOTPRESS_LANE double arccos(const double x)
  {
    const double a   = std::fabs(x);
    const bool   far = a > 0.5;
    const double r   = arcsin_half(far ? std::sqrt(0.5 * (1.0 - a)) : a);
    const double y   = far ? 2.0 * r : 0.5 * M_PI - r;
    return x < 0.0 ? M_PI - y : y;
  }
} // namespace hotpress::dem
