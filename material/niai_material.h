#pragma once
// NiAl material data derived from physical inputs (MODEL.md section 5).
//
// The sintering law needs the mean atomic volume Omega, the pre-exponential
// factor of grain-boundary diffusion D_0gb, the surface energy gamma_s and
// the dihedral angle Psi. They are not magic numbers: derive_niai() computes
// each from the physical inputs below (atomic masses, density, lattice,
// Debye frequency, activation entropy, shear modulus, Burgers vector,
// Poisson's ratio, grain-boundary energy, melting point) and
// derivation_report() prints the derivation with the published value of the
// reference study beside each result (`hotpress material`).
//
// Formulas (MODEL.md 5; SI units throughout):
//   Omega   = (m_Ni + m_Al) / (2 rho_theo)                mean atomic volume
//   lambda  = 4 r_at/sqrt 3 (bcc), 4 r_at/sqrt 2 (fcc),   lattice parameter
//             2 r_at (sc), 8 r_at/sqrt 3 (diamond)
//   nu_D    = v_s (3 N_a / (4 pi V_u))^(1/3),  V_u = lambda^3   Debye frequency
//   D'_0    = f nu_D lambda^2                             lattice pre-factor
//   D_0gb   = D'_0 exp(Delta S / R)                       GB diffusion pre-factor
//   gamma_s = G b / (4 pi (1 - nu))                       surface energy (lower bound)
//   Psi     = 2 arccos(gamma_gb / (2 gamma_s))            dihedral angle
//   nu(T)   = 0.307 + 2.15e-5 T[K]                        Poisson's ratio
//   T_act   = T_m / 2                                     activation of sintering
//   Brown 1963 / Gust 1985 correlations of GB self-diffusion with T_m
//   (first guesses of D_0gb and Delta H_gb for the structure).
//
// THE DEBYE FREQUENCY. For the B2 (CsCl) lattice of NiAl the cubic cell of
// edge lambda = 2.887e-10 m holds N_a = 2 atoms (one Ni, one Al), so
// V_u/N_a = lambda^3/2 = 1.203e-29 m^3 = Omega (consistent with the density).
// The published nu_D = 1.27e13 Hz then needs v_s = 4.69 km/s. The Debye mean
// sound velocity v_m = [(1/v_l^3 + 2/v_t^3)/3]^(-1/3) of isotropic NiAl with
// the project's own room-temperature data (E = 183 GPa, nu(293 K) = 0.313,
// rho = 5910 kg/m^3) is 3.84 km/s (v_l = 6.59 km/s, v_t = 3.43 km/s), which
// gives nu_D = 1.04e13 Hz, theta_D = 499 K. So the published nu_D cannot be
// reproduced from a Debye-model sound velocity of these data (it is 22 %
// higher; it corresponds to theta_D = 610 K).
// Default: v_s = 4.69e3 m/s, the value IMPLIED by the reference's nu_D with
// N_a = 2 and V_u = lambda^3 (so the nu_D comparison is by construction, not
// an independent check); the elastic-wave estimate is always computed and
// reported beside it, and SoundVelocitySource::debye_mean_from_elastic_moduli
// uses it instead. The consequence is small: D_0gb scales with nu_D, and a
// factor 1.22 in D_0gb equals 2.8 kJ/mol in Delta H_gb at 1673 K, which is
// fitted anyway (150-250 kJ/mol).

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/physical_constants.h"

namespace hotpress::material
{
  /// Lattice for the diffusion pre-factor. B2 NiAl is treated as its bcc
  /// lattice (two interpenetrating simple-cubic sublattices, 8 nearest neighbours).
  enum class CrystalStructure
  {
    fcc,
    bcc,
    sc,
    diamond
  };

  std::string to_string(CrystalStructure s);

  /// Tracer correlation factor f of vacancy diffusion (Compaan & Haven 1956;
  /// Shewmon, Diffusion in Solids, table 4.2): fcc 0.7815, bcc 0.727,
  /// sc 0.653, diamond 0.5 (approximately 1 - 2/Z).
  double correlation_factor(CrystalStructure s);

  /// Coordination number Z (fcc 12, bcc 8, sc 6, diamond 4).
  int coordination_number(CrystalStructure s);

  /// Atoms in the cubic conventional cell (fcc 4, bcc 2 (B2 NiAl: Ni + Al), sc 1, diamond 8).
  int atoms_per_unit_cell(CrystalStructure s);

