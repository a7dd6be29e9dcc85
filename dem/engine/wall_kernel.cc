// DemSystem: the wall contacts' forces on vector registers.
//
// A wall's list holds the particles within the skin of it, most of them
// touching (the die bore of process I: 400-500 of about 620), and every
// contact takes the same arithmetic: the wall as partner j of infinite
// radius and mass (contact_kinematics.h), the Kelvin-Voigt law of the wall
// (kelvin_voigt.h: Hertz spring, damping, no tension, the Coulomb spring of
// coulomb_friction.h in its branch-free form). wall_lanes runs it over a
// wall's whole list, eight contacts at a time on AVX-512 (the particle
// state gathered by index), and keeps the results of the contacts that
// touch; the others get zero force and lose their spring, as in the scalar
// loop (wall_forces.cc), which takes over with 'vector bond kernel = false'.
// The same functions of the laws, other rounding: this file is compiled
// without FMA contraction (dem/CMakeLists.txt), so that the vector body and
// the scalar remainder round alike and a contact gets the same bits
// whichever lane or thread computes it; the compiler's report goes to
// wall_kernel.vec.txt in the build directory.

#include "dem/engine/dem_system.h"

#include <cmath>

namespace hotpress::dem
{
  namespace
  {
    struct WallArrays
    {
      const double        *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz, *r, *growth, *inv_mass;
      const std::uint32_t *p;
      double              *sx, *sy, *sz;
      std::uint8_t        *touching;
      double *fx, *fy, *fz, *tx, *ty, *tz, *fn, *kn, *ft_axial;
    };

    /// The contacts [begin, end) of wall W (die_wall, bottom_punch, top_punch).
    template <unsigned W>
    void wall_lanes(const WallArrays &arrays, const DieWalls &walls, const KelvinVoigt &law, const double E_star,
                    const double G_star, const double dt, const std::size_t begin, const std::size_t end)
    {
      const WallArrays A = arrays; // (the pointers in registers)
      const double     R = walls.radius, R_rate = walls.radius_rate;
      const double     z_face = W == bottom_punch ? walls.z_bottom : walls.z_top;
      const double     v_face = W == bottom_punch ? walls.v_bottom : walls.v_top;
      const double     kt_factor = law.tangential_stiffness_factor(E_star, G_star);
#pragma GCC ivdep
      for (std::size_t k = begin; k < end; ++k)
        {
          const std::uint32_t p = A.p[k];
          const double        r = A.r[p] / A.growth[p]; // r0 s: growth does not push into the tooling
          // the wall as partner (bore_partner, face_below, face_above)
          double nx = 0.0, ny = 0.0, nz = 0.0, delta, wvx = 0.0, wvy = 0.0, wvz = 0.0;
          if constexpr (W == die_wall)
            {
              const double rho = std::sqrt(A.x[p] * A.x[p] + A.y[p] * A.y[p]);
              delta            = rho + r - R;
              const bool off_axis = rho > 0.0;
              nx = off_axis ? A.x[p] / rho : 1.0, ny = off_axis ? A.y[p] / rho : 0.0;
              wvx = R_rate * nx, wvy = R_rate * ny;
            }
          else if constexpr (W == bottom_punch)
            delta = z_face - (A.z[p] - r), nz = -1.0, wvz = v_face;
          else
            delta = A.z[p] + r - z_face, nz = 1.0, wvz = v_face;
          const bool on = delta > 0.0;
          // wall_kinematics: l_i = r - delta, v_r = v - v_wall + (l_i w) x n
          const double l  = r - delta;
          const double ax = l * A.wx[p], ay = l * A.wy[p], az = l * A.wz[p];
          const double vrx = (A.vx[p] - wvx) + (ay * nz - az * ny);
          const double vry = (A.vy[p] - wvy) + (az * nx - ax * nz);
          const double vrz = (A.vz[p] - wvz) + (ax * ny - ay * nx);
          const double vn  = vrx * nx + vry * ny + vrz * nz;
          const Vec3d  vt{vrx - vn * nx, vry - vn * ny, vrz - vn * nz};
          // the Kelvin-Voigt law (KelvinVoigt::force) with R* = r, m* = m
          const double m_star = 1.0 / A.inv_mass[p];
          const double a_H    = std::sqrt(r * (on ? delta : 0.0));
          const double k_n    = KelvinVoigt::normal_stiffness(E_star, a_H);
          const double Fe     = HertzNormal::force_from_stiffness(k_n, delta);
          const double Fn     = std::max(Fe + law.damping().force(m_star, k_n, vn), 0.0);
          const double k_t    = kt_factor * a_H; // 8 G* a_H or ratio k_n (a select on the law's flag does not vectorise)
          Vec3d        spring{A.sx[k], A.sy[k], A.sz[k]};
          bool         sliding;
          const Vec3d  Ft = law.friction().template update<true>(spring, {nx, ny, nz}, vt, dt, k_t, m_star, Fn, sliding);
          A.touching[k] = on;
          A.sx[k] = on ? spring.x : 0.0, A.sy[k] = on ? spring.y : 0.0, A.sz[k] = on ? spring.z : 0.0;
          A.fx[k] = on ? -Fn * nx + Ft.x : 0.0;
          A.fy[k] = on ? -Fn * ny + Ft.y : 0.0;
          A.fz[k] = on ? -Fn * nz + Ft.z : 0.0;
          A.tx[k] = on ? l * (ny * Ft.z - nz * Ft.y) : 0.0; // l_i n x F_t
          A.ty[k] = on ? l * (nz * Ft.x - nx * Ft.z) : 0.0;
          A.tz[k] = on ? l * (nx * Ft.y - ny * Ft.x) : 0.0;
          A.fn[k] = on ? Fn : 0.0, A.kn[k] = on ? k_n : 0.0, A.ft_axial[k] = on ? Ft.z : 0.0;
        }
    }
  } // namespace

  void DemSystem::compute_wall_kernel(const unsigned w, const double dt, const std::size_t begin,
                                      const std::size_t end)
  {
    const ParticleStore &Pp = particles_;
    WallContacts        &C  = wall_[w];
    const WallArrays     A{Pp.x.data(),  Pp.y.data(),  Pp.z.data(),  Pp.vx.data(), Pp.vy.data(), Pp.vz.data(),
                       Pp.wx.data(), Pp.wy.data(), Pp.wz.data(), Pp.r.data(),  Pp.growth.data(),
                       Pp.inv_mass.data(), C.p.data(), C.sx.data(), C.sy.data(), C.sz.data(),
                       C.touching.data(), C.fx.data(), C.fy.data(), C.fz.data(), C.tx.data(), C.ty.data(),
                       C.tz.data(), C.fn.data(), C.kn.data(), C.ft_axial.data()};
    const auto lanes = w == die_wall ? wall_lanes<die_wall> : w == bottom_punch ? wall_lanes<bottom_punch>
                                                                                : wall_lanes<top_punch>;
    lanes(A, walls_, wall_law_[w], E_star_w_[w], G_star_w_[w], dt, begin, end);
  }
} // namespace hotpress::dem
