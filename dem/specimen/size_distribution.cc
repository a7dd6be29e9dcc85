#include "dem/specimen/size_distribution.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "common/csv.h"
#include "common/units.h"

namespace hotpress::dem
{
  namespace
  {
    /// A length in micrometres with @p digits significant digits, for messages.
    std::string um(const double d_m, const int digits = 6)
    {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*g um", digits, units::to_micrometre(d_m));
      return buf;
    }

    std::string num(const double v, const int digits = 6)
    {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*g", digits, v);
      return buf;
    }

    std::string basis_name(const SizeDistribution::Basis b)
    {
      return b == SizeDistribution::Basis::number ? "number" : "volume";
    }
  } // namespace

  // ---------------------------------------------------------------------------
  // Log-normal

  double SizeDistribution::normal_mass(const double z1, const double z2)
  {
    // Phi(z2) - Phi(z1), each tail on its small side: for z > 0 the lower CDF
    // is close to 1 and loses digits, so use the upper tail Q there.
    if (z2 <= 0.0)
      return standard_normal_cdf(z2) - standard_normal_cdf(z1);
    if (z1 >= 0.0)
      return standard_normal_upper_tail(z1) - standard_normal_upper_tail(z2);
    return 1.0 - standard_normal_cdf(z1) - standard_normal_upper_tail(z2);
  }

  SizeDistribution SizeDistribution::log_normal(const double median_m, const double sigma_ln,
                                                const double d_min_m, const double d_max_m)
  {
    const std::string what = "log-normal size distribution: ";
    if (!std::isfinite(d_min_m) || !(d_min_m > 0.0))
      throw std::invalid_argument(what + "d_min = " + um(d_min_m) +
                                  " must be a finite diameter > 0");
    if (!std::isfinite(d_max_m) || !(d_max_m > d_min_m))
      throw std::invalid_argument(what + "d_max = " + um(d_max_m) + " must be greater than d_min = " +
                                  um(d_min_m) + " (the truncation range is [d_min, d_max])");
    if (!std::isfinite(sigma_ln) || !(sigma_ln > 0.0))
      throw std::invalid_argument(what + "sigma_ln = " + num(sigma_ln) +
                                  " must be > 0 (the standard deviation of ln d)");
    if (!std::isfinite(median_m) || median_m < d_min_m || median_m > d_max_m)
      throw std::invalid_argument(what + "median = " + um(median_m) +
                                  " must lie in [d_min, d_max] = [" + num(units::to_micrometre(d_min_m)) +
                                  ", " + num(units::to_micrometre(d_max_m)) + "] um");

    SizeDistribution s;
    s.kind_   = Kind::log_normal;
    s.basis_  = Basis::number;
    s.median_ = median_m;
    s.sigma_  = sigma_ln;
    s.d_min_  = d_min_m;
    s.d_max_  = d_max_m;
    s.z_min_  = std::log(d_min_m / median_m) / sigma_ln;
    s.z_max_  = std::log(d_max_m / median_m) / sigma_ln;
    s.mass_   = normal_mass(s.z_min_, s.z_max_);
    if (!(s.mass_ > 0.0))
      throw std::invalid_argument(what + "the range [d_min, d_max] holds no probability " +
                                  "(sigma_ln too small for the range?)");

    // Moments of the truncated log-normal: with d = median e^{sigma z},
    //   E[d^k] = median^k e^{k^2 sigma^2/2} [Phi(z_max - k sigma) - Phi(z_min - k sigma)] / mass
    // (complete the square in the Gaussian integral of e^{k sigma z}).
    const auto moment = [&s](const int k) {
      const double ks = k * s.sigma_;
      return std::pow(s.median_, k) * std::exp(0.5 * ks * ks) *
             normal_mass(s.z_min_ - ks, s.z_max_ - ks) / s.mass_;
    };
    s.mean_d_  = moment(1);
    s.mean_d3_ = moment(3);
    return s;
  }

  SizeDistribution SizeDistribution::default_log_normal()
  {
    // docs/model.md §2: the fit that reproduces the reference small specimen.
    return log_normal(units::micrometre(3.35), 0.6, units::micrometre(1.5),
                      units::micrometre(19.5));
  }

  // ---------------------------------------------------------------------------
  // Tables

