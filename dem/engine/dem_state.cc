// DemSystem: the evolving state saved and restored as one value (trial and
// commit of the iterated coupling, ARCHITECTURE.md 4; checkpoints).

#include "dem/engine/dem_system.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hotpress::dem
{
  // The evolving members, in the order of State::tie(): saving and restoring
  // (and checkpoints, through State::tie) use one list each side.
  auto DemSystem::state_members()
  {
    return std::tie(particles_, pairs_, wall_, incidence_start_, incidence_,
                    reactions_, counters_, walls_, walls_ref_, x_ref_, y_ref_, z_ref_, scale_ref_,
                    max_disp2_, growth_dr_, activation_reached_, must_rebuild_, time_, gravity_,
                    parameters_.integration.background_damping_time, temperature_, mass_scaling_,
                    period_radius_);
  }

  DemSystem::State DemSystem::save_state() const
  {
    State s;
    s.tie() = const_cast<DemSystem *>(this)->state_members(); // copies only
    return s;
  }

  void DemSystem::restore_state(const State &s)
  {
    if (s.particles.size() != particles_.size())
      throw std::invalid_argument("DemSystem::restore_state: the state has " +
                                  std::to_string(s.particles.size()) + " particles, the system " +
                                  std::to_string(particles_.size()));
    state_members() = const_cast<State &>(s).tie(); // copies only
    bond_springs_set_ = true;                       // (pair_kernel.cc: cleared once if they are zeros)
    ++list_generation_;                             // (the split of the restored lists, split_contacts)
    max_inv_mass_   = *std::max_element(particles_.inv_mass.begin(), particles_.inv_mass.end());
    // the temperature-dependent constants follow from the temperature; the
    // radii are recomputed from r0 by the same formula, so they are bitwise
    // those that were saved
    const double T = temperature_;
    temperature_   = -1.0;
    set_temperature(T);
  }
} // namespace hotpress::dem
