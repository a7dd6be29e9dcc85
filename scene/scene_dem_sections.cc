// declare()/parse() of the subsections that configure the DEM engine:
// Powder, Contact, Sintering, Time integration, Pressure control. Values
// marked 'derived' come from material/niai_material.h (MODEL.md 5).

#include "params/parameters.h"
#include "common/units.h"
#include "scene/scene.h"
#include "material/niai_material.h"

namespace hotpress::scene
{
  namespace P = parameters;
  using dealii::ParameterHandler;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Integer;

  namespace
  {
    const P::Choices<dem::TangentialStiffness> &tangential_choices()
    {
      static const P::Choices<dem::TangentialStiffness> c{
        {{"mindlin", dem::TangentialStiffness::mindlin, "k_t = 8 G* sqrt(R* delta)"},
         {"ratio", dem::TangentialStiffness::ratio, "k_t = 'tangential stiffness ratio' * k_n"}}};
      return c;
    }

    double number(const ParameterHandler &prm, const std::vector<std::string> &path,
                  const std::string &e)
    {
      return prm.get_double(path, e);
    }
  } // namespace

  // ---------------------------------------------------------------- Powder
  void PowderParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Powder");
    prm.declare_entry("Young's modulus [GPa]", "20:183, 1400:150",
                      P::Table("temperature [degC]", -273.15, 5000, "E [GPa]", 1e-3, 1e5),
                      "E(T) of the powder material, linear between the points (MODEL.md 3).");
    prm.declare_entry("Poisson's ratio at 0 K", "0.307", P::Number(-1, 0.5, "", P::Number::End::open, P::Number::End::open),
                      "nu(T) = nu_0 + nu_1 T[K] (MODEL.md 3): nu_0.");
    prm.declare_entry("Poisson's ratio slope [1/K]", "2.15e-5", P::in_range(-1e-3, 1e-3, "1/K"), "nu_1.");
    prm.declare_entry("thermal expansion [1/K]", "11.5e-6", P::non_negative(1e-3, "1/K"),
                      "Linear thermal expansion coefficient alpha: r(T) = r0 (1 + alpha (T - T_room)).");
    prm.declare_entry("theoretical density [kg/m^3]", "5910", P::positive(1e5, "kg/m^3"),
                      "Density of the fully dense material at room temperature.");
    prm.declare_entry("surface energy [J/m^2]", "derived", P::DerivedOrNumber(P::positive(100, "J/m^2")),
                      "gamma_s; derived: G b / (4 pi (1 - nu)).");
    prm.declare_entry("dihedral angle [deg]", "derived",
                      P::DerivedOrNumber(P::Number(0, 180, "deg", P::Number::End::open, P::Number::End::open)),
                      "Psi; derived: 2 arccos(gamma_gb / (2 gamma_s)).");
    prm.declare_entry("GB diffusion prefactor [m^2/s]", "derived", P::DerivedOrNumber(P::positive(1, "m^2/s")),
                      "D_0gb; derived: f nu_D lambda^2 exp(dS/R).");
    prm.declare_entry("GB activation enthalpy [kJ/mol]", "171.4", P::positive(2000, "kJ/mol"),
                      "dH_gb, the one fitted parameter (calibrated on process I with 'hotpress calibrate').");
    prm.declare_entry("GB width [nm]", "0.5", P::positive(100, "nm"), "Grain-boundary width delta_gb.");
    prm.declare_entry("atomic volume [m^3]", "derived", P::DerivedOrNumber(P::positive(1e-26, "m^3")),
                      "Omega; derived: (m_Ni + m_Al) / (2 rho_theo).");
    prm.declare_entry("activation temperature [degC]", "derived", P::DerivedOrNumber(P::in_range(-273, 5000, "degC")),
                      "T_act above which contacts sinter; derived: T_m / 2.");
    prm.declare_entry("bond strength [MPa]", "100", P::non_negative(1e5, "MPa"),
                      "A sintered bond breaks when its tensile force exceeds this times pi a^2.");
    prm.leave_subsection();
  }

  void PowderParameters::parse(const ParameterHandler &prm)
  {
    const std::vector<std::string> p{"Powder"};
    auto                          &m = material;
    const double T_room = units::celsius_to_kelvin(prm.get_double({"Process"}, "room temperature [degC]"));
    m.youngs_modulus = P::parse_table(prm.get(p, "Young's modulus [GPa]"), "Powder/Young's modulus [GPa]")
                         .transformed(1.0, units::zero_celsius_K, 1e9, 0.0); // degC:GPa -> K:Pa
    m.poisson_ratio_0       = number(prm, p, "Poisson's ratio at 0 K");
    m.poisson_ratio_1       = number(prm, p, "Poisson's ratio slope [1/K]");
    m.thermal_expansion     = number(prm, p, "thermal expansion [1/K]");
    m.reference_temperature = T_room;
    m.theoretical_density   = number(prm, p, "theoretical density [kg/m^3]");
    m.gb_activation_enthalpy = units::kJ_per_mol(number(prm, p, "GB activation enthalpy [kJ/mol]"));
    m.gb_width              = units::nanometre(number(prm, p, "GB width [nm]"));
    m.bond_strength         = units::MPa(number(prm, p, "bond strength [MPa]"));

    // 'derived' values from the physical constants (MODEL.md 5)
    const material::NiAlDerivation d = material::derive_niai();
    derived.clear();
    auto pick = [&](const std::string &entry, const material::DerivedValue &v, double scale) {
      const auto given = P::get_keyword_or_number(prm.get(p, entry), "derived");
      if (!given)
        derived.push_back(entry);
      return given ? *given * scale : v.value;
    };
    m.surface_energy         = pick("surface energy [J/m^2]", d.surface_energy, 1.0);
    m.dihedral_angle         = pick("dihedral angle [deg]", d.dihedral_angle, 1.0) * M_PI / 180.0;
    m.gb_diffusion_prefactor = pick("GB diffusion prefactor [m^2/s]", d.gb_diffusion_prefactor, 1.0);
    m.atomic_volume          = pick("atomic volume [m^3]", d.atomic_volume, 1.0);
    {
      const auto given = P::get_keyword_or_number(prm.get(p, "activation temperature [degC]"), "derived");
      if (!given)
        derived.push_back("activation temperature [degC]");
      m.activation_temperature =
        given ? units::celsius_to_kelvin(*given) : d.activation_temperature.value;
    }
    try
      {
        m.validate();
      }
    catch (const std::invalid_argument &e)
      {
        throw InputError(std::string("subsection Powder: ") + e.what());
      }
  }

  // ------------------------------------- Contact, Sintering, Time integration, Pressure control
  void DemSectionParameters::declare(ParameterHandler &prm)
  {
    const dem::DemParameters d;
    prm.enter_subsection("Contact");
    prm.declare_entry("damping ratio", "0.3", P::in_range(0, 1, ""),
                      "Normal damping xi as a fraction of critical, c_n = 2 xi sqrt(m* k_n) (MODEL.md 3).");
    prm.declare_entry("friction coefficient", "0.3", P::non_negative(10, ""),
                      "Particle-particle Coulomb friction mu.");
    P::declare_choice(prm, "tangential stiffness", "mindlin", tangential_choices(),
                      "Stiffness of the tangential (friction) spring:");
    prm.declare_entry("tangential stiffness ratio", "0.8", P::positive(10, ""), "k_t/k_n when 'ratio'.");
    prm.declare_entry("tangential damping ratio", "0.3", P::in_range(0, 1, ""),
                      "Damping of the tangential spring as a fraction of critical.");
    prm.leave_subsection();

    prm.enter_subsection("Sintering");
    prm.declare_entry("enabled", "true", Bool(),
                      "Contacts bond and sinter above the activation temperature (MODEL.md 4).");
    prm.declare_entry("tangential viscosity fraction", "0", P::non_negative(100, ""),
                      "Tangential viscous resistance of bonded contacts as a fraction of the normal viscosity; 0: none (the reference).");
    prm.leave_subsection();

    prm.enter_subsection("Time integration");
    prm.declare_entry("mass scaling", "1e17", P::in_range(1, 1e30, ""),
                      "Factor beta on the particle masses (inertia only; MODEL.md 6).");
    prm.declare_entry("safety factor", "0.5", P::Number(0, 1, "", P::Number::End::open),
                      "C in dt = C min sqrt(m*/k) over the contacts.");
    prm.declare_entry("maximum time step [s]", "10", P::positive(1e6, "s"), "Upper bound on dt.");
    prm.declare_entry("time step update interval", "50", Integer(1, 1000000), "Steps between updates of dt.");
    prm.declare_entry("neighbour skin [um]", "0.3", P::positive(1000, "um"),
                      "Verlet skin: pairs closer than r_i + r_j + skin are candidate contacts.");
    prm.declare_entry("background damping time [s]", "0", P::non_negative(1e12, "s"),
                      "Mass-proportional damping, velocities decay as exp(-t/tau); 0: off.");
    prm.leave_subsection();

    prm.enter_subsection("Pressure control");
    prm.declare_entry("gain", "0.5", P::Number(0, 1, "", P::Number::End::open),
                      "Fraction of the stress error the punch contacts would remove per step (MODEL.md 7).");
    prm.declare_entry("filter time [s]", "2", P::non_negative(1e6, "s"),
                      "Low-pass filter of the measured punch stress.");
    prm.declare_entry("maximum punch speed [um/min]", "6", P::positive(1e9, "um/min"),
                      "Cap on the punch speed.");
    prm.declare_entry("approach speed [um/min]", "1.2", P::positive(1e9, "um/min"),
                      "Punch speed while it does not touch the powder.");
    prm.leave_subsection();
  }

  void DemSectionParameters::parse(const ParameterHandler &prm)
  {
    auto &c = dem.contact;
    const std::vector<std::string> pc{"Contact"}, ps{"Sintering"}, pt{"Time integration"},
      pp{"Pressure control"};
    c.damping_ratio            = number(prm, pc, "damping ratio");
    c.friction                 = number(prm, pc, "friction coefficient");
    c.tangential_stiffness     = tangential_choices().parse(prm.get(pc, "tangential stiffness"));
    c.tangential_ratio         = number(prm, pc, "tangential stiffness ratio");
    c.tangential_damping_ratio = number(prm, pc, "tangential damping ratio");
    dem.sintering.enabled      = prm.get_bool(ps, "enabled");
    dem.sintering.tangential_viscosity_fraction = number(prm, ps, "tangential viscosity fraction");
    auto &i = dem.integration;
    i.mass_scaling            = number(prm, pt, "mass scaling");
    i.safety_factor           = number(prm, pt, "safety factor");
    i.max_time_step           = number(prm, pt, "maximum time step [s]");
    i.time_step_interval      = unsigned(prm.get_integer(pt, "time step update interval"));
    i.skin                    = units::micrometre(number(prm, pt, "neighbour skin [um]"));
    i.background_damping_time = number(prm, pt, "background damping time [s]");
    i.threads                 = int(prm.get_integer({"Run"}, "threads"));
    servo.gain           = number(prm, pp, "gain");
    servo.filter_time    = number(prm, pp, "filter time [s]");
    servo.max_speed      = units::micrometre(number(prm, pp, "maximum punch speed [um/min]")) / 60.0;
    servo.approach_speed = units::micrometre(number(prm, pp, "approach speed [um/min]")) / 60.0;
  }
} // namespace hotpress::scene
