#include "dem/engine/particles.h"

#include <cmath>

namespace hotpress::dem
{
  void ParticleStore::add(const double px, const double py, const double pz,
                          const double radius0, const double density, const double mass_scaling,
                          const std::uint32_t identifier)
  {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    for (auto *v : {&vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz})
      v->push_back(0.0);
    r0.push_back(radius0);
    r.push_back(radius0);
    growth.push_back(1.0);
    const double m = density * (4.0 / 3.0) * M_PI * radius0 * radius0 * radius0; // real mass
    mass.push_back(m);
    inv_mass.push_back(0.0);
    inv_inertia.push_back(0.0);
    set_scaled_inertia(mass.size() - 1, mass_scaling);
    id.push_back(identifier);
  }

  void ParticleStore::permute(const std::vector<std::uint32_t> &order)
  {
    auto apply = [&order](auto &v) {
      auto old = v;
      for (std::size_t k = 0; k < order.size(); ++k)
        v[k] = old[order[k]];
    };
    for (auto *v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &r0, &r,
                    &growth, &mass, &inv_mass, &inv_inertia})
      apply(*v);
    apply(id);
  }

  double ParticleStore::total_mass() const
  {
    double m = 0.0;
    for (const double v : mass)
      m += v;
    return m;
  }
} // namespace hotpress::dem
