// Unit tests of material/: the NiAl table (niai_data.h), derive() (every value
// docs/model.md section 5 derives, computed from its physical inputs and
// compared with the published one, with a tolerance stated from how the
// source rounds it; the formulas are checked with other inputs too, so that
// nothing can pass by being a constant), report(), and the defaults of
// PowderMaterial, which come from the table and the derivation.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/physical_constants.h"
#include "material/niai_material.h"
#include "material/powder_material.h"
#include "tests/support/doc_citations.h"

#include <cstring>
#include <set>

using namespace hotpress::material;

namespace
{
  testing::AssertionResult Contains(const std::string &text, const std::string &part)
  {
    if (text.find(part) != std::string::npos)
      return testing::AssertionSuccess();
    return testing::AssertionFailure() << "the text does not contain '" << part << "'";
  }

  /// |computed/published - 1| <= tol, with the names in the message.
  testing::AssertionResult AgreesWithPublished(const DerivedValue &v, const double tol)
  {
    if (!v.has_published())
      return testing::AssertionFailure() << v.symbol << " has no published value";
    const double rel = std::abs(v.relative_difference());
    if (rel <= tol)
      return testing::AssertionSuccess();
    return testing::AssertionFailure() << v.symbol << " = " << v.value << " " << v.unit << ", published "
                                       << v.published << ": relative difference " << rel << " > " << tol;
  }

  /// The report's entry for @p symbol (formula, inputs, published value, note).
  DerivedValue reported(const std::string &symbol, const NiAlInputs &in = {})
  {
    for (const auto &v : report_values(in, derive(in)))
      if (v.symbol == symbol)
        return v;
    ADD_FAILURE() << "no reported value " << symbol;
    return {};
  }

  constexpr double pi = hotpress::constants::pi;
} // namespace

// Tolerances: docs/model.md section 5 gives Omega, D'_0, D_0gb, gamma_s and Psi to three
// significant figures, i.e. to +-0.5 in the third digit (up to 0.42 % of
// 1.20); 1 % covers that rounding with margin and would catch any wrong
// factor. nu is given to two figures (0.34 +- 0.005); T_act to 1 degC.

TEST(NiAlMaterial, AtomicVolume)
{
  const auto d = derive();
  EXPECT_TRUE(AgreesWithPublished(reported("Omega"), 0.01));
  // (58.69 + 26.98) * 1.66e-27 / (2 * 5910)
  EXPECT_NEAR(d.atomic_volume, 85.67 * 1.66e-27 / 11820.0, 1e-35);
}

TEST(NiAlMaterial, LatticeParameterAndUnitCellAreConsistentWithTheDensity)
{
  const auto d = derive();
  EXPECT_TRUE(AgreesWithPublished(reported("lambda"), 0.001)); // 2.887e-10 to 4 figures
  // Two atoms per B2 cell: V_u / 2 is the atomic volume from the density.
  EXPECT_EQ(d.atoms_per_cell, 2);
  EXPECT_NEAR(d.unit_cell_volume / 2.0 / d.atomic_volume, 1.0, 0.002);
}

TEST(NiAlMaterial, DebyeFrequencyAndPreFactors)
{
  const auto d = derive();
  // nu_D agrees by construction of the default v_s (see niai_material.h).
  EXPECT_TRUE(AgreesWithPublished(reported("nu_D"), 0.01));
  EXPECT_TRUE(AgreesWithPublished(reported("D'_0"), 0.01));
  EXPECT_TRUE(AgreesWithPublished(reported("D_0gb"), 0.01));
  // The chain itself: D'_0 = f nu_D lambda^2, D_0gb = D'_0 e^3.5.
  const double lambda = d.lattice_parameter;
  EXPECT_DOUBLE_EQ(d.lattice_prefactor, 0.727 * d.debye_frequency * lambda * lambda);
  EXPECT_DOUBLE_EQ(d.gb_diffusion_prefactor, d.lattice_prefactor * std::exp(3.5));
  // nu_D = v_s (3 * 2 / (4 pi lambda^3))^(1/3)
  EXPECT_NEAR(d.debye_frequency / (4.69e3 * std::cbrt(6.0 / (4.0 * pi * std::pow(lambda, 3)))), 1.0, 1e-14);
  EXPECT_NEAR(d.debye_temperature, 6.62607015e-34 * d.debye_frequency / 1.380649e-23, 1e-9);
}

