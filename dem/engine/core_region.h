#pragma once
// The solid fraction of a wall-free core region of the specimen
// (docs/model.md section 8.6).
//
// The core is the coaxial cylinder r <= R_c, z_min <= z <= z_max, a margin m
// inside the die wall and the punch faces: R_c = R_w - m, z_min = z_bottom + m,
// z_max = z_top - m. Its solid volume counts each sphere's part inside the
// core, and each overlap lens once (inclusion-exclusion to second order):
//
//   V_s = sum_p |B_p ∩ C| - sum_contacts |B_i ∩ B_j ∩ C|,   rho_core = V_s / |C|.
//
// Where three spheres overlap, the triple overlap is subtracted once too
// often, so V_s is a lower bound of the union's volume (Bonferroni): rho_core
// never exceeds the true solid fraction of the union, which cannot exceed 1.
// With Sintering/triple overlaps (the mass balance to third order) each
// triple overlap |B_i ∩ B_j ∩ B_k| of touching spheres is added back once,
// whole where its radical centre lies in the core (docs/model.md section 8.6).
//
// How each term is computed (not by centres):
//  * |B ∩ C|: spheres wholly inside or outside are classified exactly; for a
//    sphere cut by the core's surface the volume is the integral over z of
//    the exact area of the slice disk inside the core's circle (two-circle
//    intersection, closed form), by Gauss-Legendre quadrature on the pieces
//    between the heights where the slice circle is tangent to the core
//    circle (the integrand is smooth inside each piece; at a tangency it
//    behaves as |z - z*|^{3/2}). The plane cuts z_min, z_max are limits of
//    the integral, exact. Measured error with 12 points per piece (after a cosine
//    substitution that smooths the tangency ends): below
//    1e-6 of the sphere's volume (tests/dem/engine/test_core_region.cc).
//  * |B_i ∩ B_j ∩ C|: lenses wholly inside or outside (their bounding ball
//    about the intersection circle) exactly; a lens cut by the core's surface
//    by a product quadrature over its two caps (Gauss-Legendre along the lens
//    axis, in the radius of each slice disk, and a uniform rule in angle),
//    counting the weights of the points inside the core: error of order the
//    quadrature spacing times the cut lens volume; measured below 5e-3 of the
//    lens volume on plane cuts, and the cut lenses are a small fraction of
//    all lenses, so its effect on rho_core is below 1e-5.

#include <cstddef>

namespace hotpress::dem
{
  class DemSystem;

  /// The core cylinder r <= radius, z_min <= z <= z_max about the die axis.
  struct CoreRegion
  {
    double radius = 0.0, z_min = 0.0, z_max = 0.0; ///< [m]
    bool   empty() const { return !(radius > 0.0) || !(z_max > z_min); }
    double volume() const;                          ///< [m^3]
  };

  /// Area of the intersection of a circle of radius r1 centred at the origin
  /// and one of radius r2 whose centre is at distance d [m^2].
  double circle_intersection_area(double r1, double r2, double d);

  /// |B ∩ C| of the sphere centred at (x, y, z) with radius r [m^3].
  double sphere_in_core(const CoreRegion &core, double x, double y, double z, double r);

  /// |B_i ∩ B_j ∩ C| of the lens of two spheres [m^3].
  double lens_in_core(const CoreRegion &core, const double ci[3], double ri, const double cj[3],
                      double rj);

  struct CoreSolidFraction
  {
    CoreRegion  core;
    double      solid_volume   = 0.0; ///< V_s [m^3]
    double      fraction       = 0.0; ///< V_s / |C| (NaN when the core is empty)
    std::size_t spheres_cut    = 0;   ///< spheres cut by the core's surface
    std::size_t lenses_counted = 0;   ///< overlap lenses subtracted (wholly or in part)
    std::size_t triples_counted = 0;  ///< triple overlaps added (those whose radical centre is in the core)
  };

  /// The core of @p system's die, @p margin [m] inside its walls (an empty
  /// region when there is no die, or when the margin leaves nothing).
  CoreRegion core_region(const DemSystem &system, double margin);

  /// The solid fraction of the core: particles at their current radii, each
  /// overlap lens (from the current centre distances) counted once.
  CoreSolidFraction core_solid_fraction(const DemSystem &system, const CoreRegion &core);
} // namespace hotpress::dem
