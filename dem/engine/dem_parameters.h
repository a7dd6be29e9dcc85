#pragma once
// Parameters of the DEM engine (SI). The scene layer (coupling/) declares and
// parses them from the scene file, in process-engineer units.

#include "dem/contact/kelvin_voigt.h"
#include "dem/contact/maxwell_sintering.h"
#include "dem/engine/walls.h"
#include "material/powder_material.h"

namespace hotpress::dem
{
  /// Kelvin-Voigt contact law for compaction, heating and cooling (docs/model.md §3):
  /// F_n = max(F_e + c_n vn, 0), c_n = 2 xi sqrt(m* k_n); |F_t| <= mu F_n.
  struct ContactParameters
  {
    double              damping_ratio            = 0.3; ///< xi, fraction of critical
    double              friction                 = 0.3; ///< particle-particle mu
    TangentialStiffness tangential_stiffness     = TangentialStiffness::mindlin;
    double              tangential_ratio         = 0.8; ///< k_t/k_n when ratio
    double              tangential_damping_ratio = 0.3; ///< xi_t
  };

  /// The sintering stage (docs/model.md §4): Maxwell bonds,
  /// F_M = F_e(delta_e) = eta d(delta_v)/dt, eta = pi a^4 / (8 D_eff).
  struct SinteringParameters
  {
    bool   enabled = true; ///< build sintering state at all (false: never bond)
    /// Tangential viscous resistance of bonded contacts as a fraction of the
    /// normal viscosity (Parhami-McMeeking-type); 0 = off, as in the reference.
    double tangential_viscosity_fraction = 0.0;
    /// Bonded particles keep their mass: radii grow for the lens volumes of
    /// their bonds (docs/model.md §4); false: the reference's model.
    bool      mass_conservation = true;
    /// Steps between two sweeps of the mass conservation: each sweep adds the
    /// growth of the steps since the last one (its per-step bound scaled
    /// with it); the radii change on the flow's time scale, minutes, not
    /// the step's (docs/model.md section 4.8; 30 since the triple overlaps,
    /// whose cost grows with the sweeps) [-].
    unsigned  mass_conservation_interval = 30;
    /// A particle whose free surface falls below this fraction of its sphere
    /// (no room left for the matter its necks move) ends the sintering of its
    /// bonds [-] (with mass conservation).
    double    minimum_free_surface = 0.01;
    /// The balance counts the volume three spheres share (inclusion-exclusion
    /// to third order, docs/model.md section 4.8), and the core density with
    /// it; false: lenses only.
    bool      triple_overlaps = true;
    /// A particle whose radius grew by this factor has given its matter to its
    /// necks (a small particle absorbed between large ones): its bonds stop
    /// sintering and it keeps its radius [-] (with mass conservation).
    double    maximum_radius_growth = 1.25;
    /// The largest relative radius change of one step [-]: the growth never
    /// outpaces the contacts' elastic response; a residual left by it is
    /// made up in later steps (solid_volume_error in history.csv shows it).
    double    maximum_growth_per_step = 1.0e-5;
    NeckLimit neck_limit = NeckLimit::smaller_particle;
    /// Smooth activation: the sintering law comes in over this interval above
    /// T_act [K] (docs/model.md §4); 0: at once at T_act (the reference).
    double    activation_interval = 150.0;
    /// A bond whose particles' gap d - r_i - r_j exceeds this (at T0, scaled with
    /// r(T)/r0) breaks and its history is dropped, as if the two had never
    /// touched [m] (docs/model.md section 4.7).
    double    bond_separation_limit = 0.3e-6;
  };