  /// Lattice parameter of the cubic cell from touching hard spheres of
  /// radius @p r: fcc 4r/sqrt 2 (along <110>), bcc 4r/sqrt 3 (<111>),
  /// sc 2r, diamond 8r/sqrt 3 (bond a sqrt(3)/4 = 2r).
  double lattice_parameter_from_atomic_radius(CrystalStructure s, double r);

  /// One row of the empirical correlations of grain-boundary self-diffusion
  /// with the melting point (MODEL.md 5): D_0gb [m^2/s] for a boundary width
  /// of 0.5 nm, Delta H_gb = coefficient * T_m [J/mol].
  struct GbDiffusionCorrelation
  {
    const char *structure;
    double      brown_D0gb;        ///< Brown 1963 [m^2/s] at delta_gb = 0.5 nm
    double      brown_dH_per_Tm;   ///< Brown 1963, Delta H_gb / T_m [J/(mol K)]
    double      gust_D0gb;         ///< Gust 1985 [m^2/s] at delta_gb = 0.5 nm
    double      gust_dH_per_Tm;    ///< Gust 1985, Delta H_gb / T_m [J/(mol K)]
  };
  /// Boundary width the correlations' D_0gb refer to (their delta D_0gb is
  /// what is correlated; D_0gb for another width scales as 0.5 nm / delta_gb).
  inline constexpr double gb_correlation_width = 0.5e-9;
  /// The fcc, bcc and hcp rows of the table in MODEL.md 5.
  const std::array<GbDiffusionCorrelation, 3> &gb_diffusion_correlations();

  /// Poisson's ratio of NiAl, nu(T) = 0.307 + 2.15e-5 T[K] (MODEL.md 3; 0.343 at 1400 degC).
  inline constexpr double niai_poisson_ratio_at_0K    = 0.307;
  inline constexpr double niai_poisson_ratio_slope_K = 2.15e-5; // 1/K
  double poisson_ratio_niai(double T_K);

  /// Where v_s in the Debye frequency comes from (see the file comment).
  enum class SoundVelocitySource
  {
    given,                          ///< NiAlInputs::sound_velocity
    debye_mean_from_elastic_moduli  ///< v_m of isotropic NiAl from E, nu(T), rho
  };

  /// The physical inputs of the derivation (SI units; defaults MODEL.md 5).
  struct NiAlInputs
  {
    // --- atomic volume -----------------------------------------------------
    double atomic_mass_Ni_u = 58.69;  ///< atomic mass of Ni [u]
    double atomic_mass_Al_u = 26.98;  ///< atomic mass of Al [u]
    /// Atomic mass unit [kg]; MODEL.md rounds it to 1.66e-27 kg (the CODATA value is 1.66054e-27).
    double atomic_mass_unit = constants::atomic_mass_unit_model;
    double theoretical_density = 5910.0; ///< rho_theo of fully dense NiAl at 20 degC [kg/m^3]

    // --- lattice -----------------------------------------------------------
    CrystalStructure structure = CrystalStructure::bcc; ///< B2 NiAl as bcc
    /// Atomic radius r_at [m], chosen so that 4 r_at/sqrt 3 = 2.887e-10 m,
    /// the measured lattice parameter of B2 NiAl.
    double atomic_radius = 1.25e-10;

    // --- Debye frequency ---------------------------------------------------
    SoundVelocitySource sound_velocity_source = SoundVelocitySource::given;
    /// Mean sound velocity v_s [m/s] used when the source is `given`: the
    /// value implied by the reference's nu_D = 1.27e13 Hz (file comment).
    double sound_velocity = 4.69e3;
    /// Young's modulus for the elastic-wave estimate of v_s [Pa] (183 GPa at
    /// room temperature, MODEL.md 3), at the temperature below.
    double sound_young_modulus = 183.0e9;
    double sound_temperature   = 293.15; ///< [K]; nu from the Poisson law at this T

    // --- diffusion -----------------------------------------------------------
    double activation_entropy_over_R = 3.5; ///< Delta S / R (Delta S = 3.5 R)
    double grain_boundary_width      = 0.5e-9; ///< delta_gb [m]

