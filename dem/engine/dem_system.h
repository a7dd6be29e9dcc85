#pragma once
// The DEM engine: particles, contacts with history, walls, the contact laws
// and the explicit time integration (docs/model.md §3 Kelvin-Voigt contacts,
// §4 sintering contacts, §6 time integration, §7 walls).
//
// One step (symplectic Euler / leap-frog form of velocity Verlet):
//   1. rebuild the neighbour lists if a particle, radius or wall moved more
//      than the skin allows (history carried over);
//   2. pair forces, each contact independently from committed history, into
//      per-contact buffers (parallel over contacts);
//   3. wall forces likewise (parallel over wall contacts);
//   4. the contacts' forces added to their particles in contact order, the
//      walls' after (each thread its range of the list, the sides crossing
//      into later ranges first), then v += F/m dt, w += T/I dt, x += v dt
//      (parallel over the ranges' particles);
//   5. wall reactions summed serially in a fixed order;
//   6. the punch faces move by their prescribed velocities, z += v dt.
// Because every sum has a fixed order, results are bitwise identical for any
// number of threads.
//
// The laws are composed once (KelvinVoigt for pairs and for each wall,
// MaxwellSintering for bonds) and fed each contact's kinematics
// (contact_kinematics.h), constants and history. The member functions are
// spread over dem_system.cc (set-up, temperature, step), pair_forces.cc,
// wall_forces.cc, integration.cc, time_step.cc, dem_state.cc and
// neighbor_search.cc.

#include "dem/contact/kelvin_voigt.h"
#include "dem/contact/maxwell_sintering.h"
#include "dem/engine/dem_parameters.h"
#include "dem/engine/maxwell_store.h"
#include "dem/engine/particles.h"
#include "dem/engine/triangles.h"
#include "dem/engine/triple_kernel.h"
#include "dem/engine/walls.h"
#include "dem/specimen/specimen.h"

#include <cstdint>
#include <memory>
#include <tuple>
#include <vector>

namespace hotpress::dem
{
  /// Contacts between particle pairs within the neighbour cutoff: structure of
  /// arrays, sorted by (i, j), i < j. Per-contact constants, history and the
  /// last step's results live side by side (ARCHITECTURE.md 2: constants,
  /// kinematics and history are kept apart and passed explicitly).
  /// A particle's centre and radius in one 32-byte record, for the contact
  /// kernel's loads (pair_kernel.cc; a copy of the particle store's, made
  /// each step).
  struct alignas(32) PackedCentre
  {
    double x, y, z, r;
  };

  struct PairContacts
  {
    enum Flag : std::uint8_t
    {
      touching = 1, ///< positive overlap at the last step
      bonded   = 2, ///< a sintering (Maxwell) contact
      broken   = 4  ///< a bond that broke: Kelvin-Voigt about its kept viscous offset
    };
    // identity and constants (built with the list)
    std::vector<std::uint32_t> i, j;
    std::vector<double>        sqrt_R0; ///< sqrt(R*) at T0
    std::vector<double>        m_star;  ///< mass-scaled effective mass [kg]
    // history
    std::vector<double>        sx, sy, sz; ///< tangential spring [m] (KV) / tangential force [N] (bonded)
    std::vector<std::uint8_t>  flags;
    MaxwellStore               maxwell;    ///< allocated only when sintering can occur
    // results of the last step (the per-contact forces only with several
    // threads or the contact kernel)
    std::vector<double> fx, fy, fz; ///< force on i [N]
    std::vector<double> cx, cy, cz; ///< n x F_t [N]; torque on i = l_i c, on j = l_j c
    std::vector<double> li, lj;     ///< lever arms [m]
    std::vector<double> fn;         ///< net normal force, compressive + [N]
    std::size_t size() const { return i.size(); }
    /// Every member, for checkpoints (run/checkpoint.h).
    auto tie()
    {
      return std::tie(i, j, sqrt_R0, m_star, sx, sy, sz, flags, maxwell, fx, fy, fz, cx, cy, cz, li,
                      lj, fn);
    }
  };

