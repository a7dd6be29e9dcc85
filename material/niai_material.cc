#include "material/niai_material.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/units.h"

namespace hotpress::material
{
  namespace
  {
    /// Planck constant h [J s] (SI 2019 definition, exact); for theta_D = h nu_D / k_B.
    constexpr double planck = 6.62607015e-34;

    constexpr double nan = std::numeric_limits<double>::quiet_NaN();

    std::string fmt(const double v, const int digits = 4)
    {
      if (!std::isfinite(v))
        return "n/a";
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*g", digits, v);
      return buf;
    }

    void require(const bool ok, const std::string &entry, const double value, const std::string &range)
    {
      if (!ok)
        throw std::invalid_argument("NiAl material inputs: " + entry + " = " + fmt(value, 6) +
                                    " is outside its range " + range);
    }

    DerivedValue make(std::string symbol, std::string name, std::string unit, std::string formula,
                      const double value, const double published, std::string inputs,
                      std::string note = "")
    {
      DerivedValue v;
      v.symbol      = std::move(symbol);
      v.name        = std::move(name);
      v.unit        = std::move(unit);
      v.formula     = std::move(formula);
      v.value       = value;
      v.published   = published;
      v.inputs_text = std::move(inputs);
      v.note        = std::move(note);
      return v;
    }
  } // namespace

  // ---------------------------------------------------------------------------
  // Lattice data

  std::string to_string(const CrystalStructure s)
  {
    switch (s)
      {
        case CrystalStructure::fcc:
          return "fcc";
        case CrystalStructure::bcc:
          return "bcc";
        case CrystalStructure::sc:
          return "sc";
        case CrystalStructure::diamond:
          return "diamond";
      }
    return "?";
  }

  double correlation_factor(const CrystalStructure s)
  {
    // Compaan & Haven, Trans. Faraday Soc. 52 (1956) 786 (vacancy mechanism).
    switch (s)
      {
        case CrystalStructure::fcc:
          return 0.7815;
        case CrystalStructure::bcc:
          return 0.727;
        case CrystalStructure::sc:
          return 0.653;
        case CrystalStructure::diamond:
          return 0.5;
      }
    return nan;
  }

  int coordination_number(const CrystalStructure s)
  {
    switch (s)
      {
        case CrystalStructure::fcc:
          return 12;
        case CrystalStructure::bcc:
          return 8;
        case CrystalStructure::sc:
          return 6;
        case CrystalStructure::diamond:
          return 4;
      }
    return 0;
  }

  int atoms_per_unit_cell(const CrystalStructure s)
  {
    switch (s)
      {
        case CrystalStructure::fcc:
          return 4;
        case CrystalStructure::bcc:
          return 2;
        case CrystalStructure::sc:
          return 1;
        case CrystalStructure::diamond:
          return 8;
      }
    return 0;
  }

  double lattice_parameter_from_atomic_radius(const CrystalStructure s, const double r)
  {
    // Touching spheres along the close-packed direction of each cubic cell.
    switch (s)
      {
        case CrystalStructure::fcc:
          return 4.0 * r / std::sqrt(2.0); // face diagonal a sqrt 2 = 4 r
        case CrystalStructure::bcc:
          return 4.0 * r / std::sqrt(3.0); // body diagonal a sqrt 3 = 4 r
        case CrystalStructure::sc:
          return 2.0 * r; // edge a = 2 r
        case CrystalStructure::diamond:
          return 8.0 * r / std::sqrt(3.0); // bond a sqrt(3)/4 = 2 r
      }
    return nan;
  }

  const std::array<GbDiffusionCorrelation, 3> &gb_diffusion_correlations()
  {
    // docs/model.md section 5 (Brown 1963, Gust 1985), D_0gb for delta_gb = 0.5 nm.
    static const std::array<GbDiffusionCorrelation, 3> table = {{
      {"fcc", 1.89e-5, 83.0, 1.94e-5, 74.4},
      {"bcc", 0.67e-3, 97.6, 1.84e-5, 86.7},
      {"hcp", 0.55e-4, 89.8, 1.94e-5, 85.4},
    }};
    return table;
  }