    // --- surface energy and dihedral angle (at 1400 degC) ------------------
    double shear_modulus         = 52.0e9;  ///< G at 1400 degC [Pa]
    double burgers_vector        = 2.5e-10; ///< b [m]
    double poisson_ratio         = 0.34;    ///< nu at 1400 degC, in gamma_s
    double grain_boundary_energy = 0.94;    ///< gamma_gb [J/m^2]

    // --- temperatures --------------------------------------------------------
    double melting_temperature = 1911.0; ///< T_m [K]
    double poisson_ratio_at_0K       = niai_poisson_ratio_at_0K;    ///< nu(T) = a + b T: a
    double poisson_ratio_slope       = niai_poisson_ratio_slope_K;  ///< b [1/K]
    double poisson_check_temperature = 1673.15; ///< [K] (1400 degC), where nu(T) is compared with nu
  };

  /// One derived quantity, as printed by derivation_report().
  struct DerivedValue
  {
    std::string symbol;  ///< ASCII symbol, e.g. "D_0gb"
    std::string name;    ///< what it is
    std::string unit;    ///< unit of value and published
    std::string formula; ///< the formula, in the symbols of MODEL.md 5
    double      value     = std::numeric_limits<double>::quiet_NaN();
    double      published = std::numeric_limits<double>::quiet_NaN(); ///< NaN if none
    std::string inputs_text; ///< the inputs with their values and units
    std::string note = "";   ///< remark (rounding, sources, what cannot be reproduced)

    bool   has_published() const { return !std::isnan(published); }
    /// (value - published)/published; NaN without a published value.
    double relative_difference() const { return (value - published) / published; }
  };

  /// The derivation: every quantity of MODEL.md 5 that the model derives.
  struct NiAlDerivation
  {
    NiAlInputs inputs;

    DerivedValue atomic_volume;        ///< Omega [m^3]
    DerivedValue lattice_parameter;    ///< lambda [m]
    DerivedValue unit_cell_volume;     ///< V_u = lambda^3 [m^3], with N_a atoms
    DerivedValue sound_velocity;       ///< v_s used in nu_D [m/s]
    DerivedValue debye_frequency;      ///< nu_D [Hz]
    DerivedValue debye_temperature;    ///< theta_D = h nu_D / k_B [K]
    DerivedValue correlation_factor;   ///< f [-]
    DerivedValue lattice_prefactor;    ///< D'_0 [m^2/s]
    DerivedValue gb_diffusion_prefactor; ///< D_0gb [m^2/s]
    DerivedValue surface_energy;       ///< gamma_s [J/m^2]
    DerivedValue dihedral_angle;       ///< Psi [deg]
    DerivedValue poisson_ratio_hot;    ///< nu(T_check) [-]
    DerivedValue activation_temperature; ///< T_act [K]
    DerivedValue brown_D0gb;           ///< Brown 1963 first guess [m^2/s]
    DerivedValue brown_dH_gb;          ///< Brown 1963 first guess [J/mol]
    DerivedValue gust_D0gb;            ///< Gust 1985 first guess [m^2/s]
    DerivedValue gust_dH_gb;           ///< Gust 1985 first guess [J/mol]

    // Cross-check of the Debye frequency from elastic waves (always computed).
    DerivedValue longitudinal_sound_velocity; ///< v_l [m/s]
    DerivedValue transverse_sound_velocity;   ///< v_t [m/s]
    DerivedValue debye_mean_sound_velocity;   ///< v_m [m/s]
    DerivedValue debye_frequency_elastic;     ///< nu_D from v_m [Hz]
    DerivedValue debye_temperature_elastic;   ///< theta_D from v_m [K]
    DerivedValue implied_sound_velocity;      ///< v_s that gives the published nu_D [m/s]

    /// The values in report order (the model's chain first, then the cross-check).
    std::vector<DerivedValue> values() const;
  };

  /// Computes every derived value from @p inputs. Throws std::invalid_argument
  /// naming the input when one is outside its physical range (masses,
  /// density, radius, moduli, widths, temperatures <= 0; nu outside
  /// (-1, 0.5); gamma_gb > 2 gamma_s, where no dihedral angle exists).
  NiAlDerivation derive_niai(const NiAlInputs &inputs = {});

  /// Human-readable, aligned text: for each value its symbol, name, result
  /// with unit, published value and relative difference, then the formula,
  /// the inputs with units and any note.
  std::string derivation_report(const NiAlDerivation &derivation);
} // namespace hotpress::material
