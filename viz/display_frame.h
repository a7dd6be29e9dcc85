#pragma once
// Where the particles are drawn: the DEM frame (micrometres, press axis z)
// or the die frame of the tooling output (millimetres, the axisymmetric (r, z)
// mesh written by deal.II in the VTK x-y plane, press axis = VTK y).
//
// The display choice (docs/viz.md, "Particles and die together"): the DEM
// specimen stands for the real compact but is ~1e2 times smaller and of a
// different aspect ratio (e.g. 58 um x 98 um for a 20 mm x 5 mm compact). In
// the die frame the particles are drawn a second time, scaled by ONE factor S
// (spheres stay spheres) and rotated so that the press axis is VTK y:
//
//   (X, Y, Z) = (S x,  Y_0 + S (z - z_min),  -S y)     (a rotation: det = +1)
//   S   = min(R_bore / R_dem,  H_real / H_dem)
//   Y_0 = z_b + (H_real - S H_dem) / 2
//
// R_dem is the DEM die radius (or the particles' lateral envelope without a
// die), H_dem the particles' envelope height (as in dem::measure), z_b the
// compact bottom (lower punch face) and H_real the real compact height. The
// specimen fills the limiting dimension of the real compact and is centred in
// the other: with the shipped specimens (taller than wide, the compact much
// wider than tall) it is a column on the press axis that spans exactly the
// real compact's height, between the punch faces.

#include "dem/engine/dem_system.h"
#include "viz/particle_fields.h"

#include <array>

namespace hotpress::viz
{
  using Vector3 = std::array<double, 3>;

  /// A similarity map x -> offset + S Q x with Q the identity or the rotation
  /// (x, y, z) -> (x, z, -y); vectors and tensors are rotated, not scaled.
  struct DisplayFrame
  {
    double  scale    = 1.0;   ///< S [-]
    bool    die_axes = false; ///< apply Q: the press axis z becomes VTK y
    Vector3 offset{};         ///< [m], after scaling and rotation

    static DisplayFrame identity() { return DisplayFrame{}; }

    Vector3 rotate(const double x, const double y, const double z) const
    {
      return die_axes ? Vector3{{x, z, -y}} : Vector3{{x, y, z}};
    }
    Vector3 point(const double x, const double y, const double z) const
    {
      const Vector3 q = rotate(x, y, z);
      return {{offset[0] + scale * q[0], offset[1] + scale * q[1], offset[2] + scale * q[2]}};
    }
    /// Q sigma Q^T in the order xx, yy, zz, xy, yz, xz.
    SymmetricTensor rotate(const SymmetricTensor &s) const
    {
      if (!die_axes)
        return s;
      // rows of Q: X = x, Y = z, Z = -y
      return {{s[0], s[2], s[1], s[5], -s[4], -s[3]}};
    }
  };

  /// The die frame of the map above for the current state of @p system.
  /// Throws std::invalid_argument unless bore radius and compact height are
  /// positive and the system has particles.
  DisplayFrame die_frame(const dem::DemSystem &system, double compact_bottom_m,
                         double bore_radius_m, double compact_height_m);
} // namespace hotpress::viz
