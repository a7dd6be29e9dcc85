// Unit tests of material/niai_material.h: every value that MODEL.md 5 derives is
// computed from its physical inputs and compared with the published one,
// with a tolerance stated from how MODEL.md rounds it; the formulas are
// checked with other inputs too, so that nothing can pass by being a
// constant.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/physical_constants.h"
#include "material/niai_material.h"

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

  constexpr double pi = hotpress::constants::pi;
} // namespace

// Tolerances: MODEL.md gives Omega, D'_0, D_0gb, gamma_s and Psi to three
// significant figures, i.e. to +-0.5 in the third digit (up to 0.42 % of
// 1.20); 1 % covers that rounding with margin and would catch any wrong
// factor. nu is given to two figures (0.34 +- 0.005); T_act to 1 degC.

TEST(NiAlMaterial, AtomicVolume)
{
  const auto d = derive_niai();
  EXPECT_TRUE(AgreesWithPublished(d.atomic_volume, 0.01));
  // (58.69 + 26.98) * 1.66e-27 / (2 * 5910)
  EXPECT_NEAR(d.atomic_volume.value, 85.67 * 1.66e-27 / 11820.0, 1e-35);
}

TEST(NiAlMaterial, LatticeParameterAndUnitCellAreConsistentWithTheDensity)
{
  const auto d = derive_niai();
  EXPECT_TRUE(AgreesWithPublished(d.lattice_parameter, 0.001)); // 2.887e-10 to 4 figures
  // Two atoms per B2 cell: V_u / 2 is the atomic volume from the density.
  EXPECT_NEAR(d.unit_cell_volume.value / 2.0 / d.atomic_volume.value, 1.0, 0.002);
}

TEST(NiAlMaterial, DebyeFrequencyAndPreFactors)
{
  const auto d = derive_niai();
  // nu_D agrees by construction of the default v_s (see niai_material.h).
  EXPECT_TRUE(AgreesWithPublished(d.debye_frequency, 0.01));
  EXPECT_TRUE(AgreesWithPublished(d.lattice_prefactor, 0.01));
  EXPECT_TRUE(AgreesWithPublished(d.gb_diffusion_prefactor, 0.01));
  // The chain itself: D'_0 = f nu_D lambda^2, D_0gb = D'_0 e^3.5.
  const double lambda = d.lattice_parameter.value;
  EXPECT_DOUBLE_EQ(d.lattice_prefactor.value, 0.727 * d.debye_frequency.value * lambda * lambda);
  EXPECT_DOUBLE_EQ(d.gb_diffusion_prefactor.value, d.lattice_prefactor.value * std::exp(3.5));
  // nu_D = v_s (3 * 2 / (4 pi lambda^3))^(1/3)
  EXPECT_NEAR(d.debye_frequency.value / (4.69e3 * std::cbrt(6.0 / (4.0 * pi * std::pow(lambda, 3)))), 1.0,
              1e-14);
  EXPECT_NEAR(d.debye_temperature.value, 6.62607015e-34 * d.debye_frequency.value / 1.380649e-23, 1e-9);
}

