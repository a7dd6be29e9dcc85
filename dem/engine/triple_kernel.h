#pragma once
// The triple overlaps of a sweep of the mass balance on vector lanes
// (docs/model.md section 4.8): the triangles of bonds are gathered into a
// batch (structure of arrays), and triple_faces (dem/contact/triple_overlap.h)
// runs over the whole batch, eight triangles at a time on AVX-512
// (triple_kernel.cc). The triangles that are not generic (no two points
// common to the three surfaces: 0.2 % of those evaluated on the bonded bench)
// are left to the caller's quadrature.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hotpress::dem
{
  struct TripleBatch
  {
    std::vector<std::uint32_t> p, a, b;                   ///< the triangle's particles (p the least index)
    std::vector<double>        r_p, r_a, r_b;             ///< their radii [m]
    std::vector<double>        d_pa, d_pb, d_ab;          ///< the lenses' centre distances [m]
    std::vector<double>        volume, area_p, area_a, area_b; ///< T [m^3] and the faces' areas [m^2] (triple_faces)
    std::vector<double>        generic;                   ///< 1 where the closed form holds, else 0

    std::size_t size() const { return p.size(); }
    void        clear()
    {
      for (auto *v : {&p, &a, &b})
        v->clear();
      for (auto *v : {&r_p, &r_a, &r_b, &d_pa, &d_pb, &d_ab})
        v->clear();
    }
    void push(const std::uint32_t ip, const std::uint32_t ia, const std::uint32_t ib, const double rp, const double ra,
              const double rb, const double dpa, const double dpb, const double dab)
    {
      p.push_back(ip), a.push_back(ia), b.push_back(ib);
      r_p.push_back(rp), r_a.push_back(ra), r_b.push_back(rb);
      d_pa.push_back(dpa), d_pb.push_back(dpb), d_ab.push_back(dab);
    }
  };

  /// volume, area_p, area_a, area_b and generic of every triangle of @p batch.
  void compute_triple_faces(TripleBatch &batch);
} // namespace hotpress::dem