  struct IntegrationParameters
  {
    double   mass_scaling         = 1.0e17; ///< beta
    /// beta while a process run loads its specimen (at most mass_scaling):
    /// loading is a rate-independent rearrangement whose kinetic energy at
    /// the punch's pace grows with beta; the run switches to mass_scaling
    /// when heating starts (docs/model.md section 6).
    double   loading_mass_scaling = 1.0e15;
    /// Slow-flow mass scaling (docs/model.md section 6.6): after loading, beta
    /// rises while the measured kinetic/elastic ratio shows the packing
    /// quasi-static (and, with slow_flow_diffusivity_bound, at most as
    /// (D_ref / D_eff)^2); at most this factor times mass_scaling (1: off).
    double   slow_flow_mass_scaling_cap = 100.0;
    /// Whether beta is also bounded by (D_ref / D_eff)^2 (the build of
    /// 2026-12-18): off, the kinetic/elastic guard alone decides where the
    /// packing is quasi-static enough for heavier particles, which lets beta
    /// rise in the hold once the bonds have stopped flowing (docs/model.md
    /// section 6.6).
    bool     slow_flow_diffusivity_bound = false;
    /// The smallest beta/mass_scaling the same guard may set while the contact
    /// law changes (the activation interval while heating), where the bonds'
    /// first flow would otherwise carry kinetic energy above the quasi-static
    /// bound (1: mass_scaling there) (docs/model.md section 6.6).
    double   activation_mass_scaling_floor = 0.01;
    /// Equal-period mass scaling (docs/model.md section 6.6): a particle of
    /// reference radius r0 below the specimen's median r_m has its scaled mass
    /// multiplied by (r_m / r0)^2 more, so that its contact periods are about
    /// those of the median particle and the smallest no longer set the step.
    /// off: never; on: always; frozen: on from the start, and in a process
    /// run only while no contact can flow (below the activation temperature:
    /// loading, heating and cooling below it, unloading).
    enum class EqualPeriod
    {
      off,
      frozen,
      on
    };
    EqualPeriod equal_period_mass_scaling = EqualPeriod::off;
    /// In the load hold of a process run (after the loading ramp) beta may
    /// rise from loading_mass_scaling towards mass_scaling while the packing
    /// rests, under the kinetic/elastic guard of the slow-flow mass scaling
    /// with half the rest criterion as its bound (docs/model.md section 6.6).
    bool     load_hold_mass_scaling = true;
    /// The cold contacts' and the bonds' forces by the contact kernel on
    /// vector lanes (dem/engine/pair_kernel.cc), and the wall contacts' by theirs
    /// (dem/engine/wall_kernel.cc); false: the general loops for every
    /// contact (the same laws, other rounding; for comparison).
    bool     vector_kernel = true;
    double   safety_factor        = 0.5;    ///< C in dt = C min sqrt(m*/k)
    double   max_time_step        = 10.0;   ///< upper bound on dt [s]
    unsigned time_step_interval   = 50;     ///< steps between dt updates
    double   skin                 = 0.3e-6; ///< neighbour-list skin [m]
    /// Overlap (relative to the smallest radius) assumed for the time step when
    /// there are few contacts, so free flight still resolves impacts [-].
    double   reference_overlap    = 1.0e-3;
    /// The floor applies while the packing has fewer contacts per particle
    /// than this (2 x touching contacts, particle pairs and walls, over the
    /// particles): a loose cloud in free flight, whose impacts the contacts
    /// present cannot foresee. In a packing the contacts the step resolves
    /// bound every particle's motion, and quasi-static contacts form at
    /// overlaps far below the floor's (docs/model.md section 6.6) [-].
    /// Infinity: always (the specimen generator).
    double   floor_coordination   = 2.0;
    /// Background (mass-proportional) viscous damping: velocities and spins
    /// decay as exp(-t/tau); tau = 0 turns it off (the default for process
    /// runs; the specimen generator uses it to bring rattlers to rest) [s].
    double   background_damping_time = 0.0;
    int      threads              = 0;      ///< 0: automatic (threads_from_particles)
    /// With threads = 0: one thread below this many particles, all cores
    /// from it on (a small specimen's step is too short for the threads'
    /// barriers to pay; docs/model.md section 6.6).
    int      threads_from_particles = 3000;
  };

  struct DemParameters
  {
    ContactParameters     contact;
    SinteringParameters   sintering;
    IntegrationParameters integration;
    WallMaterial          die_wall;   ///< the die bore as a contact partner
    WallMaterial          punch;      ///< the punch faces as contact partners
  };
} // namespace hotpress::dem