  SizeDistribution SizeDistribution::make_table(std::vector<std::pair<double, double>> points,
                                                const Basis basis, const std::string &source,
                                                const std::vector<std::string> &labels)
  {
    const std::string what = (source.empty() ? std::string("size-distribution table")
                                             : source + ", size-distribution table") +
                             " by " + basis_name(basis) + ": ";
    if (points.size() < 2)
      throw std::invalid_argument(what + "a size-distribution table needs at least two points "
                                         "(d_min with its cumulative fraction and d_max), got " +
                                  std::to_string(points.size()));
    for (std::size_t k = 0; k < points.size(); ++k)
      {
        const double d = points[k].first;
        const double F = points[k].second;
        const std::string at = labels[k] + ": ";
        if (!std::isfinite(d) || !(d > 0.0))
          throw std::invalid_argument(what + at + "diameter " + um(d) + " must be finite and > 0");
        if (k > 0 && !(d > points[k - 1].first))
          throw std::invalid_argument(what + at + "diameter " + um(d) +
                                      " is not greater than the previous point's " +
                                      um(points[k - 1].first) + " (diameters must be strictly increasing)");
        if (!std::isfinite(F) || F < 0.0 || F > 1.0)
          throw std::invalid_argument(what + at + "cumulative fraction " + num(F) +
                                      " is outside [0, 1] (give fractions passing, not percent)");
        if (k > 0 && F < points[k - 1].second)
          throw std::invalid_argument(what + at + "cumulative fraction " + num(F) +
                                      " is below the previous point's " + num(points[k - 1].second) +
                                      " (a cumulative distribution must be non-decreasing)");
      }
    const double F_first = points.front().second;
    const double F_last  = points.back().second;
    if (!(F_last > F_first))
      throw std::invalid_argument(what + "the cumulative fraction does not grow (it is " + num(F_first) +
                                  " at both ends): the table holds no particles");

    SizeDistribution s;
    s.kind_          = Kind::table;
    s.basis_         = basis;
    s.source_        = source;
    s.renormalised_  = (F_first != 0.0 || F_last != 1.0);
    s.kept_fraction_ = F_last - F_first;

    // Truncate to the table's range and renormalise; then drop empty end bins.
    std::vector<double> d, G; // G: the given basis' CDF, normalised
    for (const auto &p : points)
      {
        d.push_back(p.first);
        G.push_back((p.second - F_first) / (F_last - F_first));
      }
    G.front() = 0.0;
    G.back()  = 1.0;
    std::size_t first = 0, last = d.size() - 1;
    while (first + 1 < last && G[first + 1] == 0.0)
      ++first;
    while (last > first + 1 && G[last - 1] == 1.0)
      --last;
    s.d_.assign(d.begin() + first, d.begin() + last + 1);
    G.assign(G.begin() + first, G.begin() + last + 1);
    s.d_min_ = s.d_.front();
    s.d_max_ = s.d_.back();
    const std::size_t m = s.d_.size() - 1; // number of bins

    s.F_.assign(m + 1, 0.0);
    s.V_.assign(m + 1, 0.0);
    if (basis == Basis::number)
      {
        // Uniform number density dF/dd = dF_k/dd_k in bin k.
        s.F_ = G;
        double E1 = 0.0, E3 = 0.0;
        for (std::size_t k = 0; k < m; ++k)
          {
            const double a = s.d_[k], b = s.d_[k + 1], dF = G[k + 1] - G[k];
            E1 += dF * 0.5 * (a + b);
            // (1/(b-a)) int_a^b x^3 dx = (b^4 - a^4)/(4(b-a)) = (a+b)(a^2+b^2)/4
            E3 += dF * 0.25 * (a + b) * (a * a + b * b);
          }
        s.mean_d_  = E1;
        s.mean_d3_ = E3;
        // Volume CDF at the nodes: cumulative share of the E[d^3] integral.
        for (std::size_t k = 0; k < m; ++k)
          {
            const double a = s.d_[k], b = s.d_[k + 1], dF = G[k + 1] - G[k];
            s.V_[k + 1] = s.V_[k] + dF * 0.25 * (a + b) * (a * a + b * b) / E3;
          }
        s.V_.back() = 1.0;
      }
    else
      {
        // Uniform volume density v_k = dV_k/dd_k in bin k; the number density
        // is proportional to v_k d^-3. Unnormalised number in bin k:
        //   N_k = v_k int_a^b x^-3 dx = v_k (a^-2 - b^-2)/2 = dV_k (a + b)/(2 a^2 b^2).
        s.V_ = G;
        std::vector<double> N(m, 0.0);
        double              N_total = 0.0;
        for (std::size_t k = 0; k < m; ++k)
          {
            const double a = s.d_[k], b = s.d_[k + 1];
            N[k] = (G[k + 1] - G[k]) * (a + b) / (2.0 * a * a * b * b);
            N_total += N[k];
          }
        s.c_.assign(m, 0.0);
        double E1 = 0.0;
        for (std::size_t k = 0; k < m; ++k)
          {
            const double a = s.d_[k], b = s.d_[k + 1];
            s.F_[k + 1] = s.F_[k] + N[k] / N_total;
            s.c_[k]     = (G[k + 1] - G[k]) / (b - a) / N_total; // number density = c_k d^-3
            // int_a^b x c_k x^-3 dx = c_k (1/a - 1/b) = (dV_k/N_total)/(a b)
            E1 += (G[k + 1] - G[k]) / N_total / (a * b);
          }
        s.F_.back() = 1.0;
        s.mean_d_   = E1;
        // int d^3 n(d) dd = sum_k c_k (b - a) = sum_k dV_k / N_total = 1/N_total
        s.mean_d3_ = 1.0 / N_total;
      }
    return s;
  }

