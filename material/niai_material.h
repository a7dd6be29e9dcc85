#pragma once
// NiAl material data derived from physical inputs (docs/model.md section 5).
//
// The sintering law needs the mean atomic volume Omega, the pre-exponential
// factor of grain-boundary diffusion D_0gb, the surface energy gamma_s and
// the dihedral angle Psi. They are not magic numbers: derive() computes each
// from the physical inputs (NiAlInputs, whose defaults are the table of
// niai_data.h: atomic masses, density, lattice, Debye frequency, activation
// entropy, shear modulus, Burgers vector, Poisson's ratio, grain-boundary
// energy, melting point). derive() is the computation alone; report() is the
// text `hotpress material` prints: the derivation with the published value
// of the reference study beside each result, then the table of inputs.
//
// Formulas (docs/model.md section 5; SI units throughout):
//   Omega   = (m_Ni + m_Al) / (2 rho_theo)                mean atomic volume
//   lambda  = 4 r_at/sqrt 3 (bcc), 4 r_at/sqrt 2 (fcc),   lattice parameter
//             2 r_at (sc), 8 r_at/sqrt 3 (diamond)
//   nu_D    = v_s (3 N_a / (4 pi V_u))^(1/3),  V_u = lambda^3   Debye frequency
//   D'_0    = f nu_D lambda^2                             lattice pre-factor
//   D_0gb   = D'_0 exp(Delta S / R)                       GB diffusion pre-factor
//   gamma_s = G b / (4 pi (1 - nu))                       surface energy (lower bound)
//   Psi     = 2 arccos(gamma_gb / (2 gamma_s))            dihedral angle
//   nu(T)   = nu_0 + nu_1 T[K]                            Poisson's ratio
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
#include "common/units.h"
#include "material/niai_data.h"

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
  /// with the melting point (docs/model.md section 5): D_0gb [m^2/s] for a
  /// boundary width of 0.5 nm, Delta H_gb = coefficient * T_m [J/mol].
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
  /// The fcc, bcc and hcp rows of the table in docs/model.md section 5.
  const std::array<GbDiffusionCorrelation, 3> &gb_diffusion_correlations();

  /// Where v_s in the Debye frequency comes from (see the file comment).
  enum class SoundVelocitySource
  {
    given,                          ///< NiAlInputs::sound_velocity
    debye_mean_from_elastic_moduli  ///< v_m of isotropic NiAl from E, nu(T), rho
  };

  /// The physical inputs of the derivation, in SI units. The defaults are
  /// the table `niai` (niai_data.h) converted to SI; a scene replaces the
  /// ones its Powder subsection gives (theoretical density, E(T), nu(T),
  /// delta_gb).
  struct NiAlInputs
  {
    // --- atomic volume -----------------------------------------------------
    double atomic_mass_Ni_u = niai.atomic_mass_Ni.value; ///< atomic mass of Ni [u]
    double atomic_mass_Al_u = niai.atomic_mass_Al.value; ///< atomic mass of Al [u]
    /// Atomic mass unit [kg]; docs/model.md section 5 rounds it to 1.66e-27 kg
    /// (the CODATA value is 1.66054e-27).
    double atomic_mass_unit    = constants::atomic_mass_unit_model;
    double theoretical_density = niai.theoretical_density.value; ///< rho_theo at T_room [kg/m^3]

    // --- lattice -----------------------------------------------------------
    CrystalStructure structure = CrystalStructure::bcc; ///< B2 NiAl as bcc
    double atomic_radius = niai.atomic_radius.value;  ///< r_at [m]

    // --- Debye frequency ---------------------------------------------------
    SoundVelocitySource sound_velocity_source = SoundVelocitySource::given;
    /// Mean sound velocity v_s [m/s] used when the source is `given`.
    double sound_velocity = niai.sound_velocity.value;
    /// Young's modulus for the elastic-wave estimate of v_s [Pa], at the
    /// temperature below (E at room temperature, docs/model.md section 3).
    double sound_young_modulus = units::GPa(niai.youngs_modulus_room.value);
    double sound_temperature   = units::celsius_to_kelvin(niai.room_temperature.value); ///< [K]

    // --- diffusion -----------------------------------------------------------
    double activation_entropy_over_R = niai.activation_entropy_over_R.value; ///< Delta S / R
    double grain_boundary_width      = units::nanometre(niai.gb_width.value); ///< delta_gb [m]

    // --- surface energy and dihedral angle (at T_hot) ------------------------
    double shear_modulus         = units::GPa(niai.shear_modulus_hot.value); ///< G [Pa]
    double burgers_vector        = niai.burgers_vector.value;                ///< b [m]
    double poisson_ratio         = niai.poisson_ratio_hot.value;   ///< nu at T_hot, in gamma_s
    double grain_boundary_energy = niai.gb_energy.value;           ///< gamma_gb [J/m^2]

    // --- temperatures --------------------------------------------------------
    double melting_temperature = niai.melting_temperature.value; ///< T_m [K]
    double poisson_ratio_at_0K = niai.poisson_ratio_0.value;     ///< nu(T) = a + b T: a
    double poisson_ratio_slope = niai.poisson_ratio_1.value;     ///< b [1/K]
    /// Where nu(T) is compared with the published nu [K] (T_hot).
    double poisson_check_temperature = units::celsius_to_kelvin(niai.hot_temperature.value);
  };

  /// The derived values (SI, except the dihedral angle in degrees): what
  /// derive() computes, with the intermediate results the report shows.
  struct NiAlDerivation
  {
    double atomic_volume          = 0; ///< Omega [m^3]
    double lattice_parameter      = 0; ///< lambda [m]
    int    atoms_per_cell         = 0; ///< N_a
    double unit_cell_volume       = 0; ///< V_u = lambda^3 [m^3]
    double sound_velocity         = 0; ///< v_s used in nu_D [m/s]
    double debye_frequency        = 0; ///< nu_D [Hz]
    double debye_temperature      = 0; ///< theta_D = h nu_D / k_B [K]
    double correlation_factor     = 0; ///< f [-]
    double lattice_prefactor      = 0; ///< D'_0 [m^2/s]
    double gb_diffusion_prefactor = 0; ///< D_0gb [m^2/s]
    double surface_energy         = 0; ///< gamma_s [J/m^2]
    double dihedral_angle_deg     = 0; ///< Psi [deg]
    double poisson_ratio_hot      = 0; ///< nu(T_check) [-]
    double activation_temperature = 0; ///< T_act [K]
    /// Brown 1963 / Gust 1985 first guesses (NaN without a row for the structure).
    double brown_D0gb = 0, brown_dH_gb = 0, gust_D0gb = 0, gust_dH_gb = 0;

    // Cross-check of the Debye frequency from elastic waves (always computed).
    double sound_poisson_ratio         = 0; ///< nu(T_sound) [-]
    double longitudinal_sound_velocity = 0; ///< v_l [m/s]
    double transverse_sound_velocity   = 0; ///< v_t [m/s]
    double debye_mean_sound_velocity   = 0; ///< v_m [m/s]
    double debye_frequency_elastic     = 0; ///< nu_D from v_m [Hz]
    double debye_temperature_elastic   = 0; ///< theta_D from v_m [K]
    double implied_sound_velocity      = 0; ///< v_s that gives the published nu_D [m/s]
  };

  /// Computes every derived value from @p inputs (no text). Throws
  /// std::invalid_argument naming the input when one is outside its physical
  /// range (masses, density, radius, moduli, widths, temperatures <= 0; nu
  /// outside (-1, 0.5); gamma_gb > 2 gamma_s, where no dihedral angle exists).
  NiAlDerivation derive(const NiAlInputs &inputs = {});

  /// derive(NiAlInputs{}), computed once: the derived defaults of PowderMaterial.
  const NiAlDerivation &default_derivation();

  /// One derived quantity as report() prints it.
  struct DerivedValue
  {
    std::string symbol;  ///< ASCII symbol, e.g. "D_0gb"
    std::string name;    ///< what it is
    std::string unit;    ///< unit of value and published
    std::string formula; ///< the formula, in the symbols of docs/model.md section 5
    double      value     = std::numeric_limits<double>::quiet_NaN();
    double      published = std::numeric_limits<double>::quiet_NaN(); ///< NaN if none
    std::string inputs_text; ///< the inputs with their values and units
    std::string note = "";   ///< remark (rounding, sources, what cannot be reproduced)

    bool   has_published() const { return !std::isnan(published); }
    /// (value - published)/published; NaN without a published value.
    double relative_difference() const { return (value - published) / published; }
  };

  /// The values of @p derivation in report order (the model's chain first,
  /// then the cross-check), each with its formula, inputs and published value.
  std::vector<DerivedValue> report_values(const NiAlInputs &inputs, const NiAlDerivation &derivation);

  /// Human-readable, aligned text: for each value its symbol, name, result
  /// with unit, published value and relative difference, then the formula,
  /// the inputs with units and any note; then the table of niai_data.h.
  std::string report(const NiAlInputs &inputs, const NiAlDerivation &derivation);
} // namespace hotpress::material
