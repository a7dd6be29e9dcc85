// declare()/parse() of the scene-level subsections: Run, Specimen, Process,
// Die, Coupling, Output, Measured data. Units are in the entry names; every
// value is converted to SI on the line that reads it.

#include "params/parameters.h"
#include "common/units.h"
#include "common/text.h"
#include "scene/scene.h"
#include "scene/scene_section.h"

#include <algorithm>

namespace hotpress::scene
{
  namespace P = parameters;
  using dealii::ParameterHandler;
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Integer;

  namespace
  {
    const P::Choices<RunMode> &run_modes()
    {
      static const P::Choices<RunMode> c{
        {{"dem", RunMode::dem, "particles in a rigid die (no finite elements)"},
         {"coupled", RunMode::coupled, "particles with the deal.II die/punch model, exchanging loads and wall motion"},
         {"tooling", RunMode::tooling, "the die/punch model alone under the prescribed stress and temperature (no particles)"}}};
      return c;
    }
    const P::Choices<SpecimenSource> &specimen_sources()
    {
      static const P::Choices<SpecimenSource> c{
        {{"file", SpecimenSource::file, "read 'file' (made by 'hotpress generate')"},
         {"generate", SpecimenSource::generate, "generate from subsection Generation at the start of the run"},
         {"two particles", SpecimenSource::two_particles, "two equal spheres on the x axis, no walls"},
         {"single particle", SpecimenSource::single_particle, "one sphere, no walls"}}};
      return c;
    }
    const P::Choices<DistributionKind> &distributions()
    {
      static const P::Choices<DistributionKind> c{
        {{"log-normal", DistributionKind::log_normal, "number-weighted log-normal (median, sigma ln), truncated"},
         {"number table", DistributionKind::number_table, "'table file': columns diameter_um,cumulative_fraction by number"},
         {"volume table", DistributionKind::volume_table, "'table file': columns diameter_um,cumulative_fraction by volume"}}};
      return c;
    }
    const P::Choices<coupling::ScheduleKind> &schedule_kinds()
    {
      static const P::Choices<coupling::ScheduleKind> c{
        {{"hot pressing", coupling::ScheduleKind::hot_pressing, "loading, heating, holding, cooling, unloading"},
         {"isothermal", coupling::ScheduleKind::isothermal, "one holding stage at 'isothermal temperature' under 'pressure'"}}};
      return c;
    }
    const P::Choices<BoreExpansion> &bore_expansions()
    {
      static const P::Choices<BoreExpansion> c{
        {{"graphite", BoreExpansion::graphite, "the bore follows the mean CTE table of Tooling/Graphite"},
         {"constant", BoreExpansion::constant, "the bore expands with 'bore CTE [1/K]'"},
         {"none", BoreExpansion::none, "a die that does not expand"}}};
      return c;
    }
    const P::Choices<CouplingScheme> &coupling_schemes()
    {
      static const P::Choices<CouplingScheme> c{
        {{"staggered", CouplingScheme::staggered, "one exchange per coupling interval (explicit)"},
         {"iterated", CouplingScheme::iterated, "the interface converged within each interval (KINSOL fixed point with Anderson acceleration)"}}};
      return c;
    }

  } // namespace

