#pragma once
// VTK XML PolyData (.vtp) files of the particles and of the contact network,
// written through vtkXMLPolyDataWriter (raw binary appended data, zlib).
//
// particles: one point and one VTK_VERTEX cell per particle, point data
//   id                 index in the specimen file
//   radius       [m]   current radius r = r0 (1 + alpha (T - T0))
//   display_radius [m] S r: the sphere radius in the file's frame
//   display_diameter [m] 2 S r: the Glyph filter's scale (its sphere has radius
//                      0.5: Scale Array display_diameter, Scale Factor 1)
//   velocity   [m/s]   3 components (rotated into the frame)
//   force        [N]   3 components, last total force (rotated)
//   stress      [Pa]   6 components xx yy zz xy yz xz, Love-Weber average,
//                      compressive + (rotated; see particle_fields.h)
//   mean_stress [Pa]   trace/3 of stress
//   coordination       particle-particle contacts
//   wall_contacts      contacts with die and punches
//   bonded_contacts    bonded (sintering) contacts: the sintering state
//   neck_ratio         mean a/rbar of the bonded contacts (0: none)
// contacts: the particle centres as points (point data id, radius) and one
//   VTK_LINE cell per contact between the two centres, cell data
//   normal_force [N] (compressive +), neck_radius [m] (0 unless bonded),
//   neck_ratio (a/rbar), bonded (0/1), broken (0/1).
// Both carry field data TimeValue [s] (read by ParaView as the time) and
// display_scale (S). Every array carries its unit as VTK metadata
// (vtkDataArray::UNITS_LABEL: m, m/s, N, Pa, s; "1" for counts and ratios).

#include "dem/engine/dem_system.h"
#include "viz/display_frame.h"
#include "viz/particle_fields.h"

#include <string>

namespace hotpress::viz
{
  /// Which particle arrays are written (id, radius and display radius always).
  struct ParticleOutput
  {
    bool velocity   = true; ///< velocity [m/s]
    bool force      = true; ///< force [N]
    bool stress     = true; ///< stress tensor and mean stress [Pa] (not computed when off)
    bool contacts   = true; ///< coordination, wall and bonded contacts
    bool neck_ratio = true; ///< mean neck ratio a/rbar
  };

  /// Writes @p file (throws std::runtime_error if VTK cannot write it). The
  /// file appears complete or not at all (written aside, then renamed).
  void write_particles_vtp(const std::string &file, const dem::DemSystem &system,
                           const ParticleFields &fields, const DisplayFrame &frame,
                           double time_s, const ParticleOutput &output = {});

  /// Writes @p file (throws std::runtime_error if VTK cannot write it).
  void write_contacts_vtp(const std::string &file, const dem::DemSystem &system,
                          const ContactNetwork &contacts, const DisplayFrame &frame,
                          double time_s);
} // namespace hotpress::viz