  // ---------------------------------------------------------------------------
  // The derivation: numbers only

  NiAlDerivation derive(const NiAlInputs &in)
  {
    using std::isfinite;
    const auto positive = [](const double v) { return isfinite(v) && v > 0.0; };
    require(positive(in.atomic_mass_Ni_u), "atomic_mass_Ni_u", in.atomic_mass_Ni_u, "(0, inf) u");
    require(positive(in.atomic_mass_Al_u), "atomic_mass_Al_u", in.atomic_mass_Al_u, "(0, inf) u");
    require(positive(in.atomic_mass_unit), "atomic_mass_unit", in.atomic_mass_unit, "(0, inf) kg");
    require(positive(in.theoretical_density), "theoretical_density", in.theoretical_density,
            "(0, inf) kg/m^3");
    require(positive(in.atomic_radius), "atomic_radius", in.atomic_radius, "(0, inf) m");
    require(positive(in.sound_velocity), "sound_velocity", in.sound_velocity, "(0, inf) m/s");
    require(positive(in.sound_young_modulus), "sound_young_modulus", in.sound_young_modulus,
            "(0, inf) Pa");
    require(positive(in.sound_temperature), "sound_temperature", in.sound_temperature, "(0, inf) K");
    require(isfinite(in.activation_entropy_over_R), "activation_entropy_over_R",
            in.activation_entropy_over_R, "(finite)");
    require(positive(in.grain_boundary_width), "grain_boundary_width", in.grain_boundary_width,
            "(0, inf) m");
    require(positive(in.shear_modulus), "shear_modulus", in.shear_modulus, "(0, inf) Pa");
    require(positive(in.burgers_vector), "burgers_vector", in.burgers_vector, "(0, inf) m");
    require(isfinite(in.poisson_ratio) && in.poisson_ratio > -1.0 && in.poisson_ratio < 0.5,
            "poisson_ratio", in.poisson_ratio, "(-1, 0.5)");
    require(positive(in.grain_boundary_energy), "grain_boundary_energy", in.grain_boundary_energy,
            "(0, inf) J/m^2");
    require(positive(in.melting_temperature), "melting_temperature", in.melting_temperature,
            "(0, inf) K");
    require(positive(in.poisson_check_temperature), "poisson_check_temperature",
            in.poisson_check_temperature, "(0, inf) K");
    const double nu_sound = in.poisson_ratio_at_0K + in.poisson_ratio_slope * in.sound_temperature;
    require(isfinite(nu_sound) && nu_sound > -1.0 && nu_sound < 0.5,
            "poisson_ratio_at_0K + poisson_ratio_slope * sound_temperature", nu_sound, "(-1, 0.5)");

    const double pi = constants::pi;
    const double kB = constants::boltzmann;
    const CrystalStructure st = in.structure;
    NiAlDerivation d;

    // Omega = (m_Ni + m_Al)/(2 rho_theo): one formula unit NiAl holds two atoms.
    const double m_Ni = in.atomic_mass_Ni_u * in.atomic_mass_unit;
    const double m_Al = in.atomic_mass_Al_u * in.atomic_mass_unit;
    d.atomic_volume   = (m_Ni + m_Al) / (2.0 * in.theoretical_density);

    // Lattice parameter from the atomic radius; the unit cell of the Debye
    // model is the cubic cell, N_a atoms in V_u = lambda^3.
    const double lambda = lattice_parameter_from_atomic_radius(st, in.atomic_radius);
    d.lattice_parameter = lambda;
    d.atoms_per_cell    = atoms_per_unit_cell(st);
    d.unit_cell_volume  = lambda * lambda * lambda;
    // Debye wave number k_D = (6 pi^2 n)^(1/3) in frequency form: nu_D = v_s (3 n/(4 pi))^(1/3).
    const double geometry = std::cbrt(3.0 * d.atoms_per_cell / (4.0 * pi * d.unit_cell_volume)); // [1/m]

    // Cross-check: sound velocities of isotropic NiAl from E, nu(T), rho.
    const double E_s = in.sound_young_modulus;
    const double rho = in.theoretical_density;
    const double G_s = E_s / (2.0 * (1.0 + nu_sound));                                       // shear modulus
    const double M_s = E_s * (1.0 - nu_sound) / ((1.0 + nu_sound) * (1.0 - 2.0 * nu_sound)); // P-wave modulus
    const double v_l = std::sqrt(M_s / rho);
    const double v_t = std::sqrt(G_s / rho);
    // Debye mean: the one velocity with the same low-frequency mode density,
    // 3/v_m^3 = 1/v_l^3 + 2/v_t^3.
    const double v_m = std::cbrt(3.0 / (1.0 / (v_l * v_l * v_l) + 2.0 / (v_t * v_t * v_t)));
    d.sound_poisson_ratio         = nu_sound;
    d.longitudinal_sound_velocity = v_l;
    d.transverse_sound_velocity   = v_t;
    d.debye_mean_sound_velocity   = v_m;
    d.debye_frequency_elastic     = v_m * geometry;
    d.debye_temperature_elastic   = planck * d.debye_frequency_elastic / kB;
    d.implied_sound_velocity      = niai_published.debye_frequency.value / geometry;

    // The Debye frequency used in the model: nu_D = v_s (3 N_a / (4 pi V_u))^(1/3).
    d.sound_velocity    = in.sound_velocity_source == SoundVelocitySource::given ? in.sound_velocity : v_m;
    d.debye_frequency   = d.sound_velocity * geometry;
    d.debye_temperature = planck * d.debye_frequency / kB;

    // D'_0 = f nu_D lambda^2; D_0gb = D'_0 exp(Delta S/R).
    d.correlation_factor     = correlation_factor(st);
    d.lattice_prefactor      = d.correlation_factor * d.debye_frequency * lambda * lambda;
    d.gb_diffusion_prefactor = d.lattice_prefactor * std::exp(in.activation_entropy_over_R);

    // gamma_s >= G b / (4 pi (1 - nu)) (the energy of the dislocation-core
    // estimate; docs/model.md section 5 uses it as the value).
    const double gamma_s = in.shear_modulus * in.burgers_vector / (4.0 * pi * (1.0 - in.poisson_ratio));
    d.surface_energy     = gamma_s;

    // Psi = 2 arccos(gamma_gb / (2 gamma_s)) (Young's force balance at the neck root).
    const double ratio = in.grain_boundary_energy / (2.0 * gamma_s);
    if (!(ratio <= 1.0))
      throw std::invalid_argument("NiAl material inputs: grain_boundary_energy = " +
                                  fmt(in.grain_boundary_energy, 6) + " J/m^2 exceeds 2 gamma_s = " +
                                  fmt(2.0 * gamma_s, 6) + " J/m^2: no dihedral angle exists");
    d.dihedral_angle_deg = 2.0 * std::acos(ratio) * 180.0 / pi;

    // nu(T) = a + b T at the check temperature.
    d.poisson_ratio_hot = in.poisson_ratio_at_0K + in.poisson_ratio_slope * in.poisson_check_temperature;

    // T_act = T_m / 2.
    d.activation_temperature = 0.5 * in.melting_temperature;

    // Correlations of GB self-diffusion with T_m, for the structure.
    const GbDiffusionCorrelation *row = nullptr;
    for (const auto &r : gb_diffusion_correlations())
      if (to_string(st) == r.structure)
        row = &r;
    const double width_scale = gb_correlation_width / in.grain_boundary_width; // (delta D)_0 fixed
    d.brown_D0gb  = row ? row->brown_D0gb * width_scale : nan;
    d.brown_dH_gb = row ? row->brown_dH_per_Tm * in.melting_temperature : nan;
    d.gust_D0gb   = row ? row->gust_D0gb * width_scale : nan;
    d.gust_dH_gb  = row ? row->gust_dH_per_Tm * in.melting_temperature : nan;
    return d;
  }

