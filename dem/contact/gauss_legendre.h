#pragma once
// Gauss-Legendre quadrature for the geometry of overlaps (the core region's
// spheres and lenses, docs/model.md section 8.6; the triple overlaps, 4.8).

#include <array>
#include <cmath>

namespace hotpress::dem
{
  /// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n).
  template <int N>
  struct GaussLegendre
  {
    std::array<double, N> x{}, w{};
    GaussLegendre()
    {
      for (int k = 0; k < N; ++k)
        {
          double t = std::cos(M_PI * (k + 0.75) / (N + 0.5));
          double dp = 0.0;
          for (int it = 0; it < 100; ++it)
            {
              double p0 = 1.0, p1 = t;
              for (int n = 2; n <= N; ++n)
                {
                  const double p2 = ((2 * n - 1) * t * p1 - (n - 1) * p0) / n;
                  p0 = p1, p1 = p2;
                }
              dp = N * (t * p1 - p0) / (t * t - 1.0);
              const double dt = p1 / dp;
              t -= dt;
              if (std::fabs(dt) < 1e-16)
                break;
            }
          x[k] = t;
          w[k] = 2.0 / ((1.0 - t * t) * dp * dp);
        }
    }
  };

  /// The N-point rule once per N.
  template <int N>
  const GaussLegendre<N> &gauss_legendre()
  {
    static const GaussLegendre<N> g;
    return g;
  }

  /// Integral over [a, b] of f by N-point Gauss-Legendre after the
  /// substitution t = a + (b - a)(1 - cos th)/2, th in [0, pi], which turns
  /// an |t - t*|^{3/2} behaviour at an end (a tangency) into th^4 (smooth).
  template <int N, class F>
  double integrate_cosine(const double a, const double b, const F &f)
  {
    // the nodes' angles, their cosines and sines, once
    struct Nodes
    {
      std::array<double, N> w{}, c{}, s{};
      Nodes()
      {
        const auto &g = gauss_legendre<N>();
        for (int k = 0; k < N; ++k)
          {
            const double th = 0.5 * M_PI * (1.0 + g.x[k]);
            w[k] = g.w[k], c[k] = std::cos(th), s[k] = std::sin(th);
          }
      }
    };
    static const Nodes q;
    double             s = 0.0;
    for (int k = 0; k < N; ++k)
      {
        const double t = a + 0.5 * (b - a) * (1.0 - q.c[k]);
        s += q.w[k] * f(t) * q.s[k];
      }
    return s * 0.25 * M_PI * (b - a);
  }
} // namespace hotpress::dem