TEST(NiAlMaterial, DebyeFrequencyFromElasticWavesIsComputedIndependently)
{
  const auto d = derive();
  // Isotropic NiAl at room temperature: E = 183 GPa, nu(293.15 K) = 0.3133.
  const double nu = 0.307 + 2.15e-5 * 293.15, E = 183e9, rho = 5910.0;
  const double vt = std::sqrt(E / (2 * (1 + nu) * rho));
  const double vl = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho));
  EXPECT_NEAR(d.transverse_sound_velocity, vt, 1e-9);
  EXPECT_NEAR(d.longitudinal_sound_velocity, vl, 1e-9);
  EXPECT_NEAR(3.0 / std::pow(d.debye_mean_sound_velocity, 3), 1 / std::pow(vl, 3) + 2 / std::pow(vt, 3),
              1e-22);
  // A Debye temperature of ~500 K (physically sensible for NiAl), and a
  // Debye frequency ~18 % below the published one: documented, not hidden.
  EXPECT_NEAR(d.debye_temperature_elastic, 500.0, 25.0);
  EXPECT_LT(d.debye_frequency_elastic, d.debye_frequency);
  EXPECT_FALSE(AgreesWithPublished(reported("nu_D,el"), 0.1));
  // The sound velocity the published nu_D implies lies between v_t and v_l.
  EXPECT_GT(d.implied_sound_velocity, vt);
  EXPECT_LT(d.implied_sound_velocity, vl);
  EXPECT_NEAR(d.implied_sound_velocity, 4.69e3, 5.0);

  // Switching the source to the elastic estimate propagates through the chain.
  NiAlInputs in;
  in.sound_velocity_source = SoundVelocitySource::debye_mean_from_elastic_moduli;
  const auto e             = derive(in);
  EXPECT_DOUBLE_EQ(e.debye_frequency, d.debye_frequency_elastic);
  EXPECT_NEAR(e.gb_diffusion_prefactor / d.gb_diffusion_prefactor,
              d.debye_frequency_elastic / d.debye_frequency, 1e-12);
}

TEST(NiAlMaterial, SurfaceEnergyAndDihedralAngle)
{
  const auto d = derive();
  EXPECT_TRUE(AgreesWithPublished(reported("gamma_s"), 0.01));
  EXPECT_TRUE(AgreesWithPublished(reported("Psi"), 0.01));
  EXPECT_NEAR(d.surface_energy, 52e9 * 2.5e-10 / (4 * pi * 0.66), 1e-12);
  EXPECT_NEAR(d.dihedral_angle_deg, 2 * std::acos(0.94 / (2 * d.surface_energy)) * 180 / pi, 1e-10);

  // Limits of Young's balance: no grain boundary -> 180 deg; gamma_gb = 2 gamma_s -> 0.
  NiAlInputs in;
  in.grain_boundary_energy = 1e-12;
  EXPECT_NEAR(derive(in).dihedral_angle_deg, 180.0, 1e-9);
  in.grain_boundary_energy = 2.0 * d.surface_energy;
  EXPECT_NEAR(derive(in).dihedral_angle_deg, 0.0, 1e-5);
  in.grain_boundary_energy = 3.5;
  EXPECT_THROW(derive(in), std::invalid_argument);
}