  const NiAlDerivation &default_derivation()
  {
    static const NiAlDerivation d = derive(NiAlInputs{});
    return d;
  }

  // ---------------------------------------------------------------------------
  // The report: text only

  std::vector<DerivedValue> report_values(const NiAlInputs &in, const NiAlDerivation &d)
  {
    const double R  = constants::gas_constant;
    const double kB = constants::boltzmann;
    const CrystalStructure st  = in.structure;
    const NiAlPublished   &pub = niai_published;
    const std::string      N_a = std::to_string(d.atoms_per_cell);
    const double           lambda = d.lattice_parameter, V_u = d.unit_cell_volume;
    const double           v_l = d.longitudinal_sound_velocity, v_t = d.transverse_sound_velocity,
                 v_m = d.debye_mean_sound_velocity;
    const std::string h_kB = "h = " + fmt(planck, 9) + " J s, k_B = " + fmt(kB, 7) + " J/K";
    std::vector<DerivedValue> v;

    v.push_back(make("Omega", "mean atomic volume", "m^3", "(m_Ni + m_Al) / (2 rho_theo)", d.atomic_volume,
                     pub.atomic_volume.value,
                     "m_Ni = " + fmt(in.atomic_mass_Ni_u) + " u, m_Al = " + fmt(in.atomic_mass_Al_u) +
                       " u, u = " + fmt(in.atomic_mass_unit) + " kg, rho_theo = " +
                       fmt(in.theoretical_density) + " kg/m^3"));

    const std::string lattice_formula =
      st == CrystalStructure::fcc ? "4 r_at / sqrt(2) (fcc)"
      : st == CrystalStructure::bcc ? "4 r_at / sqrt(3) (bcc)"
      : st == CrystalStructure::sc  ? "2 r_at (sc)"
                                    : "8 r_at / sqrt(3) (diamond)";
    v.push_back(make("lambda", "lattice parameter", "m", lattice_formula, lambda,
                     st == CrystalStructure::bcc ? pub.lattice_parameter.value : nan,
                     "r_at = " + fmt(in.atomic_radius) + " m, structure " + to_string(st),
                     st == CrystalStructure::bcc
                       ? "B2 NiAl taken as its bcc lattice (published: measured a of NiAl)"
                       : ""));
    v.push_back(make("V_u", "unit-cell volume (with N_a atoms)", "m^3", "lambda^3", V_u, nan,
                     "lambda = " + fmt(lambda) + " m; N_a = " + N_a + " atoms per cubic " + to_string(st) +
                       " cell",
                     "V_u / N_a = " + fmt(V_u / d.atoms_per_cell) + " m^3 per atom (compare Omega = " +
                       fmt(d.atomic_volume) + " m^3)"));

    const bool given = in.sound_velocity_source == SoundVelocitySource::given;
    v.push_back(make("v_s", "mean sound velocity used in nu_D", "m/s",
                     given ? "given (NiAlInputs::sound_velocity)" : "v_m (Debye mean from E, nu, rho)",
                     d.sound_velocity, nan,
                     given ? "v_s = " + fmt(in.sound_velocity) + " m/s" : "v_m = " + fmt(v_m) + " m/s",
                     given ? "default: implied by the reference's nu_D = 1.27e13 Hz (N_a = 2, V_u = lambda^3); "
                             "the Debye mean from elastic moduli is v_m = " + fmt(v_m) + " m/s"
                           : ""));
    v.push_back(make("nu_D", "Debye frequency", "Hz", "v_s (3 N_a / (4 pi V_u))^(1/3)", d.debye_frequency,
                     pub.debye_frequency.value,
                     "v_s = " + fmt(d.sound_velocity) + " m/s, N_a = " + N_a + ", V_u = " + fmt(V_u) + " m^3",
                     given ? "agreement by construction of the default v_s (not an independent check)" : ""));
    v.push_back(make("theta_D", "Debye temperature equivalent of nu_D", "K", "h nu_D / k_B",
                     d.debye_temperature, nan, "nu_D = " + fmt(d.debye_frequency) + " Hz, " + h_kB));

    const int Z = coordination_number(st);
    v.push_back(make("f", "correlation factor", "-", "tabulated for " + to_string(st) + " (approx. 1 - 2/Z)",
                     d.correlation_factor, nan, "structure " + to_string(st) + ", Z = " + std::to_string(Z),
                     "1 - 2/Z = " + fmt(1.0 - 2.0 / Z, 3) + " (Compaan & Haven 1956)"));
    v.push_back(make("D'_0", "pre-exponential factor (lattice)", "m^2/s", "f nu_D lambda^2",
                     d.lattice_prefactor, pub.lattice_prefactor.value,
                     "f = " + fmt(d.correlation_factor) + ", nu_D = " + fmt(d.debye_frequency) +
                       " Hz, lambda = " + fmt(lambda) + " m"));
    v.push_back(make("D_0gb", "pre-exponential factor of GB diffusion", "m^2/s", "D'_0 exp(Delta S / R)",
                     d.gb_diffusion_prefactor, pub.gb_diffusion_prefactor.value,
                     "D'_0 = " + fmt(d.lattice_prefactor) + " m^2/s, Delta S = " +
                       fmt(in.activation_entropy_over_R) + " R (R = " + fmt(R, 10) + " J/(mol K))"));
    v.push_back(make("gamma_s", "surface energy", "J/m^2", "G b / (4 pi (1 - nu))", d.surface_energy,
                     pub.surface_energy.value,
                     "G = " + fmt(units::to_GPa(in.shear_modulus)) + " GPa, b = " + fmt(in.burgers_vector) +
                       " m, nu = " + fmt(in.poisson_ratio),
                     "a lower bound (gamma_s >=); measured/simulated average for NiAl surfaces: 1.53 J/m^2"));
    v.push_back(make("Psi", "dihedral angle", "deg", "2 arccos(gamma_gb / (2 gamma_s))", d.dihedral_angle_deg,
                     pub.dihedral_angle.value,
                     "gamma_gb = " + fmt(in.grain_boundary_energy) + " J/m^2, gamma_s = " +
                       fmt(d.surface_energy) + " J/m^2"));
    v.push_back(make("nu(T)", "Poisson's ratio at " + fmt(in.poisson_check_temperature, 6) + " K", "-",
                     "a + b T", d.poisson_ratio_hot, niai.poisson_ratio_hot.value,
                     "a = " + fmt(in.poisson_ratio_at_0K) + ", b = " + fmt(in.poisson_ratio_slope) +
                       " 1/K, T = " + fmt(in.poisson_check_temperature, 6) + " K",
                     "the published 0.34 is this law rounded to 2 figures; gamma_s uses nu = " +
                       fmt(in.poisson_ratio)));

    const double T_act   = d.activation_temperature;
    const double T_act_C = units::kelvin_to_celsius(T_act);
    const double pub_T_act_C = pub.activation_temperature.value;
    v.push_back(make("T_act", "activation temperature of sintering", "K", "T_m / 2", T_act,
                     units::celsius_to_kelvin(pub_T_act_C), "T_m = " + fmt(in.melting_temperature, 6) + " K",
                     "= " + fmt(T_act_C, 6) + " degC, which rounds to " + fmt(std::round(T_act_C), 6) +
                       " degC; the published " + fmt(pub_T_act_C) + " degC (" +
                       fmt(units::celsius_to_kelvin(pub_T_act_C), 6) + " K) differs by " +
                       fmt(units::celsius_to_kelvin(pub_T_act_C) - T_act, 3) + " K (it is T_m/2 for T_m = " +
                       fmt(2.0 * units::celsius_to_kelvin(pub_T_act_C), 6) + " K, or the half rounded up)"));

    const GbDiffusionCorrelation *row = nullptr;
    for (const auto &r : gb_diffusion_correlations())
      if (to_string(st) == r.structure)
        row = &r;
    const std::string no_row = row ? "" : "no correlation row for " + to_string(st) + " (fcc, bcc, hcp only)";
    const std::string width_text = "delta_gb = " + fmt(in.grain_boundary_width) + " m (table for 0.5 nm)";
    const std::string T_m_text   = "T_m = " + fmt(in.melting_temperature, 6) + " K";
    const std::string D0_formula = "table(" + to_string(st) + ") * 0.5 nm / delta_gb";
    const auto dH_formula = [&](const double per_Tm) {
      return (row ? fmt(per_Tm) : std::string("?")) + " T_m";
    };
    v.push_back(make("D_0gb,Brown", "Brown 1963 first guess of D_0gb", "m^2/s", D0_formula, d.brown_D0gb, nan,
                     width_text, no_row));
    v.push_back(make("dH_gb,Brown", "Brown 1963 first guess of Delta H_gb", "J/mol",
                     dH_formula(row ? row->brown_dH_per_Tm : nan), d.brown_dH_gb, nan, T_m_text, no_row));
    v.push_back(make("D_0gb,Gust", "Gust 1985 first guess of D_0gb", "m^2/s", D0_formula, d.gust_D0gb, nan,
                     width_text, no_row));
    v.push_back(make("dH_gb,Gust", "Gust 1985 first guess of Delta H_gb", "J/mol",
                     dH_formula(row ? row->gust_dH_per_Tm : nan), d.gust_dH_gb, nan, T_m_text, no_row));

    // Cross-check of the Debye frequency from elastic waves.
    const std::string elastic_inputs = "E = " + fmt(units::to_GPa(in.sound_young_modulus)) + " GPa, nu = nu(" +
                                       fmt(in.sound_temperature, 6) + " K) = " + fmt(d.sound_poisson_ratio) +
                                       ", rho = " + fmt(in.theoretical_density) + " kg/m^3";
    v.push_back(make("v_l", "longitudinal sound velocity (isotropic)", "m/s",
                     "sqrt(E (1 - nu) / ((1 + nu)(1 - 2 nu) rho))", v_l, nan, elastic_inputs));
    v.push_back(make("v_t", "transverse sound velocity (isotropic)", "m/s", "sqrt(E / (2 (1 + nu) rho))", v_t,
                     nan, elastic_inputs));
    v.push_back(make("v_m", "Debye mean sound velocity", "m/s", "[(1/v_l^3 + 2/v_t^3) / 3]^(-1/3)", v_m, nan,
                     "v_l = " + fmt(v_l) + " m/s, v_t = " + fmt(v_t) + " m/s"));
    v.push_back(make("nu_D,el", "Debye frequency from elastic waves", "Hz", "v_m (3 N_a / (4 pi V_u))^(1/3)",
                     d.debye_frequency_elastic, pub.debye_frequency.value,
                     "v_m = " + fmt(v_m) + " m/s, N_a = " + N_a + ", V_u = " + fmt(V_u) + " m^3",
                     "independent estimate; the published nu_D is not reproduced by a Debye-model velocity"));
    v.push_back(make("theta_D,el", "Debye temperature from elastic waves", "K", "h nu_D,el / k_B",
                     d.debye_temperature_elastic, nan,
                     "nu_D,el = " + fmt(d.debye_frequency_elastic) + " Hz, " + h_kB));
    const double v_implied = d.implied_sound_velocity;
    v.push_back(make("v_s,impl", "sound velocity implied by the published nu_D", "m/s",
                     "nu_D,published / (3 N_a / (4 pi V_u))^(1/3)", v_implied, nan,
                     "nu_D,published = " + fmt(pub.debye_frequency.value) + " Hz, N_a = " + N_a + ", V_u = " +
                       fmt(V_u) + " m^3",
                     "v_s,impl / v_m = " + fmt(v_implied / v_m, 3) +
                       (v_implied > v_t && v_implied < v_l ? "; it lies between v_t and v_l" : "")));
    return v;
  }

