#pragma once
// Particle size distributions of the specimen (docs/model.md §2).
//
// A SizeDistribution is the NUMBER distribution of particle diameters d
// (SI metres) on a finite range [d_min, d_max]: number_cdf(d) is the fraction
// of particles with diameter <= d. Two kinds:
//
//   - log_normal: ln d normal with median d_50 and standard deviation
//     sigma_ln, truncated to [d_min, d_max] and renormalised. The project's
//     default fit of the reference powder: d_50 = 3.35 um, sigma_ln = 0.6 on
//     [1.5, 19.5] um (default_log_normal()).
//   - table: a cumulative distribution ("fraction passing") given at points
//     d_0 < d_1 < ... < d_m, linear in d between them, either by NUMBER or by
//     VOLUME (what laser diffraction reports). A volume table is converted to
//     the number distribution exactly: inside a bin the volume density is
//     uniform, so the number density is proportional to d^-3 there; the bin
//     integrals and the inverse are analytic (no discretisation).
//
// Table conventions (validated, with messages naming point/row and value):
//   - diameters strictly increasing and > 0; at least two points;
//   - cumulative fractions in [0, 1] (fractions, not percent), non-decreasing,
//     last > first;
//   - the first point is d_min and the last d_max. If the first fraction is
//     not 0 or the last not 1 the table is truncated to [d_0, d_m] and
//     renormalised, F' = (F - F_0)/(F_m - F_0), exactly as the reference
//     truncates its measured distribution to 1.5-19.5 um; describe() says so.
//     Empty bins at either end (F constant there) are dropped, so that d_min
//     and d_max are always where particles are.
//
// Sampling (sample_diameters) is stratified inverse-CDF sampling: sample k
// of n is drawn from the k-th of n equal-probability strata, then the order is
// shuffled; 1751 samples then follow the distribution to within ~1/n in the
// CDF, and the result is a deterministic function of the Random state.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "dem/specimen/random.h"

namespace hotpress::dem
{
  class SizeDistribution
  {
  public:
    /// What the cumulative fractions of a table count.
    enum class Basis
    {
      number, ///< fraction of the particles (by count) with diameter <= d
      volume  ///< fraction of the solid volume (= mass) in particles <= d
    };

    /// Number-weighted log-normal truncated to [d_min, d_max]: the density
    /// of ln d is normal with mean ln(median) and standard deviation
    /// sigma_ln, cut at ln d_min and ln d_max and renormalised. @p median_m
    /// is the median of the untruncated log-normal. Throws
    /// std::invalid_argument unless 0 < d_min < d_max, sigma_ln > 0 and
    /// d_min <= median <= d_max (all finite).
    static SizeDistribution log_normal(double median_m, double sigma_ln, double d_min_m,
                                       double d_max_m);

    /// The project's default fit (docs/model.md §2): log_normal(3.35 um, 0.6, 1.5 um, 19.5 um).
    static SizeDistribution default_log_normal();

    /// A tabulated cumulative distribution, diameters in metres, fractions in
    /// [0, 1] (see the file comment for the conventions). Throws
    /// std::invalid_argument naming the point and value that break them.
    static SizeDistribution table(std::vector<std::pair<double, double>> diameter_m_and_cumulative_fraction,
                                  Basis basis);

    /// A table read from a CSV file with columns `diameter_um` (micrometres)
    /// and `cumulative_fraction` ('#' comment lines allowed, other columns
    /// ignored). Throws std::runtime_error if the file cannot be read, lacks a
    /// column or holds a non-number, and std::invalid_argument if the table
    /// breaks the conventions; every message names the file, and the data row
    /// where there is one.
    static SizeDistribution from_csv(const std::string &file, Basis basis);

    /// Fraction of particles (by number) with diameter <= d; 0 below d_min, 1 above d_max.
    double number_cdf(double d) const;
    /// Number density dF/dd [1/m] (0 outside [d_min, d_max]; for a table,
    /// the right-hand value at a node).
    double number_pdf(double d) const;
    /// Fraction of the solid volume in particles with diameter <= d.
    double volume_cdf(double d) const;
    /// The diameter d with number_cdf(d) = u, u in [0, 1] (clamped to it);
    /// u = 0 gives d_min, u = 1 gives d_max. For a flat stretch of the CDF
    /// (an empty table bin) the lower end of the flat stretch is not returned
    /// for u > its level, so the result always lies where particles are.
    double inverse_number_cdf(double u) const;

    /// Number mean E[d] [m].
    double mean_diameter() const { return mean_d_; }
    /// Number mean of the cube E[d^3] [m^3]; the mean solid volume of a
    /// particle is (pi/6) E[d^3].
    double mean_cubed_diameter() const { return mean_d3_; }
    double d_min() const { return d_min_; }
    double d_max() const { return d_max_; }

    /// One line for logs and run summaries, e.g.
    /// "log-normal by number: median 3.35 um, sigma_ln 0.6, truncated to
    ///  [1.5, 19.5] um (keeps 96.1 % of the untruncated number); number mean
    ///  4.05 um, E[d^3]^(1/3) 6.87 um".
    std::string describe() const;

  private:
    enum class Kind
    {
      log_normal,
      table
    };

    SizeDistribution() = default;

    /// Builds a table distribution. @p source (the file, or empty) names the
    /// table in describe() and messages; @p point_labels[k] names point k in
    /// messages ("point 3", "data row 3").
    static SizeDistribution make_table(std::vector<std::pair<double, double>> points, Basis basis,
                                       const std::string              &source,
                                       const std::vector<std::string> &point_labels);

    /// Finds the table bin k (d_[k] <= d < d_[k+1], last bin closed).
    std::size_t bin_of(double d) const;
    /// Mass of the standard normal between z1 <= z2, each tail evaluated on
    /// the side where it is small (no cancellation).
    static double normal_mass(double z1, double z2);

    Kind   kind_  = Kind::log_normal;
    Basis  basis_ = Basis::number;
    double d_min_ = 0.0;
    double d_max_ = 0.0;

    // log-normal
    double median_ = 0.0;
    double sigma_  = 0.0;
    double z_min_  = 0.0; // ln(d_min/median)/sigma
    double z_max_  = 0.0;
    double mass_   = 1.0; // untruncated number fraction kept by the truncation

    // table: nodes d_[k], number CDF F_[k], volume CDF V_[k]; for a volume
    // table, c_[k] = (dV/dd in bin k)/(normalisation), so that the number
    // density in bin k is c_[k] d^-3 and F(d) = F_k + c_k (d_k^-2 - d^-2)/2.
    std::vector<double> d_;
    std::vector<double> F_;
    std::vector<double> V_;
    std::vector<double> c_;
    bool                renormalised_  = false;
    double              kept_fraction_ = 1.0; // F_m - F_0 of the given table
    std::string         source_;

    double mean_d_  = 0.0;
    double mean_d3_ = 0.0;
  };

  /// @p n diameters drawn from @p distribution by stratified inverse-CDF
  /// sampling: u_k = (k + U_k)/n for k = 0..n-1 with U_k = rng.uniform(),
  /// d_k = inverse_number_cdf(u_k), then a Fisher-Yates shuffle driven by the
  /// same @p rng. Deterministic for a given rng state; advances rng by
  /// n uniforms plus the shuffle's draws.
  std::vector<double> sample_diameters(const SizeDistribution &distribution, std::size_t n,
                                       Random &rng);
} // namespace hotpress::dem