TEST(NiAlMaterial, PoissonRatioAndActivationTemperature)
{
  const auto d = derive();
  EXPECT_NEAR(d.poisson_ratio_hot, 0.34, 0.005); // 0.34 to two figures
  EXPECT_NEAR(d.poisson_ratio_hot, 0.307 + 2.15e-5 * 1673.15, 1e-15);
  const PowderMaterial m; // the same law in the run's material
  EXPECT_DOUBLE_EQ(m.nu(1673.15), 0.307 + 2.15e-5 * 1673.15);
  EXPECT_DOUBLE_EQ(m.nu(0.0), 0.307);

  // T_act = 1911/2 = 955.5 K = 682.35 degC; published 683 degC: within 1 K.
  EXPECT_DOUBLE_EQ(d.activation_temperature, 955.5);
  const auto T_act = reported("T_act");
  EXPECT_NEAR(T_act.value, T_act.published, 1.0);
  EXPECT_TRUE(Contains(T_act.note, "682.35 degC"));
}

TEST(NiAlMaterial, GrainBoundaryDiffusionCorrelations)
{
  const auto d = derive(); // bcc
  EXPECT_DOUBLE_EQ(d.brown_D0gb, 0.67e-3);
  EXPECT_DOUBLE_EQ(d.brown_dH_gb, 97.6 * 1911.0);
  EXPECT_DOUBLE_EQ(d.gust_D0gb, 1.84e-5);
  EXPECT_DOUBLE_EQ(d.gust_dH_gb, 86.7 * 1911.0);
  // Both first guesses of Delta H_gb fall in the reference's fitted range 150-250 kJ/mol.
  for (const double dH : {d.brown_dH_gb, d.gust_dH_gb})
    {
      EXPECT_GT(dH, 150e3);
      EXPECT_LT(dH, 250e3);
    }
  // (delta D)_0 is what is correlated: twice the width, half the D_0gb.
  NiAlInputs in;
  in.grain_boundary_width = 1.0e-9;
  EXPECT_DOUBLE_EQ(derive(in).gust_D0gb, 0.5 * 1.84e-5);
}

TEST(NiAlMaterial, OtherStructuresUseTheirOwnLatticeData)
{
  NiAlInputs in;
  in.structure  = CrystalStructure::fcc;
  const auto f  = derive(in);
  const double a = 4 * 1.25e-10 / std::sqrt(2.0);
  EXPECT_DOUBLE_EQ(f.lattice_parameter, a);
  EXPECT_DOUBLE_EQ(f.correlation_factor, 0.7815);
  EXPECT_NEAR(f.debye_frequency, 4.69e3 * std::cbrt(3 * 4 / (4 * pi * a * a * a)), 1.0);
  EXPECT_DOUBLE_EQ(f.brown_D0gb, 1.89e-5);
  EXPECT_DOUBLE_EQ(f.gust_dH_gb, 74.4 * 1911.0);
  EXPECT_FALSE(reported("lambda", in).has_published()); // the published lambda is B2 NiAl's

  in.structure = CrystalStructure::sc;
  const auto s = derive(in);
  EXPECT_DOUBLE_EQ(s.lattice_parameter, 2.5e-10);
  EXPECT_DOUBLE_EQ(s.correlation_factor, 0.653);
  EXPECT_TRUE(std::isnan(s.brown_D0gb)); // no sc row in the correlations
  EXPECT_TRUE(Contains(reported("D_0gb,Brown", in).note, "no correlation"));

  EXPECT_DOUBLE_EQ(correlation_factor(CrystalStructure::diamond), 0.5);
  EXPECT_DOUBLE_EQ(lattice_parameter_from_atomic_radius(CrystalStructure::diamond, 1.0), 8 / std::sqrt(3.0));
  EXPECT_EQ(atoms_per_unit_cell(CrystalStructure::diamond), 8);
  // f is approximately 1 - 2/Z
  for (const auto st : {CrystalStructure::fcc, CrystalStructure::bcc, CrystalStructure::sc, CrystalStructure::diamond})
    EXPECT_NEAR(correlation_factor(st), 1.0 - 2.0 / coordination_number(st), 0.1) << to_string(st);
}

