#pragma once
// The NiAl data: every number the powder material is made of, each ONCE,
// with its unit and its source (docs/model.md sections 3 and 5). Everything
// else takes its numbers from this table:
//
//   NiAlInputs      (niai_material.h)    the inputs of the derivation
//   PowderMaterial  (powder_material.h)  the defaults of the run's material:
//                                        tabulated values and derive(NiAlInputs{})
//   subsection Powder (scene/)           the default strings of its entries
//   hotpress material                    report(): the derivation and this table
//
// A Datum's `text` is its number exactly as written below (the preprocessor
// spells the literal), so a scene default reads back to the same double and
// `hotpress params` shows the number as its source writes it (11.5e-6 1/K).
// Values are in the unit their source and their scene entry use (GPa,
// kJ/mol, nm, MPa, degC); the conversions to SI are the named functions of
// common/units.h, applied where a value is used.

#include <array>

namespace hotpress::material
{
  /// One tabulated number: its value in `unit`, the literal, where it comes from.
  struct Datum
  {
    const char *symbol; ///< ASCII symbol, as in the report
    double      value;  ///< in `unit`
    const char *text;   ///< the literal `value` was written as
    const char *unit;
    const char *source;
  };

#define HOTPRESS_DATUM(symbol, number, unit, source) Datum{symbol, number, #number, unit, source}

  /// The inputs: what the model uses, directly or through derive().
  struct NiAlData
  {
    // --- elasticity (docs/model.md section 3) ---------------------------------
    Datum room_temperature = HOTPRESS_DATUM(
      "T_room", 20, "degC", "room temperature of the room-temperature data (E, rho_theo, radii r0)");
    Datum youngs_modulus_room =
      HOTPRESS_DATUM("E(T_room)", 183, "GPa", "docs/model.md sections 3, 5 (reference study)");
    Datum hot_temperature = HOTPRESS_DATUM(
      "T_hot", 1400, "degC", "sintering temperature of the reference processes, where the hot data are given");
    Datum youngs_modulus_hot =
      HOTPRESS_DATUM("E(T_hot)", 150, "GPa", "docs/model.md section 3 (approximately; E linear in T between)");
    Datum poisson_ratio_0 =
      HOTPRESS_DATUM("nu_0", 0.307, "-", "docs/model.md section 3: nu(T) = nu_0 + nu_1 T[K]");
    Datum poisson_ratio_1 =
      HOTPRESS_DATUM("nu_1", 2.15e-5, "1/K", "docs/model.md section 3: nu(T) = nu_0 + nu_1 T[K]");

    // --- density and expansion (docs/model.md section 5) ----------------------
    Datum thermal_expansion = HOTPRESS_DATUM("alpha", 11.5e-6, "1/K", "docs/model.md section 5");
    Datum theoretical_density =
      HOTPRESS_DATUM("rho_theo", 5910, "kg/m^3", "docs/model.md section 5 (fully dense NiAl at T_room)");

    // --- atomic volume Omega = (m_Ni + m_Al)/(2 rho_theo) (docs/model.md section 5)
    Datum atomic_mass_Ni = HOTPRESS_DATUM("m_Ni", 58.69, "u", "docs/model.md section 5");
    Datum atomic_mass_Al = HOTPRESS_DATUM("m_Al", 26.98, "u", "docs/model.md section 5");

    // --- lattice and Debye frequency (docs/model.md section 5) ----------------
    Datum atomic_radius = HOTPRESS_DATUM(
      "r_at", 1.25e-10, "m",
      "chosen so that 4 r_at/sqrt 3 = 2.887e-10 m, the measured lattice parameter of B2 NiAl");
    Datum sound_velocity = HOTPRESS_DATUM(
      "v_s", 4.69e3, "m/s",
      "implied by the reference's nu_D = 1.27e13 Hz with N_a = 2, V_u = lambda^3 (niai_material.h)");