TEST(NiAlMaterial, DebyeFrequencyFromElasticWavesIsComputedIndependently)
{
  const auto d = derive_niai();
  // Isotropic NiAl at room temperature: E = 183 GPa, nu(293.15 K) = 0.3133.
  const double nu = 0.307 + 2.15e-5 * 293.15, E = 183e9, rho = 5910.0;
  const double vt = std::sqrt(E / (2 * (1 + nu) * rho));
  const double vl = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho));
  EXPECT_NEAR(d.transverse_sound_velocity.value, vt, 1e-9);
  EXPECT_NEAR(d.longitudinal_sound_velocity.value, vl, 1e-9);
  EXPECT_NEAR(3.0 / std::pow(d.debye_mean_sound_velocity.value, 3), 1 / std::pow(vl, 3) + 2 / std::pow(vt, 3),
              1e-22);
  // A Debye temperature of ~500 K (physically sensible for NiAl), and a
  // Debye frequency ~18 % below the published one: documented, not hidden.
  EXPECT_NEAR(d.debye_temperature_elastic.value, 500.0, 25.0);
  EXPECT_LT(d.debye_frequency_elastic.value, d.debye_frequency.value);
  EXPECT_FALSE(AgreesWithPublished(d.debye_frequency_elastic, 0.1));
  // The sound velocity the published nu_D implies lies between v_t and v_l.
  EXPECT_GT(d.implied_sound_velocity.value, vt);
  EXPECT_LT(d.implied_sound_velocity.value, vl);
  EXPECT_NEAR(d.implied_sound_velocity.value, 4.69e3, 5.0);

  // Switching the source to the elastic estimate propagates through the chain.
  NiAlInputs in;
  in.sound_velocity_source = SoundVelocitySource::debye_mean_from_elastic_moduli;
  const auto e             = derive_niai(in);
  EXPECT_DOUBLE_EQ(e.debye_frequency.value, d.debye_frequency_elastic.value);
  EXPECT_NEAR(e.gb_diffusion_prefactor.value / d.gb_diffusion_prefactor.value,
              d.debye_frequency_elastic.value / d.debye_frequency.value, 1e-12);
}

TEST(NiAlMaterial, SurfaceEnergyAndDihedralAngle)
{
  const auto d = derive_niai();
  EXPECT_TRUE(AgreesWithPublished(d.surface_energy, 0.01));
  EXPECT_TRUE(AgreesWithPublished(d.dihedral_angle, 0.01));
  EXPECT_NEAR(d.surface_energy.value, 52e9 * 2.5e-10 / (4 * pi * 0.66), 1e-12);
  EXPECT_NEAR(d.dihedral_angle.value, 2 * std::acos(0.94 / (2 * d.surface_energy.value)) * 180 / pi, 1e-10);

  // Limits of Young's balance: no grain boundary -> 180 deg; gamma_gb = 2 gamma_s -> 0.
  NiAlInputs in;
  in.grain_boundary_energy = 1e-12;
  EXPECT_NEAR(derive_niai(in).dihedral_angle.value, 180.0, 1e-9);
  in.grain_boundary_energy = 2.0 * d.surface_energy.value;
  EXPECT_NEAR(derive_niai(in).dihedral_angle.value, 0.0, 1e-5);
  in.grain_boundary_energy = 3.5;
  EXPECT_THROW(derive_niai(in), std::invalid_argument);
}

TEST(NiAlMaterial, PoissonRatioAndActivationTemperature)
{
  const auto d = derive_niai();
  EXPECT_NEAR(d.poisson_ratio_hot.value, 0.34, 0.005); // 0.34 to two figures
  EXPECT_NEAR(d.poisson_ratio_hot.value, 0.307 + 2.15e-5 * 1673.15, 1e-15);
  EXPECT_DOUBLE_EQ(poisson_ratio_niai(1673.15), 0.307 + 2.15e-5 * 1673.15);
  EXPECT_DOUBLE_EQ(poisson_ratio_niai(0.0), 0.307);

  // T_act = 1911/2 = 955.5 K = 682.35 degC; published 683 degC: within 1 K.
  EXPECT_DOUBLE_EQ(d.activation_temperature.value, 955.5);
  EXPECT_NEAR(d.activation_temperature.value, d.activation_temperature.published, 1.0);
  EXPECT_TRUE(Contains(d.activation_temperature.note, "682.35 degC"));
}

