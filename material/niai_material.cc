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

    // Published values of the reference study (MODEL.md 5), for comparison only:
    // nothing below is computed from them except the implied sound velocity,
    // which is labelled as such.
    constexpr double published_atomic_volume   = 1.20e-29; // m^3
    constexpr double published_lattice        = 2.887e-10; // m
    constexpr double published_debye_frequency = 1.27e13;  // Hz
    constexpr double published_lattice_prefactor = 7.69e-7; // m^2/s
    constexpr double published_D0gb            = 2.55e-5;  // m^2/s
    constexpr double published_surface_energy  = 1.57;     // J/m^2
    constexpr double published_dihedral_angle  = 145.0;    // deg
    constexpr double published_poisson_hot     = 0.34;     // at 1400 degC
    constexpr double published_T_act_C         = 683.0;    // degC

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
    // MODEL.md 5 (Brown 1963, Gust 1985), D_0gb for delta_gb = 0.5 nm.
    static const std::array<GbDiffusionCorrelation, 3> table = {{
      {"fcc", 1.89e-5, 83.0, 1.94e-5, 74.4},
      {"bcc", 0.67e-3, 97.6, 1.84e-5, 86.7},
      {"hcp", 0.55e-4, 89.8, 1.94e-5, 85.4},
    }};
    return table;
  }

  double poisson_ratio_niai(const double T_K)
  {
    return niai_poisson_ratio_at_0K + niai_poisson_ratio_slope_K * T_K;
  }

  // ---------------------------------------------------------------------------
  // The derivation

  NiAlDerivation derive_niai(const NiAlInputs &in)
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
    const double R  = constants::gas_constant;
    const double kB = constants::boltzmann;
    const CrystalStructure st = in.structure;
    NiAlDerivation d;
    d.inputs = in;

    // Omega = (m_Ni + m_Al)/(2 rho_theo): one formula unit NiAl holds two atoms.
    const double m_Ni  = in.atomic_mass_Ni_u * in.atomic_mass_unit;
    const double m_Al  = in.atomic_mass_Al_u * in.atomic_mass_unit;
    const double Omega = (m_Ni + m_Al) / (2.0 * in.theoretical_density);
    d.atomic_volume =
      make("Omega", "mean atomic volume", "m^3", "(m_Ni + m_Al) / (2 rho_theo)", Omega,
           published_atomic_volume,
           "m_Ni = " + fmt(in.atomic_mass_Ni_u) + " u, m_Al = " + fmt(in.atomic_mass_Al_u) +
             " u, u = " + fmt(in.atomic_mass_unit) + " kg, rho_theo = " +
             fmt(in.theoretical_density) + " kg/m^3");

    // Lattice parameter from the atomic radius.
    const double lambda = lattice_parameter_from_atomic_radius(st, in.atomic_radius);
    const std::string lattice_formula =
      st == CrystalStructure::fcc ? "4 r_at / sqrt(2) (fcc)"
      : st == CrystalStructure::bcc ? "4 r_at / sqrt(3) (bcc)"
      : st == CrystalStructure::sc  ? "2 r_at (sc)"
                                    : "8 r_at / sqrt(3) (diamond)";
    d.lattice_parameter =
      make("lambda", "lattice parameter", "m", lattice_formula, lambda,
           st == CrystalStructure::bcc ? published_lattice : nan,
           "r_at = " + fmt(in.atomic_radius) + " m, structure " + to_string(st),
           st == CrystalStructure::bcc ? "B2 NiAl taken as its bcc lattice (published: measured a of NiAl)"
                                       : "");

    // Unit cell of the Debye model: the cubic cell, N_a atoms in V_u = lambda^3.
    const int    N_a = atoms_per_unit_cell(st);
    const double V_u = lambda * lambda * lambda;
    d.unit_cell_volume =
      make("V_u", "unit-cell volume (with N_a atoms)", "m^3", "lambda^3", V_u, nan,
           "lambda = " + fmt(lambda) + " m; N_a = " + std::to_string(N_a) + " atoms per cubic " +
             to_string(st) + " cell",
           "V_u / N_a = " + fmt(V_u / N_a) + " m^3 per atom (compare Omega = " + fmt(Omega) + " m^3)");
    // Debye wave number k_D = (6 pi^2 n)^(1/3) in frequency form: nu_D = v_s (3 n/(4 pi))^(1/3).
    const double geometry = std::cbrt(3.0 * N_a / (4.0 * pi * V_u)); // [1/m]

    // Cross-check: sound velocities of isotropic NiAl from E, nu(T), rho.
    const double E_s   = in.sound_young_modulus;
    const double rho   = in.theoretical_density;
    const double G_s   = E_s / (2.0 * (1.0 + nu_sound));                         // shear modulus
    const double M_s   = E_s * (1.0 - nu_sound) / ((1.0 + nu_sound) * (1.0 - 2.0 * nu_sound)); // P-wave modulus
    const double v_l   = std::sqrt(M_s / rho);
    const double v_t   = std::sqrt(G_s / rho);
    // Debye mean: the one velocity with the same low-frequency mode density,
    // 3/v_m^3 = 1/v_l^3 + 2/v_t^3.
    const double v_m   = std::cbrt(3.0 / (1.0 / (v_l * v_l * v_l) + 2.0 / (v_t * v_t * v_t)));
    const std::string elastic_inputs =
      "E = " + fmt(units::to_GPa(E_s)) + " GPa, nu = nu(" + fmt(in.sound_temperature, 6) + " K) = " +
      fmt(nu_sound) + ", rho = " + fmt(rho) + " kg/m^3";
    d.longitudinal_sound_velocity =
      make("v_l", "longitudinal sound velocity (isotropic)", "m/s",
           "sqrt(E (1 - nu) / ((1 + nu)(1 - 2 nu) rho))", v_l, nan, elastic_inputs);
    d.transverse_sound_velocity = make("v_t", "transverse sound velocity (isotropic)", "m/s",
                                       "sqrt(E / (2 (1 + nu) rho))", v_t, nan, elastic_inputs);
    d.debye_mean_sound_velocity =
      make("v_m", "Debye mean sound velocity", "m/s", "[(1/v_l^3 + 2/v_t^3) / 3]^(-1/3)", v_m, nan,
           "v_l = " + fmt(v_l) + " m/s, v_t = " + fmt(v_t) + " m/s");
    const double nu_D_el = v_m * geometry;
    d.debye_frequency_elastic =
      make("nu_D,el", "Debye frequency from elastic waves", "Hz",
           "v_m (3 N_a / (4 pi V_u))^(1/3)", nu_D_el, published_debye_frequency,
           "v_m = " + fmt(v_m) + " m/s, N_a = " + std::to_string(N_a) + ", V_u = " + fmt(V_u) + " m^3",
           "independent estimate; the published nu_D is not reproduced by a Debye-model velocity");
    d.debye_temperature_elastic = make("theta_D,el", "Debye temperature from elastic waves", "K",
                                       "h nu_D,el / k_B", planck * nu_D_el / kB, nan,
                                       "nu_D,el = " + fmt(nu_D_el) + " Hz, h = " + fmt(planck, 9) +
                                         " J s, k_B = " + fmt(kB, 7) + " J/K");
    const double v_implied = published_debye_frequency / geometry;
    d.implied_sound_velocity =
      make("v_s,impl", "sound velocity implied by the published nu_D", "m/s",
           "nu_D,published / (3 N_a / (4 pi V_u))^(1/3)", v_implied, nan,
           "nu_D,published = " + fmt(published_debye_frequency) + " Hz, N_a = " + std::to_string(N_a) +
             ", V_u = " + fmt(V_u) + " m^3",
           "v_s,impl / v_m = " + fmt(v_implied / v_m, 3) +
             (v_implied > v_t && v_implied < v_l ? "; it lies between v_t and v_l" : ""));

    // The Debye frequency used in the model.
    const bool   given = in.sound_velocity_source == SoundVelocitySource::given;
    const double v_s   = given ? in.sound_velocity : v_m;
    d.sound_velocity =
      make("v_s", "mean sound velocity used in nu_D", "m/s",
           given ? "given (NiAlInputs::sound_velocity)" : "v_m (Debye mean from E, nu, rho)", v_s, nan,
           given ? "v_s = " + fmt(in.sound_velocity) + " m/s" : "v_m = " + fmt(v_m) + " m/s",
           given ? "default: implied by the reference's nu_D = 1.27e13 Hz (N_a = 2, V_u = lambda^3); "
                   "the Debye mean from elastic moduli is v_m = " + fmt(v_m) + " m/s"
                 : "");
    const double nu_D = v_s * geometry;
    d.debye_frequency =
      make("nu_D", "Debye frequency", "Hz", "v_s (3 N_a / (4 pi V_u))^(1/3)", nu_D,
           published_debye_frequency,
           "v_s = " + fmt(v_s) + " m/s, N_a = " + std::to_string(N_a) + ", V_u = " + fmt(V_u) + " m^3",
           given ? "agreement by construction of the default v_s (not an independent check)" : "");
    d.debye_temperature = make("theta_D", "Debye temperature equivalent of nu_D", "K", "h nu_D / k_B",
                               planck * nu_D / kB, nan,
                               "nu_D = " + fmt(nu_D) + " Hz, h = " + fmt(planck, 9) +
                                 " J s, k_B = " + fmt(kB, 7) + " J/K");

    // D'_0 = f nu_D lambda^2; D_0gb = D'_0 exp(Delta S/R).
    const double f = correlation_factor(st);
    d.correlation_factor =
      make("f", "correlation factor", "-", "tabulated for " + to_string(st) + " (approx. 1 - 2/Z)", f, nan,
           "structure " + to_string(st) + ", Z = " + std::to_string(coordination_number(st)),
           "1 - 2/Z = " + fmt(1.0 - 2.0 / coordination_number(st), 3) + " (Compaan & Haven 1956)");
    const double D0p = f * nu_D * lambda * lambda;
    d.lattice_prefactor = make("D'_0", "pre-exponential factor (lattice)", "m^2/s", "f nu_D lambda^2", D0p,
                               published_lattice_prefactor,
                               "f = " + fmt(f) + ", nu_D = " + fmt(nu_D) + " Hz, lambda = " + fmt(lambda) + " m");
    const double D0gb = D0p * std::exp(in.activation_entropy_over_R);
    d.gb_diffusion_prefactor =
      make("D_0gb", "pre-exponential factor of GB diffusion", "m^2/s", "D'_0 exp(Delta S / R)", D0gb,
           published_D0gb,
           "D'_0 = " + fmt(D0p) + " m^2/s, Delta S = " + fmt(in.activation_entropy_over_R) + " R (R = " +
             fmt(R, 10) + " J/(mol K))");

    // gamma_s >= G b / (4 pi (1 - nu)) (the energy of the dislocation-core
    // estimate; MODEL.md 5 uses it as the value).
    const double gamma_s = in.shear_modulus * in.burgers_vector / (4.0 * pi * (1.0 - in.poisson_ratio));
    d.surface_energy =
      make("gamma_s", "surface energy", "J/m^2", "G b / (4 pi (1 - nu))", gamma_s, published_surface_energy,
           "G = " + fmt(units::to_GPa(in.shear_modulus)) + " GPa, b = " + fmt(in.burgers_vector) +
             " m, nu = " + fmt(in.poisson_ratio),
           "a lower bound (gamma_s >=); measured/simulated average for NiAl surfaces: 1.53 J/m^2");

    // Psi = 2 arccos(gamma_gb / (2 gamma_s)) (Young's force balance at the neck root).
    const double ratio = in.grain_boundary_energy / (2.0 * gamma_s);
    if (!(ratio <= 1.0))
      throw std::invalid_argument("NiAl material inputs: grain_boundary_energy = " +
                                  fmt(in.grain_boundary_energy, 6) + " J/m^2 exceeds 2 gamma_s = " +
                                  fmt(2.0 * gamma_s, 6) + " J/m^2: no dihedral angle exists");
    const double Psi_deg = 2.0 * std::acos(ratio) * 180.0 / pi;
    d.dihedral_angle = make("Psi", "dihedral angle", "deg", "2 arccos(gamma_gb / (2 gamma_s))", Psi_deg,
                            published_dihedral_angle,
                            "gamma_gb = " + fmt(in.grain_boundary_energy) + " J/m^2, gamma_s = " +
                              fmt(gamma_s) + " J/m^2");

    // nu(T) = a + b T at the check temperature.
    const double nu_hot = in.poisson_ratio_at_0K + in.poisson_ratio_slope * in.poisson_check_temperature;
    d.poisson_ratio_hot =
      make("nu(T)", "Poisson's ratio at " + fmt(in.poisson_check_temperature, 6) + " K", "-", "a + b T",
           nu_hot, published_poisson_hot,
           "a = " + fmt(in.poisson_ratio_at_0K) + ", b = " + fmt(in.poisson_ratio_slope) +
             " 1/K, T = " + fmt(in.poisson_check_temperature, 6) + " K",
           "the published 0.34 is this law rounded to 2 figures; gamma_s uses nu = " +
             fmt(in.poisson_ratio));

    // T_act = T_m / 2.
    const double T_act   = 0.5 * in.melting_temperature;
    const double T_act_C = units::kelvin_to_celsius(T_act);
    d.activation_temperature =
      make("T_act", "activation temperature of sintering", "K", "T_m / 2", T_act,
           units::celsius_to_kelvin(published_T_act_C), "T_m = " + fmt(in.melting_temperature, 6) + " K",
           "= " + fmt(T_act_C, 6) + " degC, which rounds to " + fmt(std::round(T_act_C), 6) +
             " degC; the published " + fmt(published_T_act_C) + " degC (" +
             fmt(units::celsius_to_kelvin(published_T_act_C), 6) + " K) differs by " +
             fmt(units::celsius_to_kelvin(published_T_act_C) - T_act, 3) + " K (it is T_m/2 for T_m = " +
             fmt(2.0 * units::celsius_to_kelvin(published_T_act_C), 6) +
             " K, or the half rounded up)");

    // Correlations of GB self-diffusion with T_m, for the structure.
    const GbDiffusionCorrelation *row = nullptr;
    for (const auto &r : gb_diffusion_correlations())
      if (to_string(st) == r.structure)
        row = &r;
    const double width_scale = gb_correlation_width / in.grain_boundary_width; // (delta D)_0 fixed
    const std::string no_row = row ? "" : "no correlation row for " + to_string(st) + " (fcc, bcc, hcp only)";
    const std::string width_text = "delta_gb = " + fmt(in.grain_boundary_width) + " m (table for 0.5 nm)";
    d.brown_D0gb = make("D_0gb,Brown", "Brown 1963 first guess of D_0gb", "m^2/s",
                        "table(" + to_string(st) + ") * 0.5 nm / delta_gb", row ? row->brown_D0gb * width_scale : nan,
                        nan, width_text, no_row);
    d.brown_dH_gb = make("dH_gb,Brown", "Brown 1963 first guess of Delta H_gb", "J/mol",
                         (row ? fmt(row->brown_dH_per_Tm) : std::string("?")) + " T_m",
                         row ? row->brown_dH_per_Tm * in.melting_temperature : nan, nan,
                         "T_m = " + fmt(in.melting_temperature, 6) + " K", no_row);
    d.gust_D0gb = make("D_0gb,Gust", "Gust 1985 first guess of D_0gb", "m^2/s",
                       "table(" + to_string(st) + ") * 0.5 nm / delta_gb", row ? row->gust_D0gb * width_scale : nan,
                       nan, width_text, no_row);
    d.gust_dH_gb = make("dH_gb,Gust", "Gust 1985 first guess of Delta H_gb", "J/mol",
                        (row ? fmt(row->gust_dH_per_Tm) : std::string("?")) + " T_m",
                        row ? row->gust_dH_per_Tm * in.melting_temperature : nan, nan,
                        "T_m = " + fmt(in.melting_temperature, 6) + " K", no_row);
    return d;
  }

  std::vector<DerivedValue> NiAlDerivation::values() const
  {
    return {atomic_volume,
            lattice_parameter,
            unit_cell_volume,
            sound_velocity,
            debye_frequency,
            debye_temperature,
            correlation_factor,
            lattice_prefactor,
            gb_diffusion_prefactor,
            surface_energy,
            dihedral_angle,
            poisson_ratio_hot,
            activation_temperature,
            brown_D0gb,
            brown_dH_gb,
            gust_D0gb,
            gust_dH_gb,
            longitudinal_sound_velocity,
            transverse_sound_velocity,
            debye_mean_sound_velocity,
            debye_frequency_elastic,
            debye_temperature_elastic,
            implied_sound_velocity};
  }

  std::string derivation_report(const NiAlDerivation &d)
  {
    const auto values = d.values();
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
    out << "NiAl material data derived from physical inputs (MODEL.md section 5)\n"
        << "structure " << to_string(d.inputs.structure) << ", Debye velocity "
        << (d.inputs.sound_velocity_source == SoundVelocitySource::given ? "given"
                                                                         : "from elastic moduli")
        << "; rel. diff = (computed - published) / published\n\n";
    out << pad("symbol", w_sym) << "  " << rpad("computed", w_val) << " " << pad("unit", w_unit) << "  "
        << rpad("published", w_pub) << "  " << rpad("rel. diff", 9) << "  name\n";
    bool cross_check_header = false;
    for (const auto &v : values)
      {
        if (!cross_check_header && v.symbol == d.longitudinal_sound_velocity.symbol)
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
    return out.str();
  }
} // namespace hotpress::material