  /// Candidate particles of one wall and their contact history.
  struct WallContacts
  {
    std::vector<std::uint32_t> p;             ///< particle index, increasing
    std::vector<double>        sx, sy, sz;    ///< tangential spring [m]
    std::vector<std::uint8_t>  touching;
    std::vector<double>        fx, fy, fz, tx, ty, tz; ///< force/torque on the particle
    std::vector<double>        fn, kn, ft_axial;       ///< for the reactions
    std::size_t size() const { return p.size(); }
    /// Every member, for checkpoints (run/checkpoint.h).
    auto tie() { return std::tie(p, sx, sy, sz, touching, fx, fy, fz, tx, ty, tz, fn, kn, ft_axial); }
  };

  /// Counters of what the engine did (for progress, summaries and benchmarks).
  struct DemCounters
  {
    std::uint64_t steps           = 0;
    std::uint64_t rebuilds        = 0;
    /// Neighbour-list updates that listed a few fast particles' new
    /// neighbours instead of a rebuild (extend_neighbours).
    std::uint64_t list_extensions = 0;
    std::uint64_t bonds_formed    = 0;
    std::uint64_t bonds_broken    = 0;
    /// Particles whose free surface ran out (their bonds stopped sintering).
    std::uint64_t surfaces_exhausted = 0;
    /// Bond updates the contact kernel completed (pair_kernel.cc); the rest
    /// of the contacts' updates went through the general loop.
    std::uint64_t kernel_bonds = 0;
  };

  class DemSystem
  {
  public:
    /// Builds the particle store from a specimen (radii at T0) and sets the
    /// walls to the specimen's die. Throws std::invalid_argument on bad input.
    DemSystem(const Specimen &specimen, const material::PowderMaterial &material,
              const DemParameters &parameters);
    ~DemSystem();
    DemSystem(const DemSystem &)            = delete;
    DemSystem &operator=(const DemSystem &) = delete;

    /// Uniform temperature [K]: radii r = r0 (1 + alpha (T - T0)) and the
    /// temperature-dependent moduli and diffusivity.
    void   set_temperature(double T);
    double temperature() const { return temperature_; }

    DieWalls       &walls() { return walls_; }
    const DieWalls &walls() const { return walls_; }

    /// One time step of length dt [s]; the punch faces move by v dt.
    void step(double dt);
    /// Stable time step C min sqrt(m*/k) over current contacts (with the
    /// tangential/rotational mode), capped by max_time_step [s].
    double stable_time_step() const;