  SizeDistribution SizeDistribution::table(std::vector<std::pair<double, double>> points,
                                           const Basis basis)
  {
    std::vector<std::string> labels;
    for (std::size_t k = 0; k < points.size(); ++k)
      labels.push_back("point " + std::to_string(k + 1));
    return make_table(std::move(points), basis, "", labels);
  }

  SizeDistribution SizeDistribution::from_csv(const std::string &file, const Basis basis)
  {
    const CsvTable      csv = read_csv(file);
    const auto          d   = csv.numeric_column("diameter_um");
    const auto          F   = csv.numeric_column("cumulative_fraction");
    std::vector<std::pair<double, double>> points;
    std::vector<std::string>               labels;
    for (std::size_t k = 0; k < d.size(); ++k)
      {
        points.emplace_back(units::micrometre(d[k]), F[k]);
        labels.push_back("data row " + std::to_string(k + 1));
      }
    return make_table(std::move(points), basis, file, labels);
  }

  // ---------------------------------------------------------------------------
  // Evaluation

  std::size_t SizeDistribution::bin_of(const double d) const
  {
    // First node > d, minus one; the last bin is closed at d_max.
    const auto it = std::upper_bound(d_.begin(), d_.end(), d);
    std::size_t k = static_cast<std::size_t>(it - d_.begin());
    k             = (k == 0) ? 0 : k - 1;
    return std::min(k, d_.size() - 2);
  }

  double SizeDistribution::number_cdf(const double d) const
  {
    if (!(d > d_min_))
      return 0.0;
    if (d >= d_max_)
      return 1.0;
    if (kind_ == Kind::log_normal)
      return normal_mass(z_min_, std::log(d / median_) / sigma_) / mass_;

    const std::size_t k = bin_of(d);
    const double      a = d_[k], b = d_[k + 1];
    if (basis_ == Basis::number)
      return F_[k] + (F_[k + 1] - F_[k]) * (d - a) / (b - a);
    // Volume table: F(d) = F_k + c_k (a^-2 - d^-2)/2.
    return F_[k] + 0.5 * c_[k] * (1.0 / (a * a) - 1.0 / (d * d));
  }

  double SizeDistribution::number_pdf(const double d) const
  {
    if (d < d_min_ || d > d_max_)
      return 0.0;
    if (kind_ == Kind::log_normal)
      {
        // d ln d = dd/d: density of ln d is phi(z)/sigma.
        constexpr double inv_sqrt_2pi = 0.39894228040143267794; // 1/sqrt(2 pi)
        const double     z            = std::log(d / median_) / sigma_;
        return inv_sqrt_2pi * std::exp(-0.5 * z * z) / (sigma_ * d * mass_);
      }
    const std::size_t k = bin_of(d);
    if (basis_ == Basis::number)
      return (F_[k + 1] - F_[k]) / (d_[k + 1] - d_[k]);
    return c_[k] / (d * d * d);
  }

  double SizeDistribution::volume_cdf(const double d) const
  {
    if (!(d > d_min_))
      return 0.0;
    if (d >= d_max_)
      return 1.0;
    if (kind_ == Kind::log_normal)
      {
        // d^3 times the log-normal density is a log-normal shifted by 3 sigma in z.
        const double s3 = 3.0 * sigma_;
        const double z  = std::log(d / median_) / sigma_;
        return normal_mass(z_min_ - s3, z - s3) / normal_mass(z_min_ - s3, z_max_ - s3);
      }
    const std::size_t k = bin_of(d);
    const double      a = d_[k], b = d_[k + 1];
    if (basis_ == Basis::volume)
      return V_[k] + (V_[k + 1] - V_[k]) * (d - a) / (b - a);
    // Number table: uniform number density n_k, volume share n_k (d^4 - a^4)/(4 E[d^3]).
    const double n_k = (F_[k + 1] - F_[k]) / (b - a);
    return V_[k] + n_k * 0.25 * (d - a) * (d + a) * (d * d + a * a) / mean_d3_;
  }