TEST(NiAlMaterial, InputsChangeTheResults)
{
  NiAlInputs in;
  in.theoretical_density = 2 * 5910.0;
  in.shear_modulus       = 2 * 52e9;
  in.melting_temperature = 2000.0;
  in.activation_entropy_over_R = 0.0;
  const auto base = derive();
  const auto d    = derive(in);
  EXPECT_DOUBLE_EQ(d.atomic_volume, 0.5 * base.atomic_volume);
  EXPECT_DOUBLE_EQ(d.surface_energy, 2 * base.surface_energy);
  EXPECT_DOUBLE_EQ(d.activation_temperature, 1000.0);
  EXPECT_DOUBLE_EQ(d.gb_diffusion_prefactor, d.lattice_prefactor);
}

TEST(NiAlMaterial, InvalidInputsAreNamed)
{
  const auto message = [](NiAlInputs in) {
    try
      {
        derive(in);
      }
    catch (const std::invalid_argument &e)
      {
        return std::string(e.what());
      }
    return std::string("<no exception>");
  };
  NiAlInputs in;
  in.theoretical_density = -1.0;
  EXPECT_TRUE(Contains(message(in), "theoretical_density"));
  in               = {};
  in.poisson_ratio = 0.5;
  EXPECT_TRUE(Contains(message(in), "poisson_ratio"));
  in               = {};
  in.atomic_radius = 0.0;
  EXPECT_TRUE(Contains(message(in), "atomic_radius"));
  in                       = {};
  in.grain_boundary_energy = 4.0;
  EXPECT_TRUE(Contains(message(in), "grain_boundary_energy"));
}

TEST(NiAlMaterial, ReportMentionsEverySymbolFormulaAndPublishedValue)
{
  const NiAlInputs  in;
  const std::string text   = report(in, derive(in));
  const auto        values = report_values(in, derive(in));
  EXPECT_GE(values.size(), 17u);
  for (const auto &v : values)
    {
      EXPECT_TRUE(Contains(text, v.symbol + " ")) << v.symbol;
      EXPECT_TRUE(Contains(text, v.formula)) << v.symbol;
      EXPECT_TRUE(Contains(text, v.name)) << v.symbol;
      EXPECT_TRUE(std::isfinite(v.value)) << v.symbol;
    }
  for (const std::string symbol : {"Omega", "lambda", "nu_D", "D'_0", "D_0gb", "gamma_s", "Psi", "nu(T)", "T_act"})
    EXPECT_TRUE(Contains(text, "\n" + symbol + " ")) << symbol;
  EXPECT_TRUE(Contains(text, "published"));
  EXPECT_TRUE(Contains(text, "7.69e-07"));
  EXPECT_TRUE(Contains(text, "2.55e-05"));
  EXPECT_TRUE(Contains(text, "-18.")); // the elastic-wave nu_D's difference is shown
  EXPECT_TRUE(Contains(text, "m^2/s"));
  // where the model is documented in the repository, and never the outside file
  EXPECT_TRUE(Contains(text, "(docs/model.md section 5)"));
  EXPECT_TRUE(hotpress::testing::cites_only_docs_model(text));
  // every tabulated number with its unit and source
  for (const Datum *r : niai.rows())
    EXPECT_TRUE(Contains(text, std::string(r->text) + " " + r->unit)) << r->symbol;
}

TEST(NiAlMaterial, ReportFollowsItsInputs)
{
  NiAlInputs in;
  in.theoretical_density = 6000.0;
  const std::string text = report(in, derive(in));
  EXPECT_TRUE(Contains(text, "rho_theo = 6000 kg/m^3"));
  EXPECT_TRUE(Contains(text, "1.185e-29 m^3")) << text; // 85.67 u / (2 * 6000 kg/m^3)
}

// --- the table ------------------------------------------------------------------