    const WallReactions &reactions() const { return reactions_; }
    const ParticleStore &particles() const { return particles_; }
    ParticleStore       &particles_mutable() { return particles_; }
    const PairContacts  &pairs() const { return pairs_; }
    const WallContacts  &wall_contacts(unsigned w) const { return wall_[w]; }
    const material::PowderMaterial &material() const { return material_; }
    const DemParameters  &parameters() const { return parameters_; }
    const DemCounters    &counters() const { return counters_; }
    double                time() const { return time_; }
    /// Current E* of a particle pair and of a particle with wall w [Pa].
    double pair_modulus() const { return E_star_pp_; }
    double wall_modulus(unsigned w) const { return E_star_w_[w]; }
    double radius_scale() const { return radius_scale_; }
    /// D_eff of the sintering law now, activation weight included [m^3/s].
    double effective_diffusivity() const { return D_eff_; }
    /// D_eff at temperature @p T [K] (0 below T_act or without sintering) [m^3/s].
    double effective_diffusivity_at(double T) const;
    /// w(T) of the smooth activation, 0 below T_act, 1 above the interval
    /// (docs/model.md section 4.10).
    double activation_weight(double T) const;
    int    threads() const { return threads_; }
    /// The body acceleration [m/s^2, along -z]: the generator's settling
    /// force, and in a process run the same force handed over to the punch
    /// while loading (docs/model.md section 7).
    void   set_gravity(double g) { gravity_ = g; }
    /// Changes the mass scaling to beta: masses and moments of inertia become
    /// beta m and beta (2/5) m r0^2 (as built); made heavier, the particles
    /// keep their momenta, made lighter their velocities, so the switch never
    /// adds kinetic energy. The stable time step changes with
    /// sqrt(beta): ask stable_time_step() again (docs/model.md section 6).
    void   set_mass_scaling(double beta);
    double mass_scaling() const { return mass_scaling_; }
    /// Turns the equal-period mass scaling (docs/model.md section 6.6) on or
    /// off: the particles below the median radius r_m get (r_m/r0)^2 more
    /// mass and moment of inertia, or lose it; each particle made heavier
    /// keeps its momentum, made lighter its velocity (no kinetic energy is
    /// added). Ask stable_time_step() again.
    void set_equal_period(bool on);
    bool equal_period() const { return period_radius_ > 0.0; }
    /// The wall reactions of the current state without advancing it (the
    /// forces of a zero-length step; every state is left as it was).
    WallReactions reactions_at_rest();
    /// Background damping time tau [s] (0: off).
    void set_background_damping(double tau) { parameters_.integration.background_damping_time = tau; }
    /// Largest particle speed [m/s].
    double max_speed() const;
    /// Turns friction on or off (generation); restores the scene's values when false.
    void set_friction_override(bool frictionless);
    /// Affine axial contraction of the particle positions about z = z0,
    /// z -> z0 + (1 + strain)(z - z0) (the homogeneous part of a contracting
    /// boundary; used by the specimen generator).
    void apply_axial_strain(double z0, double strain);
    /// Forces a neighbour-list rebuild at the next step.
    void invalidate_neighbours() { must_rebuild_ = true; }

    /// Everything that evolves: particles, contact lists with their history,
    /// walls, neighbour-list reference state, counters, time, temperature.
    /// A copy taken before a trial step and restored to reject it (iterated
    /// coupling), or written to a checkpoint. The laws and parameters are not
    /// state: they come from the scene.
    struct State
    {
      ParticleStore                     particles;
      PairContacts                      pairs;
      std::array<WallContacts, n_walls> wall;
      std::vector<std::uint32_t>        incidence_start, incidence;
      WallReactions                     reactions;
      DemCounters                       counters;
      DieWalls                          walls, walls_ref;
      std::vector<double>               x_ref, y_ref, z_ref;
      double scale_ref = 1.0, max_disp2 = 0.0, growth_dr = 0.0, activation_reached = 0.0;
      bool   must_rebuild = true;
      double temperature = 0.0, time = 0.0, gravity = 0.0;
      double background_damping_time = 0.0;
      double mass_scaling = 1.0, period_radius = 0.0;
      /// Every member (save/restore and checkpoints use this one list).
      auto tie()
      {
        return std::tie(particles, pairs, wall, incidence_start, incidence, reactions,
                        counters, walls, walls_ref, x_ref, y_ref, z_ref, scale_ref, max_disp2,
                        growth_dr, activation_reached, must_rebuild, time, gravity,
                        background_damping_time, temperature, mass_scaling, period_radius);
      }
    };
    /// The solid volume of the particles as the mass conservation counts it:
    /// each sphere less its caps of the lenses its bonds' viscous overlaps
    /// made, sum_p [V(r_p) - sum cap_p(r_i, r_j, d_v)], d_v = r_i + r_j - delta_v
    /// [m^3] (docs/model.md §4); and the solid volume the particles' masses
    /// hold at this temperature, sum_p V(r0_p s).
    double solid_volume() const;
    double mass_volume() const;

    State save_state() const;
    void  restore_state(const State &s);