    // --- grain-boundary diffusion (docs/model.md sections 4, 5) ---------------
    Datum activation_entropy_over_R =
      HOTPRESS_DATUM("Delta S/R", 3.5, "-", "docs/model.md section 5 (Delta S = 3.5 R)");
    Datum gb_width = HOTPRESS_DATUM("delta_gb", 0.5, "nm", "docs/model.md section 5");
    Datum gb_activation_enthalpy = HOTPRESS_DATUM(
      "dH_gb", 181.9, "kJ/mol",
      "fitted on process I with 'hotpress calibrate' (rms 0.014 on the core density); the reference's fit: 150-250 kJ/mol");

    // --- surface energy and dihedral angle, at T_hot (docs/model.md section 5)
    Datum shear_modulus_hot   = HOTPRESS_DATUM("G", 52, "GPa", "docs/model.md section 5 (at T_hot)");
    Datum burgers_vector      = HOTPRESS_DATUM("b", 2.5e-10, "m", "docs/model.md section 5");
    Datum poisson_ratio_hot   = HOTPRESS_DATUM(
      "nu", 0.34, "-", "docs/model.md section 5 (at T_hot; nu(T) of section 3 rounded to 2 figures)");
    Datum gb_energy           = HOTPRESS_DATUM("gamma_gb", 0.94, "J/m^2", "docs/model.md section 5");

    // --- activation of sintering T_act = T_m/2 (docs/model.md section 5) ----
    Datum melting_temperature = HOTPRESS_DATUM("T_m", 1911, "K", "melting point of NiAl (1638 degC)");

    // --- bonds (docs/model.md section 4, choices: bond breaking) --------------
    Datum bond_strength =
      HOTPRESS_DATUM("sigma_b", 100, "MPa", "a model input: a frozen bond breaks beyond sigma_b pi a^2");

    /// Every row in table order (the report prints them; a test checks none is missing).
    std::array<const Datum *, 21> rows() const
    {
      return {{&room_temperature, &youngs_modulus_room, &hot_temperature, &youngs_modulus_hot,
               &poisson_ratio_0, &poisson_ratio_1, &thermal_expansion, &theoretical_density,
               &atomic_mass_Ni, &atomic_mass_Al, &atomic_radius, &sound_velocity,
               &activation_entropy_over_R, &gb_width, &gb_activation_enthalpy, &shear_modulus_hot,
               &burgers_vector, &poisson_ratio_hot, &gb_energy, &melting_temperature,
               &bond_strength}};
    }
  };

  /// What the reference study publishes for the derived values: for the
  /// comparison in the report only, nothing is computed from them (except the
  /// sound velocity they imply, which the report labels as such).
  struct NiAlPublished
  {
    Datum atomic_volume     = HOTPRESS_DATUM("Omega", 1.20e-29, "m^3", "docs/model.md section 5");
    Datum lattice_parameter = HOTPRESS_DATUM("lambda", 2.887e-10, "m", "docs/model.md section 5 (measured)");
    Datum debye_frequency   = HOTPRESS_DATUM("nu_D", 1.27e13, "Hz", "docs/model.md section 5");
    Datum lattice_prefactor = HOTPRESS_DATUM("D'_0", 7.69e-7, "m^2/s", "docs/model.md section 5");
    Datum gb_diffusion_prefactor = HOTPRESS_DATUM("D_0gb", 2.55e-5, "m^2/s", "docs/model.md section 5");
    Datum surface_energy    = HOTPRESS_DATUM("gamma_s", 1.57, "J/m^2", "docs/model.md section 5");
    Datum dihedral_angle    = HOTPRESS_DATUM("Psi", 145.0, "deg", "docs/model.md section 5");
    Datum activation_temperature = HOTPRESS_DATUM("T_act", 683.0, "degC", "docs/model.md section 5");
  };

#undef HOTPRESS_DATUM

  /// The table.
  inline constexpr NiAlData niai{};
  /// The published values the report compares with.
  inline constexpr NiAlPublished niai_published{};
} // namespace hotpress::material