TEST(NiAlMaterial, GrainBoundaryDiffusionCorrelations)
{
  const auto d = derive_niai(); // bcc
  EXPECT_DOUBLE_EQ(d.brown_D0gb.value, 0.67e-3);
  EXPECT_DOUBLE_EQ(d.brown_dH_gb.value, 97.6 * 1911.0);
  EXPECT_DOUBLE_EQ(d.gust_D0gb.value, 1.84e-5);
  EXPECT_DOUBLE_EQ(d.gust_dH_gb.value, 86.7 * 1911.0);
  // Both first guesses of Delta H_gb fall in the reference's fitted range 150-250 kJ/mol.
  for (const double dH : {d.brown_dH_gb.value, d.gust_dH_gb.value})
    {
      EXPECT_GT(dH, 150e3);
      EXPECT_LT(dH, 250e3);
    }
  // (delta D)_0 is what is correlated: twice the width, half the D_0gb.
  NiAlInputs in;
  in.grain_boundary_width = 1.0e-9;
  EXPECT_DOUBLE_EQ(derive_niai(in).gust_D0gb.value, 0.5 * 1.84e-5);
}

TEST(NiAlMaterial, OtherStructuresUseTheirOwnLatticeData)
{
  NiAlInputs in;
  in.structure  = CrystalStructure::fcc;
  const auto f  = derive_niai(in);
  const double a = 4 * 1.25e-10 / std::sqrt(2.0);
  EXPECT_DOUBLE_EQ(f.lattice_parameter.value, a);
  EXPECT_DOUBLE_EQ(f.correlation_factor.value, 0.7815);
  EXPECT_NEAR(f.debye_frequency.value, 4.69e3 * std::cbrt(3 * 4 / (4 * pi * a * a * a)), 1.0);
  EXPECT_DOUBLE_EQ(f.brown_D0gb.value, 1.89e-5);
  EXPECT_DOUBLE_EQ(f.gust_dH_gb.value, 74.4 * 1911.0);
  EXPECT_FALSE(f.lattice_parameter.has_published()); // the published lambda is B2 NiAl's

  in.structure = CrystalStructure::sc;
  const auto s = derive_niai(in);
  EXPECT_DOUBLE_EQ(s.lattice_parameter.value, 2.5e-10);
  EXPECT_DOUBLE_EQ(s.correlation_factor.value, 0.653);
  EXPECT_TRUE(std::isnan(s.brown_D0gb.value)); // no sc row in the correlations
  EXPECT_TRUE(Contains(s.brown_D0gb.note, "no correlation"));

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
  const auto base = derive_niai();
  const auto d    = derive_niai(in);
  EXPECT_DOUBLE_EQ(d.atomic_volume.value, 0.5 * base.atomic_volume.value);
  EXPECT_DOUBLE_EQ(d.surface_energy.value, 2 * base.surface_energy.value);
  EXPECT_DOUBLE_EQ(d.activation_temperature.value, 1000.0);
  EXPECT_DOUBLE_EQ(d.gb_diffusion_prefactor.value, d.lattice_prefactor.value);
}

TEST(NiAlMaterial, InvalidInputsAreNamed)
{
  const auto message = [](NiAlInputs in) {
    try
      {
        derive_niai(in);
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
  const auto        d      = derive_niai();
  const std::string report = derivation_report(d);
  const auto        values = d.values();
  EXPECT_GE(values.size(), 17u);
  for (const auto &v : values)
    {
      EXPECT_TRUE(Contains(report, v.symbol + " ")) << v.symbol;
      EXPECT_TRUE(Contains(report, v.formula)) << v.symbol;
      EXPECT_TRUE(Contains(report, v.name)) << v.symbol;
      EXPECT_TRUE(std::isfinite(v.value)) << v.symbol;
    }
  for (const std::string symbol : {"Omega", "lambda", "nu_D", "D'_0", "D_0gb", "gamma_s", "Psi", "nu(T)", "T_act"})
    EXPECT_TRUE(Contains(report, "\n" + symbol + " ")) << symbol;
  EXPECT_TRUE(Contains(report, "published"));
  EXPECT_TRUE(Contains(report, "7.69e-07"));
  EXPECT_TRUE(Contains(report, "2.55e-05"));
  EXPECT_TRUE(Contains(report, "-18.")); // the elastic-wave nu_D's difference is shown
  EXPECT_TRUE(Contains(report, "m^2/s"));
}