  private:
    auto state_members(); ///< std::tie of the members a State holds (dem_system.cc)
    /// The map carrying the walls at the neighbour build onto the walls now:
    /// radial stretch l_r about the axis, axial stretch l_z from the bottom
    /// face (z_b0 at the build, z_b now); s = max(0, 1 - min(l_r, l_z)).
    struct WallMap
    {
      double l_r = 1.0, l_z = 1.0, z_b = 0.0, z_b0 = 0.0, s = 0.0;
    };
    WallMap wall_map() const;
    /// Keeps the neighbour lists valid for this step (docs/model.md section
    /// 6.6): nothing while the displacement bounds hold; else the few
    /// particles that moved far get their new neighbours listed
    /// (extend_neighbours), or the lists are rebuilt.
    void update_neighbour_lists();
    void rebuild_neighbours();
    /// Re-anchors the particles @p fast at the walls' map of where they are
    /// and lists the pairs and wall contacts they are now within reach of
    /// (neighbor_search.cc); @p dr bounds the radii's change since the build [m].
    void extend_neighbours(const std::vector<std::uint32_t> &fast, const WallMap &A, double dr);
    /// The pair list of @p keys (sorted), history carried over from the list it replaces.
    void install_pairs(const std::vector<std::uint64_t> &keys);
    /// Wall @p w's candidates @p near (sorted), history carried over.
    void install_wall_candidates(unsigned w, const std::vector<std::uint32_t> &near);
    template <bool Sintering, bool Scatter>
    void compute_pair_forces(double dt);
    /// Whether the contact kernel (pair_kernel.cc) applies: in the cold
    /// state to every contact, in the sintering state to the bonds (without
    /// a tangential viscosity of the bonds).
    bool pair_kernel_applies(bool sintering) const;
    /// Thread t of T's share of centres_ (and velocities_) from the
    /// particle store (pair_kernel.cc; sized by the caller).
    void pack_centres(bool with_velocities, int t, int T);
    /// The contact kernel: every bond that holds this step, into the
    /// per-contact buffers; marks them in kernel_done_ for
    /// compute_pair_forces, which takes the rest, to skip.
    void compute_pair_kernel(double dt);
    /// The contact kernel of the cold state: every contact (the touching
    /// ones compacted into kernel_touching_ and computed eight at a time);
    /// each range of split_contact_ (one thread: the whole list) with its
    /// count in touching_count_; @p scatter: their forces added to the
    /// particles (one thread), else left in kernel_results_ for integrate().
    void compute_cold_kernel(double dt, bool scatter);
    /// The results of the touching contacts touching[0, n) from their
    /// places offset + m of kernel_results_: the friction springs and normal
    /// forces to the contacts; @p scatter: the forces added to the particles
    /// in contact order too (integration.cc); else the places of those that
    /// cross out of range @p r (its first contact is offset) are noted.
    void take_touching_results(const std::uint32_t *touching, std::size_t n, std::size_t offset,
                               bool scatter, std::size_t r);
    /// The wall contacts' forces: each wall's list by the scalar loop, or
    /// with 'vector kernel' by compute_wall_kernel.
    void compute_wall_forces(double dt);
    /// The contacts of wall @p w on vector lanes (wall_kernel.cc).
    /// (its contacts [begin, end): one thread's share)
    void compute_wall_kernel(unsigned w, double dt, std::size_t begin, std::size_t end);
    /// Thread t of T: its share of every wall's contacts on vector lanes
    /// (called inside a region: compute_wall_forces, or the contact kernels'
    /// own, which take the walls with the pairs).
    void compute_wall_kernel_shares(double dt, int t, int T);
    /// The wall contacts' forces added to particles [begin, end), walls in
    /// order, each wall's contacts in particle order.
    void add_wall_forces(std::size_t begin, std::size_t end);
    void sum_wall_reactions();
    /// Where integrate() finds the contacts' forces: already summed on the
    /// particles (one thread), in the per-contact buffers, or in the cold
    /// kernel's compacted results.
    enum class ForceSource
    {
      summed,
      contacts,
      touching
    };
    /// The contact ranges of the threads: range r holds contacts
    /// [split_contact_[r], split_contact_[r + 1]), those whose particle i is
    /// in [split_particle_[r], split_particle_[r + 1]), about m/T each; and
    /// the contacts crossing into later ranges (once per list).
    void split_contacts();
    /// Range r's contacts' forces from @p source added to the particles in
    /// contact order: @p cross false, every i side and the j sides within
    /// the range's particles; true, the j sides beyond them (integration.cc).
    void add_range_forces(ForceSource source, std::size_t r, bool cross);
    /// One thread with the bonds' kernel: the per-contact forces added to
    /// the particles (zeroed before) in contact order (integration.cc).
    void scatter_pair_forces();
    /// The leapfrog update. With several threads each first sums the forces
    /// of the particles of its ranges (@p source): the cross sides of every
    /// range, in contact order, by one thread, then each range's own, then
    /// the walls, so every particle's sum is the one thread's, bit for bit.
    /// @p zeroed: the particles' sums are zeros already (several threads).
    void integrate(double dt, ForceSource source, bool zeroed);
    /// Thread t of T zeroes the force and torque sums of its ranges' particles.
    void zero_particle_sums(int t, int T);
    void conserve_mass();
    /// The triple overlaps of the bonds into the balance (mass_conservation.cc).
    void add_triple_overlaps();