TEST(NiAlData, EveryRowIsListedOnceWithUnitAndSource)
{
  const auto rows = niai.rows();
  // rows() lists every member: a row added to NiAlData but not to rows() fails here
  EXPECT_EQ(rows.size() * sizeof(Datum), sizeof(NiAlData));
  std::set<const Datum *> distinct(rows.begin(), rows.end());
  EXPECT_EQ(distinct.size(), rows.size());
  for (const Datum *r : rows)
    {
      EXPECT_GT(std::strlen(r->symbol), 0u);
      EXPECT_GT(std::strlen(r->unit), 0u) << r->symbol;
      EXPECT_GT(std::strlen(r->source), 10u) << r->symbol;
    }
}

TEST(NiAlData, TheTextOfEveryNumberReadsBackToTheSameDouble)
{
  // a scene default is the text; the struct defaults are the value: the two agree bitwise
  for (const Datum *r : niai.rows())
    EXPECT_EQ(std::stod(r->text), r->value) << r->symbol << " = " << r->text;
  EXPECT_STREQ(niai.thermal_expansion.text, "11.5e-6"); // as the source writes it
  EXPECT_EQ(niai_youngs_modulus_text(), "20:183, 1400:150");
}

TEST(NiAlData, TheDerivationInputsAreTheTableInSI)
{
  const NiAlInputs in;
  EXPECT_EQ(in.theoretical_density, niai.theoretical_density.value);
  EXPECT_EQ(in.atomic_mass_Ni_u, 58.69);
  EXPECT_EQ(in.grain_boundary_width, 0.5e-9);
  EXPECT_EQ(in.shear_modulus, 52e9);
  EXPECT_EQ(in.sound_young_modulus, 183e9);
  EXPECT_EQ(in.sound_temperature, 293.15);
  EXPECT_EQ(in.poisson_check_temperature, 1673.15);
  EXPECT_EQ(in.poisson_ratio_at_0K, 0.307);
  EXPECT_EQ(in.poisson_ratio_slope, 2.15e-5);
}

// --- the powder material --------------------------------------------------------

TEST(PowderMaterial, DefaultsAreTheTableAndTheDerivation)
{
  const PowderMaterial   m;
  const NiAlDerivation &d = default_derivation();
  // tabulated, in SI (bitwise what the literals were)
  EXPECT_EQ(m.E(293.15), 183e9);
  EXPECT_EQ(m.E(1673.15), 150e9);
  EXPECT_EQ(m.poisson_ratio_0, 0.307);
  EXPECT_EQ(m.poisson_ratio_1, 2.15e-5);
  EXPECT_EQ(m.thermal_expansion, 11.5e-6);
  EXPECT_EQ(m.reference_temperature, 293.15);
  EXPECT_EQ(m.theoretical_density, 5910.0);
  EXPECT_EQ(m.gb_activation_enthalpy, 181.9e3);
  EXPECT_EQ(m.gb_width, 0.5e-9);
  EXPECT_EQ(m.bond_strength, 100e6);
  // derived: no published stand-ins (1.20e-29, 2.55e-5, 1.57, 145 deg) any more
  EXPECT_EQ(m.atomic_volume, d.atomic_volume);
  EXPECT_EQ(m.gb_diffusion_prefactor, d.gb_diffusion_prefactor);
  EXPECT_EQ(m.surface_energy, d.surface_energy);
  EXPECT_EQ(m.dihedral_angle, d.dihedral_angle_deg * M_PI / 180.0);
  EXPECT_EQ(m.activation_temperature, 955.5);
  EXPECT_NE(m.atomic_volume, 1.20e-29);
  EXPECT_NO_THROW(m.validate());
  // the derivation is a pure function of its inputs
  const NiAlDerivation again = derive();
  EXPECT_EQ(again.atomic_volume, d.atomic_volume);
  EXPECT_EQ(again.dihedral_angle_deg, d.dihedral_angle_deg);
}