  double SizeDistribution::inverse_number_cdf(double u) const
  {
    if (!(u > 0.0))
      return d_min_; // also for NaN: the bottom of the range
    if (u >= 1.0)
      return d_max_;

    if (kind_ == Kind::log_normal)
      {
        // Find z with normal_mass(z_min, z) = u * mass. Work in the tail that is
        // small at the answer: Phi(z) = Phi(z_min) + u mass for the lower half,
        // Q(z) = Q(z_max) + (1 - u) mass for the upper half.
        double z;
        if (z_min_ >= 0.0)
          z = -inverse_standard_normal_cdf(standard_normal_upper_tail(z_min_) - u * mass_);
        else
          {
            const double P = standard_normal_cdf(z_min_) + u * mass_;
            if (P <= 0.5)
              z = inverse_standard_normal_cdf(P);
            else
              z = -inverse_standard_normal_cdf(standard_normal_upper_tail(z_max_) + (1.0 - u) * mass_);
          }
        z = std::clamp(z, z_min_, z_max_);
        return std::clamp(median_ * std::exp(sigma_ * z), d_min_, d_max_);
      }

    // Table: bin k with F_k <= u < F_{k+1} (so F_{k+1} > F_k: never an empty bin).
    const auto  it = std::upper_bound(F_.begin(), F_.end(), u);
    std::size_t k  = static_cast<std::size_t>(it - F_.begin());
    k              = (k == 0) ? 0 : k - 1;
    k              = std::min(k, d_.size() - 2);
    const double a = d_[k], b = d_[k + 1];
    const double t = std::clamp((u - F_[k]) / (F_[k + 1] - F_[k]), 0.0, 1.0);
    if (basis_ == Basis::number)
      return a + t * (b - a);
    // Volume table: F is linear in d^-2 within the bin, so d^-2 interpolates linearly in t.
    const double inv_d2 = (1.0 - t) / (a * a) + t / (b * b);
    return std::clamp(1.0 / std::sqrt(inv_d2), a, b);
  }

  std::string SizeDistribution::describe() const
  {
    std::ostringstream out;
    const auto         um3 = [](const double d) { return num(units::to_micrometre(d), 3); };
    if (kind_ == Kind::log_normal)
      out << "log-normal by number: median " << um3(median_) << " um, sigma_ln " << num(sigma_, 3)
          << ", truncated to [" << um3(d_min_) << ", " << um3(d_max_) << "] um (keeps "
          << num(100.0 * mass_, 3) << " % of the untruncated number)";
    else
      {
        out << "table by " << basis_name(basis_);
        if (!source_.empty())
          out << " from " << source_;
        out << ": " << d_.size() << " points on [" << um3(d_min_) << ", " << um3(d_max_) << "] um";
        if (renormalised_)
          out << " (truncated to the table's range and renormalised: the given fractions spanned "
              << num(kept_fraction_, 3) << ")";
      }
    out << "; number mean " << um3(mean_d_) << " um, E[d^3]^(1/3) "
        << um3(std::cbrt(mean_d3_)) << " um";
    return out.str();
  }

  // ---------------------------------------------------------------------------
  // Sampling

  std::vector<double> sample_diameters(const SizeDistribution &distribution, const std::size_t n,
                                       Random &rng)
  {
    std::vector<double> d(n);
    const double        inv_n = 1.0 / static_cast<double>(n);
    for (std::size_t k = 0; k < n; ++k)
      {
        // Stratum k of n: u_k = (k + U_k)/n, U_k in [0, 1).
        const double u = (static_cast<double>(k) + rng.uniform()) * inv_n;
        d[k]           = distribution.inverse_number_cdf(u);
      }
    // Fisher-Yates (Durstenfeld): for i = n-1..1 swap d[i] with d[j], j uniform in [0, i].
    for (std::size_t i = n; i-- > 1;)
      {
        const std::size_t j = static_cast<std::size_t>(rng.uniform_index(i + 1));
        std::swap(d[i], d[j]);
      }
    return d;
  }
} // namespace hotpress::dem
