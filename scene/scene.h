#pragma once
// The scene: a parameter file (deal.II ParameterHandler .prm) that says what
// is simulated, in a process engineer's units (degC, MPa, min, um), and
// decides which modules run. One struct per subsection, each with a
// declare()/parse() pair; everything inside is SI.
//
//   subsection Run             mode (dem | coupled | tooling), title, threads
//   subsection Specimen        where the particles come from (file, generated,
//                              two particles, one particle)
//   subsection Process         the schedule: T(t), p(t) (process_schedule.h)
//   subsection Powder          NiAl properties, 'derived' from physics by default
//   subsection Contact         Kelvin-Voigt law: damping, friction
//   subsection Sintering       Maxwell law options
//   subsection Die             rigid-die bore expansion, wall friction/elasticity
//   subsection Time integration  mass scaling, time-step safety factor, skin
//   subsection Pressure control  the upper-punch servo
//   subsection Tooling         the deal.II die/punch model (fem/tooling_parameters.h)
//   subsection Coupling        exchange interval, staggered or iterated
//   subsection Output          what is written and how often
//   subsection Measured data   a measurement to compare with

#include "coupling/process_schedule.h"
#include "dem/engine/dem_parameters.h"
#include "dem/engine/pressure_servo.h"
#include "dem/specimen/size_distribution.h"
#include "dem/specimen/specimen_generator.h"
#include "fem/tooling_parameters.h"
#include "material/niai_material.h"