    ParticleStore  particles_;
    material::PowderMaterial material_;
    DemParameters  parameters_;
    DieWalls       walls_;
    PairContacts   pairs_;
    std::array<WallContacts, n_walls> wall_;
    /// Per particle: offsets into incidence_ (CSR); incidence entries are
    /// 2*pair + side (side 1: the particle is j).
    std::vector<std::uint32_t> incidence_start_, incidence_;
    WallReactions reactions_;
    DemCounters   counters_;

    // laws composed once
    KelvinVoigt                      pair_law_;
    std::array<KelvinVoigt, n_walls> wall_law_;
    std::unique_ptr<MaxwellSintering> maxwell_; ///< null when no sintering can occur

    // state at the last neighbour build
    std::vector<double> x_ref_, y_ref_, z_ref_;
    std::vector<double> displacement2_; ///< scratch of integrate(): squared displacements since the build [m^2]
    double              scale_ref_ = 1.0;
    DieWalls            walls_ref_;
    double              max_r0_     = 0.0;
    double              min_r0_     = 0.0;
    double              median_r0_  = 0.0; ///< the specimen's median reference radius r_m [m]
    double              period_radius_ = 0.0; ///< r_m while the equal-period mass scaling is on; 0: off [m] (state)
    /// The equal-period factor of particle p, max(1, (r_m/r0)^2) with r_m =
    /// @p period_radius (1 when 0).
    double period_factor(std::size_t p, double period_radius) const;
    /// Masses and moments of inertia for beta and the equal-period radius
    /// (0: off); momenta kept where a particle gets heavier, velocities where
    /// it gets lighter.
    void   set_masses(double beta, double period_radius);
    double              max_inv_mass_ = 0.0; ///< follows mass_scaling_
    double              mass_scaling_ = 1.0;  ///< beta now (state)
    double              max_disp2_  = 0.0; ///< since the last build, from the integrator
    double              growth_dr_  = 0.0; ///< largest radius growth since the last build [m]
    bool                must_rebuild_ = true;