  std::string report(const NiAlInputs &inputs, const NiAlDerivation &derivation)
  {
    const auto values = report_values(inputs, derivation);
    std::size_t w_sym = 6, w_val = 10, w_unit = 4, w_pub = 9;
    for (const auto &v : values)
      {
        w_sym  = std::max(w_sym, v.symbol.size());
        w_val  = std::max(w_val, fmt(v.value).size());
        w_unit = std::max(w_unit, v.unit.size());
        w_pub  = std::max(w_pub, fmt(v.published).size());
      }
    const auto pad = [](const std::string &s, const std::size_t w) {
      return s.size() >= w ? s : s + std::string(w - s.size(), ' ');
    };
    const auto rpad = [](const std::string &s, const std::size_t w) {
      return s.size() >= w ? s : std::string(w - s.size(), ' ') + s;
    };
    const std::string indent(w_sym + 2, ' ');

    std::ostringstream out;
    out << "NiAl material data derived from physical inputs (docs/model.md section 5)\n"
        << "structure " << to_string(inputs.structure) << ", Debye velocity "
        << (inputs.sound_velocity_source == SoundVelocitySource::given ? "given" : "from elastic moduli")
        << "; rel. diff = (computed - published) / published\n\n";
    out << pad("symbol", w_sym) << "  " << rpad("computed", w_val) << " " << pad("unit", w_unit) << "  "
        << rpad("published", w_pub) << "  " << rpad("rel. diff", 9) << "  name\n";
    bool cross_check_header = false;
    for (const auto &v : values)
      {
        if (!cross_check_header && v.symbol == "v_l")
          {
            out << "\ncross-check of the Debye frequency from elastic waves:\n";
            cross_check_header = true;
          }
        std::string diff = "-";
        if (v.has_published() && std::isfinite(v.value))
          {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%+.2f %%", 100.0 * v.relative_difference());
            diff = buf;
          }
        out << pad(v.symbol, w_sym) << "  " << rpad(fmt(v.value), w_val) << " " << pad(v.unit, w_unit)
            << "  " << rpad(v.has_published() ? fmt(v.published) : "-", w_pub) << "  " << rpad(diff, 9)
            << "  " << v.name << "\n";
        out << indent << "= " << v.formula << "\n";
        if (!v.inputs_text.empty())
          out << indent << "with " << v.inputs_text << "\n";
        if (!v.note.empty())
          out << indent << "note: " << v.note << "\n";
      }

    // The tabulated data (the defaults of the inputs above), each with its source.
    const auto rows = niai.rows();
    std::size_t w_row_sym = 0, w_row_val = 0;
    for (const Datum *r : rows)
      {
        w_row_sym = std::max(w_row_sym, std::string(r->symbol).size());
        w_row_val = std::max(w_row_val, std::string(r->text).size() + 1 + std::string(r->unit).size());
      }
    out << "\ntabulated NiAl data (material/niai_data.h; the defaults of the inputs above):\n";
    for (const Datum *r : rows)
      out << pad(r->symbol, w_row_sym) << "  " << pad(std::string(r->text) + " " + r->unit, w_row_val) << "  "
          << r->source << "\n";
    return out.str();
  }
} // namespace hotpress::material