#include <deal.II/base/parameter_handler.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hotpress::scene
{
  /// A user input error: the message names the file, the entry, the value
  /// and what is allowed. Thrown before anything is written.
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  enum class RunMode
  {
    dem,     ///< particles in a rigid die (no FEM)
    coupled, ///< particles with the deal.II tooling model
    tooling  ///< the tooling alone under a prescribed history (no particles)
  };

  struct RunParameters
  {
    std::string   title;
    RunMode       mode    = RunMode::dem;
    int           threads = 0;
    int           threads_from_particles = 3000; ///< threads = 0: one thread below this many particles
    std::uint64_t seed    = 1;
    double        stop_time = 0.0; ///< [s]; 0: the whole process
    /// The run stops with a diagnostic when the relative density passes this
    /// (the envelope density passes 1 late in holding, docs/model.md "Measurements").
    double        max_relative_density = 1.25;
    static void   declare(dealii::ParameterHandler &prm);
    void          parse(const dealii::ParameterHandler &prm);
  };

  enum class SpecimenSource
  {
    file,
    generate,
    two_particles,
    single_particle
  };

  enum class DistributionKind
  {
    log_normal,
    number_table,
    volume_table
  };

  struct SpecimenParameters
  {
    SpecimenSource source = SpecimenSource::file;
    std::string    file;               ///< resolved path of the specimen file
    dem::GeneratorParameters generation;
    DistributionKind distribution = DistributionKind::log_normal;
    double median_diameter   = 3.35e-6, sigma_ln = 0.6;
    double minimum_diameter  = 1.5e-6, maximum_diameter = 19.5e-6;
    std::string table_file;            ///< resolved path of a size table
    double particle_diameter = 5.0e-6; ///< two/single particle scenes [m]
    double initial_overlap   = 0.0;    ///< two-particle scene [m]
    static void declare(dealii::ParameterHandler &prm);
    void parse(const dealii::ParameterHandler &prm, const std::string &scene_directory);
    /// The size distribution the generator samples.
    dem::SizeDistribution size_distribution() const;
  };

  struct ProcessParameters
  {
    coupling::ScheduleParameters schedule;
    static void        declare(dealii::ParameterHandler &prm);
    void               parse(const dealii::ParameterHandler &prm);
  };

  struct PowderParameters
  {
    /// The powder of the run. reference_temperature comes from
    /// Process/room temperature (link_sections()).
    material::PowderMaterial material;
    /// The inputs of the derivation: the NiAl table's, with the entries of
    /// this subsection that enter it (theoretical density, E(T), nu(T), GB width).
    material::NiAlInputs niai_inputs;
    /// The 'derived' entries this scene leaves derived (the others it gives).
    std::vector<std::string> derived;
    static void declare(dealii::ParameterHandler &prm);
    /// Reads subsection Powder and derives what is 'derived' from niai_inputs.
    void        parse(const dealii::ParameterHandler &prm);
    /// Checks the material once every value is in (after link_sections()).
    void        validate() const;
  };

  /// Contact, Sintering, Time integration and Pressure control subsections,
  /// mapped onto the DEM engine's parameter structs. dem.integration.threads
  /// (Run/threads) and dem.die_wall, dem.punch (subsection Die) come from
  /// other subsections (link_sections()).
  struct DemSectionParameters
  {
    dem::DemParameters              dem;
    dem::PressureServoParameters    servo;
    static void declare(dealii::ParameterHandler &prm);
    void        parse(const dealii::ParameterHandler &prm);
  };

  enum class BoreExpansion
  {
    graphite, ///< the mean CTE table of Tooling/Graphite
    constant, ///< a constant CTE
    none      ///< a die that does not expand
  };

  struct DieParameters
  {
    BoreExpansion bore_expansion = BoreExpansion::graphite;
    double        bore_cte       = 3.0e-6; ///< [1/K] when constant
    /// Tooling-only runs: radial stress on the bore as a fraction of the
    /// axial stress (the lateral stress ratio of a powder, K0).
    double        tooling_radial_stress_ratio = 0.5;
    dem::WallMaterial die_wall; ///< the bore as the particles' contact partner
    dem::WallMaterial punch;    ///< the punch faces as the particles' contact partners
    static void   declare(dealii::ParameterHandler &prm);
    void          parse(const dealii::ParameterHandler &prm);
  };

  enum class CouplingScheme
  {
    staggered,
    iterated
  };

  struct CouplingParameters
  {
    CouplingScheme scheme          = CouplingScheme::staggered;
    double         interval        = 30.0;  ///< exchange interval [s]
    double         tolerance       = 1e-6;  ///< interface residual (bore strain) [-]
    unsigned       max_iterations  = 20;
    unsigned       anderson_depth  = 3;
    /// Largest |bore radial strain| the linear (small-strain) tooling model is
    /// used at; beyond it a coupled run stops with a diagnostic [-].
    double         max_bore_strain = 0.05;
    static void    declare(dealii::ParameterHandler &prm);
    void           parse(const dealii::ParameterHandler &prm);
  };

  struct OutputParameters
  {
    double history_interval    = 30.0;  ///< [s]
    bool   vtk                 = false;
    double vtk_interval        = 600.0; ///< [s]
    bool   vtk_contacts        = true;
    bool   vtk_velocity = true, vtk_force = true, vtk_stress = true; ///< particle arrays written
    bool   vtk_particle_contacts = true, vtk_neck_ratio = true;
    bool   plots               = true;
    double progress_interval   = 5.0;   ///< wall-clock [s] between progress lines
    double checkpoint_interval = 0.0;   ///< simulated [s]; 0: off
    /// Margin of the density's core region from the die wall and the punch
    /// faces [m]; < 0: the largest particle radius (docs/model.md section 8).
    double core_margin         = -1.0;
    static void declare(dealii::ParameterHandler &prm);
    void        parse(const dealii::ParameterHandler &prm);
  };

  struct MeasuredDataParameters
  {
    std::string file; ///< resolved path, empty: none
    static void declare(dealii::ParameterHandler &prm);
    void        parse(const dealii::ParameterHandler &prm, const std::string &scene_directory);
  };

  struct Scene
  {
    std::string            file;      ///< the scene file as given
    std::string            directory; ///< its directory (relative paths resolve here)
    RunParameters          run;
    SpecimenParameters     specimen;
    ProcessParameters      process;
    PowderParameters       powder;
    DemSectionParameters   dem;
    DieParameters          die;
    fem::ToolingParameters tooling;
    CouplingParameters     coupling;
    OutputParameters       output;
    MeasuredDataParameters measured;
    std::string            prm_as_run;  ///< the full scene, overrides applied (PRM)
    std::string            json_as_run; ///< the same as JSON
    std::vector<std::string> sources;   ///< the scene file and the files it includes

    /// Every file a run of the scene reads (the scene and its includes, the
    /// specimen, size table and measured data it names): what --force keeps.
    std::vector<std::string> input_files() const;

    bool needs_particles() const { return run.mode != RunMode::tooling; }
    bool needs_tooling() const { return run.mode != RunMode::dem; }
    /// Whether any contact can ever sinter (decides if sintering state is built).
    bool can_sinter() const;
  };

  /// Declares every subsection (also used by 'hotpress params').
  void declare_scene(dealii::ParameterHandler &prm);

  /// The values one subsection gives another, passed in this one place after
  /// every subsection is parsed (each parse() reads its own subsection only):
  ///   Process/room temperature -> powder.material.reference_temperature (radii are r0 there)
  ///   Run/threads              -> dem.dem.integration.threads
  ///   Die (walls)              -> dem.dem.die_wall, dem.dem.punch
  void link_sections(Scene &scene);

  /// Reads, validates and converts a scene file; each override is
  /// "Subsection/Sub/entry=value" and goes through the same validation.
  /// Throws InputError with one clear message.
  Scene load_scene(const std::string &filename, const std::vector<std::string> &overrides = {});

  // ---- checks of a scene against what a run can do (scene_limits.cc), all
  //      run by load_scene; each throws InputError naming the entry to change

  /// The longest simulated time a run of @p scene spans [s] (the loading
  /// hold at its maximum; Run/stop time if earlier).
  double simulated_span(const Scene &scene);
  /// Every clock-advancing interval must advance the clock over the span in
  /// double precision and not give an absurd number of rows, snapshots,
  /// checkpoints or exchanges; the message gives the smallest allowed value.
  void check_intervals(const Scene &scene);
  /// A process temperature at or above the powder's melting point is refused.
  void check_melting(const Scene &scene);
  /// What a run of the scene needs in memory [bytes], and for what.
  struct MemoryEstimate
  {
    double bytes = 0.0, particles = 0.0, tooling = 0.0, tooling_unknowns = 0.0;
  };
  MemoryEstimate memory_estimate(const Scene &scene, std::size_t particles);
  /// The machine's physical memory [bytes] (0 if unknown).
  double physical_memory_bytes();
  /// Refuses a run whose estimate exceeds 80 % of @p available bytes.
  void check_memory(const Scene &scene, std::size_t particles, double available);

  /// Splits "A/B/entry [a/b]=value" into path, entry and value ('/' inside
  /// brackets belongs to the entry name). Throws InputError.
  struct Override
  {
    std::vector<std::string> path;
    std::string              entry, value;
  };
  Override parse_override(const std::string &text);
} // namespace hotpress::scene