    // temperature-dependent globals
    double temperature_      = 293.15;
    double radius_scale_     = 1.0;
    double sqrt_scale_       = 1.0;
    double E_star_pp_        = 0.0, G_star_pp_ = 0.0;
    std::array<double, n_walls> E_star_w_{}, G_star_w_{};
    double D_eff_            = 0.0;
    double activation_weight_ = 0.0;  ///< w(T) of the smooth activation (diffusivity)
    double activation_reached_ = 0.0; ///< the highest w reached (driving force, friction release); state
    bool   diffusion_active_ = false;
    double gravity_          = 0.0;
    double time_             = 0.0;
    int    threads_          = 1;
    // the contacts the contact kernel computed this step (scratch, not state)
    std::vector<std::uint8_t> kernel_done_;
    std::vector<double>       kernel_spring_force_;
    std::vector<std::uint32_t> kernel_touching_; ///< the touching contacts of the cold kernel, per contact range
    std::vector<std::size_t>   touching_count_;  ///< how many in each range (several threads)
    std::vector<std::size_t>   split_contact_;   ///< split_contacts()
    std::vector<std::uint32_t> split_particle_;
    std::vector<std::uint32_t> cross_contacts_;  ///< the contacts whose j is beyond their range's particles
    std::vector<std::uint32_t> touching_cross_;  ///< their places in each range's compacted results (cold kernel)
    std::vector<std::size_t>   cross_count_;     ///< how many in each range
    std::uint64_t list_generation_ = 0, split_generation_ = ~std::uint64_t(0); ///< (a rebuild or restore: a new split)
    std::array<std::vector<double>, 12> kernel_results_; ///< their results by place in kernel_touching_
    std::vector<PackedCentre> centres_;          ///< the particles' centres and radii, packed (pack_centres)
    std::vector<PackedCentre> velocities_;       ///< their velocities (vx, vy, vz, 0), packed alike
    std::array<std::vector<double>, 13>        kernel_inputs_; ///< the touching contacts' inputs by place (cold kernel)
    std::array<std::vector<std::uint32_t>, 2> kernel_ends_;   ///< their particles i, j by place
    bool                      kernel_pass_ = false;
    /// Whether bonds may hold friction springs (the activation interval ran
    /// or a state was restored): the bonds' kernel clears them once after it
    /// (pair_kernel.cc; scratch, not state).
    bool                      bond_springs_set_ = true;
    // scratch of conserve_mass() (not state)
    std::vector<double>       grown_, lens_volume_, lens_distance_, lens_share_i_, lens_area_i_, lens_area_j_;
    Adjacency                 lens_adjacency_; ///< bonds with a lens, for their triangles
    TriangleList              lens_triangles_; ///< their triangles, while the pair list and lens_kept_ stay
    std::vector<std::uint8_t> lens_kept_;      ///< which contacts had a lens when they were found
    std::uint64_t             lens_triangles_generation_ = ~std::uint64_t(0); ///< list_generation_ then
    /// A triangle's shared volume and each particle's dT/dr (add_triple_overlaps)
    struct TripleRecord
    {
      std::uint32_t p, a, b;
      double        volume, area_p, area_a, area_b;
    };
    std::vector<std::vector<TripleRecord>> triple_records_; ///< per thread
    std::vector<TripleBatch>               triple_batches_; ///< per thread: the triangles of the sweep (triple_kernel.h)
    /// A particle's balance in a sweep: its share of its lenses (less its
    /// triples'), the derivative, its sphere's area and what the sweep does.
    struct Balance
    {
      double lost = 0.0, dlost = 0.0, sphere_area = 0.0;
      int    state = 0; ///< 0: no lens, no growth; 1: exhausted; 2: a Newton step
    };
    std::vector<Balance> balance_; ///< (with the triple overlaps: the balances before the Newton steps)
    std::vector<std::uint8_t> exhausted_, regrown_; ///< (regrown_: the growth changed in this sweep)
  };

  /// Whether the engine was compiled with fused multiply-adds, which the
  /// general loops contract and the contact kernels do not (their results
  /// then differ in the last bits; without FMA they are the same bits).
  bool engine_contracts_fma();
} // namespace hotpress::dem