  // ---------------------------------------------------------------- Run
  void RunParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Run");
    prm.declare_entry("title", "", Anything(), "What the scene simulates (one line, for summaries and plots).");
    P::declare_choice(prm, "mode", "dem", run_modes(), "Which modules run:");
    prm.declare_entry("threads", "0", Integer(0, 256),
                      "Threads of the DEM force loop; 0: automatic (one thread below 'threads from particles', "
                      "all cores from it on). Results are bitwise the same for any number.");
    prm.declare_entry("threads from particles", "3000", Integer(1, 100000000),
                      "With threads = 0, the specimen size [particles] from which the force loop runs on all "
                      "cores: a smaller specimen's step is too short for the threads' barriers to pay (measured, "
                      "two threads against one, cold / bonded: 1 751 particles 0.95 / 1.0, 5 000 particles "
                      "1.30 / 1.32, 17 510 particles 1.74 / 1.58; docs/model.md 6.6).");
    prm.declare_entry("seed", "1", Integer(0), "Seed of every random choice (specimen generation).");
    prm.declare_entry("stop time [min]", "0", P::non_negative(1e6, "min"),
                      "Stop the run at this simulated time (0: run the whole process). For short trials and tests.");
    prm.declare_entry("maximum relative density", "1.25", P::positive(1.25, ""),
                      "The run stops with a diagnostic (exit code 2) when the larger of the two relative densities "
                      "(the wall-free core's, with each overlap lens counted once, and the envelope's) passes this "
                      "value (docs/model.md 8.6). With mass conservation neither reaches 1 (process I: core 0.969, "
                      "envelope at most 0.85); without it (Sintering/mass conservation = false, the reference's "
                      "model) the envelope density counts sintering overlaps twice and can pass 1. 1.25 is the limit "
                      "of what the sintering model describes; 1 stops a run where a real compact would be dense.");
    prm.leave_subsection();
  }

  void RunParameters::parse(const ParameterHandler &prm)
  {
    const Section s{prm, {"Run"}};
    title   = s.text("title");
    mode    = run_modes().parse(s.text("mode"));
    threads = int(s.integer("threads"));
    threads_from_particles = int(s.integer("threads from particles"));
    seed    = std::uint64_t(s.integer("seed"));
    stop_time = units::minutes(s.number("stop time [min]"));
    max_relative_density = s.number("maximum relative density");
  }

  // ---------------------------------------------------------------- Specimen
  void SpecimenParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Specimen");
    P::declare_choice(prm, "source", "file", specimen_sources(), "Where the particles come from:");
    prm.declare_entry("file", "specimens/small.csv", Anything(),
                      "Specimen file (relative to the scene file's directory) when source = file.");
    prm.declare_entry("particle diameter [um]", "5", P::positive(1000, "um"),
                      "Diameter of the spheres when source = two particles or single particle.");
    prm.declare_entry("initial overlap [um]", "0.01", P::in_range(-10, 10, "um"),
                      "Initial overlap of the two spheres (source = two particles); > 0: in contact.");
    prm.enter_subsection("Generation");
    prm.declare_entry("particles", "1751", Integer(1, 5000000), "Number of particles.");
    prm.declare_entry("die diameter [um]", "58", P::positive(1e6, "um"), "Diameter of the die bore.");
    P::declare_choice(prm, "size distribution", "log-normal", distributions(),
                      "Particle size distribution (docs/model.md section 2):");
    prm.declare_entry("median diameter [um]", "3.35", P::positive(1e4, "um"), "Log-normal number median.");
    prm.declare_entry("sigma ln", "0.6", P::positive(5, ""), "Log-normal standard deviation of ln d.");
    prm.declare_entry("minimum diameter [um]", "1.5", P::positive(1e4, "um"), "Truncation below.");
    prm.declare_entry("maximum diameter [um]", "19.5", P::positive(1e4, "um"), "Truncation above.");
    prm.declare_entry("table file", "", Anything(),
                      "CSV with columns diameter_um,cumulative_fraction (relative to the scene file) for the table distributions.");
    prm.declare_entry("cloud density", "0.25", P::Number(0, 0.4, "", P::Number::End::open),
                      "Solid fraction of the loose cloud the particles are first placed in.");
    prm.declare_entry("poured density", "0.665", P::Number(0.3, 0.8, "", P::Number::End::open, P::Number::End::open),
                      "Solid fraction the boundary contraction aims at (the real powder pours at 0.625-0.680); the density at rest is reported.");
    prm.declare_entry("friction at rest", "0.3", P::non_negative(2, ""),
                      "Friction coefficient while the packing comes to rest (the contraction itself is frictionless).");
    prm.declare_entry("slow-down stress [MPa]", "0.05", P::positive(100, "MPa"),
                      "Lid stress at which the contraction has slowed to 1 % of its rate (keeps force chains quasi-static).");
    prm.declare_entry("settling stress [MPa]", "0.1", P::positive(100, "MPa"),
                      "Stress the body force ('gravity' on the scaled masses) exerts at the bottom of the packing.");
    prm.declare_entry("contraction rate [1/min]", "0.12", P::positive(60, "1/min"),
                      "Largest axial strain rate of the contracting boundary.");
    prm.declare_entry("rest energy ratio", "1e-4", P::positive(1, ""),
                      "The packing is at rest when kinetic/elastic energy stays below this.");
    prm.declare_entry("max time [min]", "1e5", P::positive(1e9, "min"), "Give up after this simulated time.");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void SpecimenParameters::parse(const ParameterHandler &prm, const std::string &dir)
  {
    const Section s{prm, {"Specimen"}};
    source            = specimen_sources().parse(s.text("source"));
    file              = resolve(s.text("file"), dir);
    particle_diameter = units::micrometre(s.number("particle diameter [um]"));
    initial_overlap   = units::micrometre(s.number("initial overlap [um]"));
    const Section gs{prm, {"Specimen", "Generation"}};
    auto         &g = generation;
    g.particles        = std::size_t(gs.integer("particles"));
    g.die_radius       = 0.5 * units::micrometre(gs.number("die diameter [um]"));
    distribution       = distributions().parse(gs.text("size distribution"));
    median_diameter    = units::micrometre(gs.number("median diameter [um]"));
    sigma_ln           = gs.number("sigma ln");
    minimum_diameter   = units::micrometre(gs.number("minimum diameter [um]"));
    maximum_diameter   = units::micrometre(gs.number("maximum diameter [um]"));
    table_file         = resolve(gs.text("table file"), dir);
    g.cloud_density    = gs.number("cloud density");
    g.poured_density   = gs.number("poured density");
    g.pouring_friction = gs.number("friction at rest");
    g.tamping_stress   = units::MPa(gs.number("slow-down stress [MPa]"));
    g.settling_stress  = units::MPa(gs.number("settling stress [MPa]"));
    g.contraction_rate = gs.number("contraction rate [1/min]") / 60.0; // 1/min -> 1/s
    g.rest_energy_ratio = gs.number("rest energy ratio");
    g.max_time         = units::minutes(gs.number("max time [min]"));
  }

  dem::SizeDistribution SpecimenParameters::size_distribution() const
  {
    switch (distribution)
      {
        case DistributionKind::log_normal:
          return dem::SizeDistribution::log_normal(median_diameter, sigma_ln, minimum_diameter,
                                                   maximum_diameter);
        case DistributionKind::number_table:
          return dem::SizeDistribution::from_csv(table_file, dem::SizeDistribution::Basis::number);
        case DistributionKind::volume_table:
          return dem::SizeDistribution::from_csv(table_file, dem::SizeDistribution::Basis::volume);
      }
    throw std::logic_error("size distribution");
  }

  // ---------------------------------------------------------------- Process
  void ProcessParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Process");
    P::declare_choice(prm, "schedule", "hot pressing", schedule_kinds(), "The temperature/pressure history (docs/model.md section 1):");
    prm.declare_entry("room temperature [degC]", "20", P::in_range(-50, 100, "degC"),
                      "Temperature of loading and at which radii are the reference radii.");
    prm.declare_entry("pressure [MPa]", "30", P::non_negative(2000, "MPa"),
                      "Axial stress on the upper punch, held from the end of loading to the end of cooling.");
    prm.declare_entry("loading time [min]", "3", P::non_negative(1e4, "min"),
                      "Duration of the linear ramp of the punch stress from 0 to 'pressure'.");
    prm.declare_entry("load hold time [min]", "1", P::non_negative(1e4, "min"),
                      "Minimum hold at the full load before heating; heating starts once the packing is also at rest.");
    prm.declare_entry("max load hold time [min]", "10", P::non_negative(1e5, "min"),
                      "Heating starts at the latest after this hold, at rest or not (a warning is printed).");
    prm.declare_entry("rest energy ratio", "1e-3", P::positive(1, ""),
                      "The packing is at rest when kinetic/elastic energy is below this.");
    prm.declare_entry("settling force handover", "true", Bool(),
                      "Keep the specimen's settling body force at the start and fade it out over the loading\n"
                      "time while the punch takes the load (false: dropped at t = 0, the packing springs back).");
    prm.declare_entry("heating rate [degC/min]", "15", P::positive(1e5, "degC/min"), "Heating rate.");
    prm.declare_entry("sintering temperature [degC]", "1400", P::in_range(-50, 3000, "degC"), "Ts.");
    prm.declare_entry("holding time [min]", "30", P::non_negative(1e5, "min"), "ts: hold at Ts.");
    prm.declare_entry("cooling rate [degC/min]", "10", P::positive(1e5, "degC/min"), "Cooling rate.");
    prm.declare_entry("final temperature [degC]", "20", P::in_range(-50, 3000, "degC"), "End of cooling.");
    prm.declare_entry("unloading time [min]", "1", P::non_negative(1e4, "min"),
                      "Duration of the linear release of the punch stress after cooling.");
    prm.declare_entry("unloaded rest time [min]", "0.5", P::non_negative(1e4, "min"),
                      "Time simulated after unloading (the specimen springs back).");
    prm.declare_entry("isothermal temperature [degC]", "1400", P::in_range(-50, 3000, "degC"),
                      "Temperature of the isothermal schedule.");
    prm.declare_entry("isothermal duration [min]", "60", P::positive(1e6, "min"),
                      "Duration of the isothermal schedule.");
    prm.leave_subsection();
  }

  void ProcessParameters::parse(const ParameterHandler &prm)
  {
    const Section s{prm, {"Process"}};
    auto         &p = schedule;
    p.kind                   = schedule_kinds().parse(s.text("schedule"));
    p.room_temperature       = units::celsius_to_kelvin(s.number("room temperature [degC]"));
    p.pressure               = units::MPa(s.number("pressure [MPa]"));
    p.loading_time           = units::minutes(s.number("loading time [min]"));
    p.load_hold_time         = units::minutes(s.number("load hold time [min]"));
    p.max_load_hold_time     = units::minutes(s.number("max load hold time [min]"));
    p.rest_energy_ratio      = s.number("rest energy ratio");
    p.settling_force_handover = s.flag("settling force handover");
    p.heating_rate           = units::celsius_per_minute(s.number("heating rate [degC/min]"));
    p.sintering_temperature  = units::celsius_to_kelvin(s.number("sintering temperature [degC]"));
    p.holding_time           = units::minutes(s.number("holding time [min]"));
    p.cooling_rate           = units::celsius_per_minute(s.number("cooling rate [degC/min]"));
    p.final_temperature      = units::celsius_to_kelvin(s.number("final temperature [degC]"));
    p.unloading_time         = units::minutes(s.number("unloading time [min]"));
    p.unloaded_rest_time     = units::minutes(s.number("unloaded rest time [min]"));
    p.isothermal_temperature = units::celsius_to_kelvin(s.number("isothermal temperature [degC]"));
    p.isothermal_duration    = units::minutes(s.number("isothermal duration [min]"));
    if (p.kind == coupling::ScheduleKind::hot_pressing)
      {
        if (p.sintering_temperature < p.room_temperature)
          throw InputError("Process/sintering temperature [degC] = " +
                           s.text("sintering temperature [degC]") +
                           " is below Process/room temperature [degC] = " +
                           s.text("room temperature [degC]") + ": heating needs Ts >= room temperature");
        if (p.final_temperature > p.sintering_temperature)
          throw InputError("Process/final temperature [degC] = " + s.text("final temperature [degC]") +
                           " is above Process/sintering temperature [degC] = " +
                           s.text("sintering temperature [degC]") + ": cooling ends below Ts");
        if (p.max_load_hold_time < p.load_hold_time)
          throw InputError("Process/max load hold time [min] = " + s.text("max load hold time [min]") +
                           " is shorter than Process/load hold time [min] = " + s.text("load hold time [min]"));
      }
  }

  // ---------------------------------------------------------------- Die
  void DieParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Die");
    P::declare_choice(prm, "bore expansion", "graphite", bore_expansions(),
                      "How the bore radius follows the temperature in a rigid-die (mode = dem) run (docs/model.md section 7):");
    prm.declare_entry("bore CTE [1/K]", "3e-6", P::in_range(-1e-4, 1e-4, "1/K"),
                      "Mean thermal expansion coefficient of the bore when 'bore expansion' = constant.");
    prm.declare_entry("wall friction coefficient", "0.2", P::non_negative(2, ""),
                      "Friction of the particles on the die bore.");
    prm.declare_entry("punch friction coefficient", "0.2", P::non_negative(2, ""),
                      "Friction of the particles on the punch faces.");
    prm.declare_entry("wall Young's modulus [GPa]", "10.5",
                      P::KeywordOrNumber("rigid", "adds nothing to 1/E*", P::positive(1e6, "GPa")),
                      "Elastic modulus of the walls as contact partners (isostatic graphite: about 10.5 GPa).");
    prm.declare_entry("tooling-only radial stress ratio", "0.5", P::non_negative(10, ""),
                      "Run/mode = tooling: radial stress on the bore as a fraction of the punch stress "
                      "(lateral stress ratio K0 of a powder); the wall shear is the wall friction times it.");
    prm.declare_entry("wall Poisson's ratio", "0.25", P::Number(-1, 0.5, "", P::Number::End::open, P::Number::End::open),
                      "Poisson's ratio of the walls as contact partners.");
    prm.leave_subsection();
  }

  void DieParameters::parse(const ParameterHandler &prm)
  {
    const Section s{prm, {"Die"}};
    bore_expansion = bore_expansions().parse(s.text("bore expansion"));
    bore_cte       = s.number("bore CTE [1/K]");
    tooling_radial_stress_ratio = s.number("tooling-only radial stress ratio");
    die_wall.friction = s.number("wall friction coefficient");
    punch.friction    = s.number("punch friction coefficient");
    const auto   E  = P::get_keyword_or_number(s.text("wall Young's modulus [GPa]"), "rigid");
    const double Ew = E ? units::GPa(*E) : INFINITY;
    die_wall.youngs_modulus = punch.youngs_modulus = Ew;
    die_wall.poisson_ratio = punch.poisson_ratio = s.number("wall Poisson's ratio");
  }

  // ---------------------------------------------------------------- Coupling
  void CouplingParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Coupling");
    P::declare_choice(prm, "scheme", "staggered", coupling_schemes(), "How DEM and FEM exchange (docs/model.md section 9):");
    prm.declare_entry("interval [s]", "30", P::positive(1e6, "s"),
                      "Simulated time between exchanges; the DEM die radius is interpolated in between.");
    prm.declare_entry("tolerance", "1e-8", P::positive(1, ""),
                      "Iterated scheme: converged when |G(e) - e| <= tolerance, e the bore radial strain [-] at the\n"
                      "end of the interval and G(e) the strain the tooling returns for the loads that e produced\n"
                      "(under 30 MPa the bore strain of the graphite die is ~1e-4, so 1e-8 is ~1e-4 relative).");
    prm.declare_entry("max iterations", "20", Integer(1, 1000), "Iterated scheme: iterations per interval at most.");
    prm.declare_entry("Anderson depth", "3", Integer(0, 50), "Iterated scheme: Anderson acceleration subspace (0: plain fixed point).");
    prm.declare_entry("maximum bore strain", "0.05", P::positive(10, ""),
                      "The tooling model is linear, small-strain elasticity: a coupled run whose bore radial strain\n"
                      "passes this value stops with a diagnostic (the graphite die under 30 MPa: ~7e-3).");
    prm.leave_subsection();
  }

  void CouplingParameters::parse(const ParameterHandler &prm)
  {
    const Section s{prm, {"Coupling"}};
    scheme         = coupling_schemes().parse(s.text("scheme"));
    interval       = s.number("interval [s]");
    tolerance      = s.number("tolerance");
    max_iterations = unsigned(s.integer("max iterations"));
    anderson_depth = unsigned(s.integer("Anderson depth"));
    max_bore_strain = s.number("maximum bore strain");
  }

  // ---------------------------------------------------------------- Output
  void OutputParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("history interval [min]", "0.5", P::positive(1e6, "min"),
                      "Simulated time between rows of history.csv.");
    prm.declare_entry("vtk", "false", Bool(), "Write the ParaView time series (particles, contacts, tooling).");
    prm.declare_entry("vtk interval [min]", "10", P::positive(1e6, "min"), "Simulated time between VTK snapshots.");
    prm.declare_entry("vtk contacts", "true", Bool(), "Include the contact network in the VTK output.");
    prm.declare_entry("vtk particle fields", "velocity, force, stress, contacts, neck ratio",
                      dealii::Patterns::MultipleSelection("velocity|force|stress|contacts|neck ratio"),
                      "Particle arrays in the VTK output besides id and radius (comma-separated; a field\n"
                      "left out is neither computed nor written): velocity [m/s], force [N], stress\n"
                      "(tensor and mean, Pa), contacts (coordination, wall and bonded contacts), neck ratio.");
    prm.declare_entry("plots", "true", Bool(), "Write PNG plots at the end of the run (needs gnuplot).");
    prm.declare_entry("progress interval [s]", "5", P::positive(1e6, "s"),
                      "Wall-clock time between progress lines.");
    prm.declare_entry("checkpoint interval [min]", "0", P::non_negative(1e9, "min"),
                      "Simulated time between checkpoints; 0: none (a final one is written on SIGINT/SIGTERM).");
    prm.declare_entry("density core margin [um]", "largest radius",
                      P::KeywordOrNumber("largest radius", "the largest particle radius", P::non_negative(1e6, "um")),
                      "relative_density is the solid fraction of the core, this margin inside the die wall\n"
                      "and the punch faces (docs/model.md section 8); envelope_relative_density is the\n"
                      "reference's envelope density.");
    prm.leave_subsection();
  }

  void OutputParameters::parse(const ParameterHandler &prm)
  {
    const Section s{prm, {"Output"}};
    history_interval    = units::minutes(s.number("history interval [min]"));
    vtk                 = s.flag("vtk");
    vtk_interval        = units::minutes(s.number("vtk interval [min]"));
    vtk_contacts        = s.flag("vtk contacts");
    {
      const std::string f = s.text("vtk particle fields");
      const std::vector<std::string> chosen = split_list(f);
      auto has = [&chosen](const std::string &name) {
        return std::find(chosen.begin(), chosen.end(), name) != chosen.end();
      };
      vtk_velocity = has("velocity"), vtk_force = has("force"), vtk_stress = has("stress");
      vtk_particle_contacts = has("contacts"), vtk_neck_ratio = has("neck ratio");
    }
    plots               = s.flag("plots");
    progress_interval   = s.number("progress interval [s]");
    checkpoint_interval = units::minutes(s.number("checkpoint interval [min]"));
    {
      const auto m = P::get_keyword_or_number(s.text("density core margin [um]"), "largest radius");
      core_margin  = m ? units::micrometre(*m) : -1.0;
    }
  }

  // ---------------------------------------------------------------- Measured data
  void MeasuredDataParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Measured data");
    prm.declare_entry("file", "", Anything(),
                      "Measured densities to compare with (CSV with columns t_heating_min, relative_density; "
                      "relative to the scene file); empty: none.");
    prm.leave_subsection();
  }

  void MeasuredDataParameters::parse(const ParameterHandler &prm, const std::string &dir)
  {
    file = resolve(prm.get({"Measured data"}, "file"), dir);
  }
} // namespace hotpress::scene
