// declare()/parse() of the subsections that configure the DEM engine:
// Powder, Contact, Sintering, Time integration, Pressure control. The Powder
// defaults are the NiAl table (material/niai_data.h); values marked 'derived'
// come from material::derive() of the inputs the scene gives
// (docs/model.md section 5).

#include "params/parameters.h"
#include "common/units.h"
#include "scene/scene.h"
#include "scene/scene_section.h"
#include "material/niai_material.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace hotpress::scene
{
  namespace P = parameters;

  namespace
  {
    /// A contradiction the material layer found, with the scene's entry names for its member names.
    InputError powder_error(const std::invalid_argument &e)
    {
      std::string m = e.what();
      for (const auto &[inner, entry] : std::vector<std::pair<std::string, std::string>>{
             {"poisson_ratio_at_0K", "'Poisson's ratio at 0 K'"},
             {"poisson_ratio_slope", "'Poisson's ratio slope [1/K]'"},
             {"sound_temperature", "T_room [K]"}})
        for (std::size_t at; (at = m.find(inner)) != std::string::npos;)
          m.replace(at, inner.size(), entry);
      return InputError("subsection Powder: " + m);
    }
  } // namespace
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

    const P::Choices<dem::NeckLimit> &neck_limit_choices()
    {
      static const P::Choices<dem::NeckLimit> c{
        {{"smaller particle", dem::NeckLimit::smaller_particle,
          "a_max = min(r_i, r_j) sin(Psi/2): a neck never outgrows the smaller particle"},
         {"reference", dem::NeckLimit::reference,
          "a_max = rbar sin(Psi/2), rbar = 2 r_i r_j/(r_i + r_j) (the reference's rule)"}}};
      return c;
    }

    using EqualPeriod = dem::IntegrationParameters::EqualPeriod;
    const P::Choices<EqualPeriod> &equal_period_choices()
    {
      static const P::Choices<EqualPeriod> c{
        {{"off", EqualPeriod::off, "never"},
         {"below activation", EqualPeriod::frozen,
          "while no contact can flow: loading, heating and cooling below the activation temperature, unloading"},
         {"on", EqualPeriod::on, "always"}}};
      return c;
    }
  } // namespace

  // ---------------------------------------------------------------- Powder
  void PowderParameters::declare(ParameterHandler &prm)
  {
    const auto &t = material::niai; // the defaults: the NiAl table, each number once
    prm.enter_subsection("Powder");
    prm.declare_entry("Young's modulus [GPa]", material::niai_youngs_modulus_text(),
                      P::Table("temperature [degC]", -273.15, 5000, "E [GPa]", 1e-3, 1e5),
                      "E(T) of the powder material, linear between the points (docs/model.md section 3).");
    prm.declare_entry("Poisson's ratio at 0 K", t.poisson_ratio_0.text, P::Number(-1, 0.5, "", P::Number::End::open, P::Number::End::open),
                      "nu(T) = nu_0 + nu_1 T[K] (docs/model.md section 3): nu_0.");
    prm.declare_entry("Poisson's ratio slope [1/K]", t.poisson_ratio_1.text, P::in_range(-1e-3, 1e-3, "1/K"), "nu_1.");
    prm.declare_entry("thermal expansion [1/K]", t.thermal_expansion.text, P::non_negative(1e-3, "1/K"),
                      "Linear thermal expansion coefficient alpha: r(T) = r0 (1 + alpha (T - T_room)).");
    prm.declare_entry("theoretical density [kg/m^3]", t.theoretical_density.text, P::positive(1e5, "kg/m^3"),
                      "Density of the fully dense material at room temperature.");
    prm.declare_entry("surface energy [J/m^2]", "derived", P::DerivedOrNumber(P::positive(100, "J/m^2")),
                      "gamma_s; derived: G b / (4 pi (1 - nu)).");
    prm.declare_entry("dihedral angle [deg]", "derived",
                      P::DerivedOrNumber(P::Number(0, 180, "deg", P::Number::End::open, P::Number::End::open)),
                      "Psi; derived: 2 arccos(gamma_gb / (2 gamma_s)).");
    prm.declare_entry("GB diffusion prefactor [m^2/s]", "derived", P::DerivedOrNumber(P::positive(1, "m^2/s")),
                      "D_0gb; derived: f nu_D lambda^2 exp(dS/R).");
    prm.declare_entry("GB activation enthalpy [kJ/mol]", t.gb_activation_enthalpy.text, P::positive(2000, "kJ/mol"),
                      "dH_gb, the one fitted parameter (calibrated on process I with 'hotpress calibrate').");
    prm.declare_entry("GB width [nm]", t.gb_width.text, P::positive(100, "nm"), "Grain-boundary width delta_gb.");
    prm.declare_entry("atomic volume [m^3]", "derived", P::DerivedOrNumber(P::positive(1e-26, "m^3")),
                      "Omega; derived: (m_Ni + m_Al) / (2 rho_theo).");
    prm.declare_entry("activation temperature [degC]", "derived", P::DerivedOrNumber(P::in_range(-273, 5000, "degC")),
                      "T_act above which contacts sinter; derived: T_m / 2.");
    prm.declare_entry("bond strength [MPa]", t.bond_strength.text, P::non_negative(1e5, "MPa"),
                      "A sintered bond breaks when its tensile force exceeds this times pi a^2.");
    prm.leave_subsection();
  }

  void PowderParameters::parse(const ParameterHandler &prm)
  {
    const Section s{prm, {"Powder"}};
    auto         &m = material;
    m.youngs_modulus = material::youngs_modulus_from_celsius_GPa(
      P::parse_table(s.text("Young's modulus [GPa]"), "Powder/Young's modulus [GPa]"));
    m.poisson_ratio_0        = s.number("Poisson's ratio at 0 K");
    m.poisson_ratio_1        = s.number("Poisson's ratio slope [1/K]");
    m.thermal_expansion      = s.number("thermal expansion [1/K]");
    m.theoretical_density    = s.number("theoretical density [kg/m^3]");
    m.gb_activation_enthalpy = units::kJ_per_mol(s.number("GB activation enthalpy [kJ/mol]"));
    m.gb_width               = units::nanometre(s.number("GB width [nm]"));
    m.bond_strength          = units::MPa(s.number("bond strength [MPa]"));

    // The inputs of the derivation (docs/model.md section 5): the table's,
    // with what this subsection gives. Omega = (m_Ni + m_Al)/(2 rho_theo)
    // follows rho_theo; the elastic-wave cross-check follows E(T), nu(T), rho.
    auto &in                 = niai_inputs;
    in                       = material::NiAlInputs{};
    in.theoretical_density   = m.theoretical_density;
    in.grain_boundary_width  = m.gb_width;
    in.poisson_ratio_at_0K   = m.poisson_ratio_0;
    in.poisson_ratio_slope   = m.poisson_ratio_1;
    in.sound_young_modulus   = m.E(in.sound_temperature);
    material::NiAlDerivation d;
    try
      {
        d = material::derive(in);
      }
    catch (const std::invalid_argument &e)
      {
        throw powder_error(e);
      }

    // 'derived' entries take the derivation's value, numbers replace it.
    derived.clear();
    auto given = [&](const std::string &entry) {
      const auto number = P::get_keyword_or_number(s.text(entry), "derived");
      if (!number)
        derived.push_back(entry);
      return number;
    };
    m.surface_energy = given("surface energy [J/m^2]").value_or(d.surface_energy);
    m.dihedral_angle =
      material::dihedral_angle_from_deg(given("dihedral angle [deg]").value_or(d.dihedral_angle_deg));
    m.gb_diffusion_prefactor = given("GB diffusion prefactor [m^2/s]").value_or(d.gb_diffusion_prefactor);
    m.atomic_volume          = given("atomic volume [m^3]").value_or(d.atomic_volume);
    const auto T_act         = given("activation temperature [degC]");
    m.activation_temperature = T_act ? units::celsius_to_kelvin(*T_act) : d.activation_temperature;
  }

  void PowderParameters::validate() const
  {
    try
      {
        material.validate();
      }
    catch (const std::invalid_argument &e)
      {
        throw powder_error(e);
      }
  }

  // ------------------------------------- Contact, Sintering, Time integration, Pressure control
  void DemSectionParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Contact");
    prm.declare_entry("damping ratio", "0.3", P::in_range(0, 1, ""),
                      "Normal damping xi as a fraction of critical, c_n = 2 xi sqrt(m* k_n) (docs/model.md section 3).");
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
                      "Contacts bond and sinter above the activation temperature (docs/model.md section 4).");
    prm.declare_entry("tangential viscosity fraction", "0", P::non_negative(100, ""),
                      "Tangential viscous resistance of bonded contacts as a fraction of the normal viscosity; 0: none (the reference).");
    prm.declare_entry("mass conservation", "true", Bool(),
                      "Bonded particles keep their mass: radii grow for the lens volumes of their bonds\n"
                      "(docs/model.md section 4.8); false: the reference's model, whose overlaps count twice.");
    prm.declare_entry("minimum free surface", "0.01", P::in_range(0, 0.5, ""),
                      "With mass conservation: a particle with less free surface than this fraction of its\n"
                      "sphere has no room for more matter; its bonds stop sintering.");
    prm.declare_entry("triple overlaps", "true", Bool(),
                      "With mass conservation: the balance adds back the volume three spheres share, which the\n"
                      "lenses of the three pairs subtract twice, and the core density counts it once\n"
                      "(docs/model.md sections 4.8, 8.6); false: lenses only (the model before 2026-12-24).");
    prm.declare_entry("maximum radius growth", "1.25", P::in_range(1, 2, ""),
                      "With mass conservation: a particle whose radius grew by this factor has given its matter\n"
                      "to its necks (a small particle absorbed between large ones); its bonds stop sintering.");
    prm.declare_entry("maximum growth per step", "1e-5", P::in_range(1e-9, 1e-2, ""),
                      "With mass conservation: the largest relative radius change in one time step; a residual\n"
                      "left by it is made up in later steps (history.csv: solid_volume_error).");
    prm.declare_entry("mass conservation interval", "30", Integer(1, 1000),
                      "With mass conservation: time steps between two sweeps of the radius balance; each sweep\n"
                      "adds the growth of the steps since the last (docs/model.md section 4.8).");
    P::declare_choice(prm, "neck limit", "smaller particle", neck_limit_choices(), "The bound a_max on a neck:");
    prm.declare_entry("bond separation limit [um]", "0.3", P::positive(100, "um"),
                      "A bond whose particles' gap (centre distance less the radii) exceeds this breaks and\n"
                      "its history is dropped (docs/model.md section 4.7); a flowing bond does not break by tension.");
    prm.declare_entry("activation interval [degC]", "150", P::non_negative(1e4, "degC"),
                      "Smooth activation (docs/model.md section 4.10): above T_act the diffusivity, the driving\n"
                      "force and the release of the friction springs come in over this interval,\n"
                      "w = x^2 (3 - 2x), x = (T - T_act)/interval; 0: at once at T_act (the reference).");
    prm.leave_subsection();

    prm.enter_subsection("Time integration");
    prm.declare_entry("mass scaling", "1e17", P::in_range(1, 1e30, ""),
                      "Factor beta on the particle masses (inertia only; docs/model.md section 6).");
    prm.declare_entry("loading mass scaling", "1e15", P::in_range(1, 1e30, ""),
                      "beta while the specimen is loaded (the loading stage of a hot-pressing schedule), at most\n"
                      "'mass scaling': keeps the loading quasi-static (kinetic/elastic energy below 1e-2);\n"
                      "the run switches to 'mass scaling' when heating starts, momenta kept (docs/model.md section 6).");
    prm.declare_entry("slow-flow mass scaling cap", "100", P::in_range(1, 1e6, ""),
                      "After loading, beta rises while the packing stays quasi-static (kinetic/elastic energy below\n"
                      "1e-2; with 'slow-flow diffusivity bound' also at most as (D_ref/D_eff)^2), at most this factor\n"
                      "times 'mass scaling'; 1: off (docs/model.md section 6.6).");
    prm.declare_entry("slow-flow diffusivity bound", "false", Bool(),
                      "true: the slow-flow beta is also at most beta0 (D_ref/D_eff)^2 (the criterion of 2026-12-18);\n"
                      "false: the kinetic/elastic guard alone, so beta rises in the hold once the bonds have\n"
                      "stopped flowing (docs/model.md section 6.6).");
    P::declare_choice(prm, "equal-period mass scaling", "below activation", equal_period_choices(),
                      "On top of beta, particles smaller than the specimen's median radius r_m get their masses\n"
                      "scaled by (r_m/r)^2, so that their contact periods are about those of the median particle\n"
                      "and the smallest no longer set the time step (docs/model.md section 6.6):");
    prm.declare_entry("load hold mass scaling", "true", Bool(),
                      "In the load hold (after the loading ramp, before heating) beta rises from 'loading mass\n"
                      "scaling' towards 'mass scaling' while the packing rests: the slow-flow guard with half the\n"
                      "'rest energy ratio' as its bound; false: 'loading mass scaling' until heating starts\n"
                      "(docs/model.md section 6.6).");
    prm.declare_entry("vector bond kernel", "true", Bool(),
                      "The contacts' forces eight at a time on the CPU's vector registers: the cold contacts (the\n"
                      "touching ones of the list, compacted), the bonds and the wall contacts (the same laws; results\n"
                      "independent of the thread count); false: the general contact loops for every contact, whose\n"
                      "rounding differs (for comparison).");
    prm.declare_entry("activation mass scaling floor", "0.01", P::in_range(1e-6, 1, ""),
                      "While the contact law changes (the activation interval while heating) the same guard may\n"
                      "lower beta down to this fraction of 'mass scaling', keeping the kinetic/elastic energy of\n"
                      "the bonds' first flow below a quarter of the bound; 1: 'mass scaling' there (docs/model.md section 6.6).");
    prm.declare_entry("safety factor", "0.5", P::Number(0, 1, "", P::Number::End::open),
                      "C in dt = C min sqrt(m*/k) over the contacts.");
    prm.declare_entry("time step floor coordination", "2", P::in_range(0, 1e9, ""),
                      "The time step is at most that of a contact of the two smallest particles (free flight)\n"
                      "while the packing has fewer contacts per particle than this; 1e9: always, 0: never\n"
                      "(docs/model.md section 6.6). The specimen generator always applies it.");
    prm.declare_entry("maximum time step [s]", "10", P::positive(1e6, "s"), "Upper bound on dt.");
    prm.declare_entry("time step update interval", "50", Integer(1, 1000000), "Steps between updates of dt.");
    prm.declare_entry("neighbour skin [um]", "0.3", P::positive(1000, "um"),
                      "Verlet skin: pairs closer than r_i + r_j + skin are candidate contacts.");
    prm.declare_entry("background damping time [s]", "0", P::non_negative(1e12, "s"),
                      "Mass-proportional damping, velocities decay as exp(-t/tau); 0: off.");
    prm.leave_subsection();

    prm.enter_subsection("Pressure control");
    prm.declare_entry("gain", "0.5", P::Number(0, 1, "", P::Number::End::open),
                      "Fraction of the stress error the punch contacts would remove per step (docs/model.md section 7).");
    prm.declare_entry("filter time [s]", "2", P::non_negative(1e6, "s"),
                      "Low-pass filter of the measured punch stress.");
    prm.declare_entry("maximum punch speed [um/min]", "6", P::positive(1e9, "um/min"),
                      "Cap on the punch speed.");
    prm.declare_entry("maximum loading speed [um/min]", "1.5", P::positive(1e9, "um/min"),
                      "Cap on the punch speed while the specimen is loaded (at most 'maximum punch speed'):\n"
                      "the kinetic energy of the rearranging packing grows with the square of the punch speed.");
    prm.declare_entry("approach speed [um/min]", "1.2", P::positive(1e9, "um/min"),
                      "Punch speed while it does not touch the powder.");
    prm.leave_subsection();
  }

  void DemSectionParameters::parse(const ParameterHandler &prm)
  {
    const Section pc{prm, {"Contact"}}, ps{prm, {"Sintering"}}, pt{prm, {"Time integration"}},
      pp{prm, {"Pressure control"}};
    auto &c = dem.contact;
    c.damping_ratio            = pc.number("damping ratio");
    c.friction                 = pc.number("friction coefficient");
    c.tangential_stiffness     = tangential_choices().parse(pc.text("tangential stiffness"));
    c.tangential_ratio         = pc.number("tangential stiffness ratio");
    c.tangential_damping_ratio = pc.number("tangential damping ratio");
    dem.sintering.enabled      = ps.flag("enabled");
    dem.sintering.tangential_viscosity_fraction = ps.number("tangential viscosity fraction");
    dem.sintering.mass_conservation    = ps.flag("mass conservation");
    dem.sintering.minimum_free_surface = ps.number("minimum free surface");
    dem.sintering.triple_overlaps      = ps.flag("triple overlaps");
    dem.sintering.maximum_radius_growth   = ps.number("maximum radius growth");
    dem.sintering.maximum_growth_per_step = ps.number("maximum growth per step");
    dem.sintering.mass_conservation_interval = unsigned(ps.integer("mass conservation interval"));
    dem.sintering.neck_limit           = neck_limit_choices().parse(ps.text("neck limit"));
    dem.sintering.activation_interval  = ps.number("activation interval [degC]");
    dem.sintering.bond_separation_limit = units::micrometre(ps.number("bond separation limit [um]"));
    auto &i = dem.integration;
    i.mass_scaling            = pt.number("mass scaling");
    i.loading_mass_scaling    = std::min(pt.number("loading mass scaling"), i.mass_scaling);
    i.slow_flow_mass_scaling_cap = pt.number("slow-flow mass scaling cap");
    i.slow_flow_diffusivity_bound = pt.flag("slow-flow diffusivity bound");
    i.activation_mass_scaling_floor = pt.number("activation mass scaling floor");
    i.equal_period_mass_scaling     = equal_period_choices().parse(pt.text("equal-period mass scaling"));
    i.load_hold_mass_scaling        = pt.flag("load hold mass scaling");
    i.vector_kernel                 = pt.flag("vector bond kernel");
    i.safety_factor           = pt.number("safety factor");
    i.max_time_step           = pt.number("maximum time step [s]");
    i.floor_coordination      = pt.number("time step floor coordination");
    i.time_step_interval      = unsigned(pt.integer("time step update interval"));
    i.skin                    = units::micrometre(pt.number("neighbour skin [um]"));
    i.background_damping_time = pt.number("background damping time [s]");
    servo.gain           = pp.number("gain");
    servo.filter_time    = pp.number("filter time [s]");
    servo.max_speed      = units::micrometre(pp.number("maximum punch speed [um/min]")) / 60.0;
    servo.approach_speed = units::micrometre(pp.number("approach speed [um/min]")) / 60.0;
    servo.loading_max_speed = units::micrometre(pp.number("maximum loading speed [um/min]")) / 60.0;
  }
} // namespace hotpress::scene
