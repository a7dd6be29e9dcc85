#include "run/history_columns.h"

#include "common/csv.h"
#include "common/units.h"

#include <cmath>

namespace hotpress::run
{
  namespace
  {
    using Source = HistoryRowSource;
    std::string num(const double v) { return format_number(v, 10); }
    std::string MPa(const double v) { return num(units::to_MPa(v)); }
    double      to_C(const double T) { return units::kelvin_to_celsius(T); }

    using Columns = std::vector<HistoryColumn>;

    void add_common(Columns &c)
    {
      c.push_back({"time_s", [](const Source &s) { return num(s.loop.t); }});
      c.push_back({"time_min", [](const Source &s) { return num(s.loop.t / 60.0); }});
      c.push_back({"stage", [](const Source &s) { return std::string(coupling::stage_name(s.schedule.stage())); }});
      c.push_back({"temperature_C", [](const Source &s) { return num(to_C(s.schedule.temperature(s.loop.t))); }});
      c.push_back({"target_stress_MPa", [](const Source &s) { return MPa(s.schedule.pressure(s.loop.t)); }});
    }

    /// The tooling state of a row is that of the last exchange, solved at the
    /// temperature of the end of its interval (staggered) or now (tooling only).
    void add_tooling_state(Columns &c, const bool coupled)
    {
      c.push_back({"tooling_temperature_C", [](const Source &s) { return num(to_C(s.interface.last_loads.temperature)); }});
      // coupled: the interface strain the DEM uses at the row's time (interpolated
      // between exchanges, docs/model.md section 9); tooling only: the tooling's own
      c.push_back({"bore_radial_strain", [coupled](const Source &s) {
                     return num(coupled ? s.interface.bore.at(s.loop.t) : s.interface.tooling_state.bore_radial_strain);
                   }});
      c.push_back({"bore_radial_displacement_m",
                   [](const Source &s) { return num(s.interface.tooling_state.bore_radial_displacement); }});
      c.push_back({"ram_travel_m", [](const Source &s) { return num(s.interface.tooling_state.ram_travel); }});
      c.push_back({"max_von_mises_MPa", [](const Source &s) { return MPa(s.interface.tooling_state.max_von_mises); }});
      c.push_back({"max_hoop_stress_MPa", [](const Source &s) { return MPa(s.interface.tooling_state.max_hoop_stress); }});
    }

    void add_tooling_only(Columns &c)
    {
      add_common(c);
      c.push_back({"die_radial_stress_MPa", [](const Source &s) { return MPa(s.interface.last_loads.radial_stress); }});
      c.push_back({"wall_shear_stress_MPa", [](const Source &s) { return MPa(s.interface.last_loads.wall_shear_stress); }});
      add_tooling_state(c, /*coupled=*/false);
    }

    void add_particles(Columns &c, const HistoryContent &content)
    {
      add_common(c);
      // m: the measurements of the row; ref: the initial state
      auto m = [](const Source &s) -> const dem::Measurements & { return s.loop.current; };
      c.push_back({"punch_stress_MPa", [m](const Source &s) { return MPa(m(s).top_stress); }});
      c.push_back({"bottom_punch_stress_MPa", [m](const Source &s) { return MPa(m(s).bottom_stress); }});
      c.push_back({"die_radial_stress_MPa", [m](const Source &s) { return MPa(m(s).radial_stress); }});
      c.push_back({"wall_shear_stress_MPa", [m](const Source &s) { return MPa(m(s).wall_shear_stress); }});
      // the solid fraction of the wall-free core, lenses counted once; the
      // reference's envelope density beside it (docs/model.md §8)
      c.push_back({"relative_density", [m](const Source &s) { return num(m(s).relative_density); }});
      c.push_back({"envelope_relative_density", [m](const Source &s) { return num(m(s).envelope_relative_density); }});
      c.push_back({"densification_rate_per_s", [](const Source &s) { return num(s.loop.densification_rate); }});
      // shrinkage phi = now / initial
      c.push_back({"phi_x", [m](const Source &s) { return num(m(s).radius_x / s.reference->radius_x); }});
      c.push_back({"phi_y", [m](const Source &s) { return num(m(s).radius_y / s.reference->radius_y); }});
      c.push_back({"phi_z", [m](const Source &s) { return num(m(s).height / s.reference->height); }});
      c.push_back({"phi_V", [m](const Source &s) { return num(m(s).volume / s.reference->volume); }});
      c.push_back({"specimen_height_m", [m](const Source &s) { return num(m(s).height); }});
      c.push_back({"radius_x_m", [m](const Source &s) { return num(m(s).radius_x); }});
      c.push_back({"radius_y_m", [m](const Source &s) { return num(m(s).radius_y); }});
      c.push_back({"punch_travel_m",
                   [](const Source &s) { return num(s.has_die ? s.z_top0 - s.dem->walls().z_top : 0.0); }});
      c.push_back({"particle_radius_scale", [](const Source &s) { return num(s.dem->radius_scale()); }});
      c.push_back({"die_radius_m", [](const Source &s) { return num(s.has_die ? s.dem->walls().radius : 0.0); }});
      c.push_back({"coordination", [m](const Source &s) { return num(m(s).coordination); }});
      c.push_back({"contacts", [m](const Source &s) { return std::to_string(m(s).contacts); }});
      c.push_back({"fraction_bonded", [m](const Source &s) { return num(m(s).fraction_bonded); }});
      c.push_back({"mean_neck_ratio", [m](const Source &s) { return num(m(s).mean_neck_ratio); }});
      c.push_back({"neck_ratio_p10", [m](const Source &s) { return num(m(s).neck_ratio_p10); }});
      c.push_back({"neck_ratio_p50", [m](const Source &s) { return num(m(s).neck_ratio_p50); }});
      c.push_back({"neck_ratio_p90", [m](const Source &s) { return num(m(s).neck_ratio_p90); }});
      c.push_back({"fraction_capped", [m](const Source &s) { return num(m(s).fraction_capped); }});
      // mass conservation: mean radius growth g - 1 and the solid volume's error
      c.push_back({"radius_growth", [m](const Source &s) { return num(m(s).mean_growth); }});
      c.push_back({"solid_volume_error", [m](const Source &s) { return num(m(s).solid_volume_error); }});
      c.push_back({"kinetic_elastic_ratio", [m](const Source &s) { return num(m(s).energy_ratio); }});
      c.push_back({"time_step_s", [](const Source &s) { return num(s.loop.dt); }});
      c.push_back({"mass_scaling", [](const Source &s) { return num(s.dem->mass_scaling()); }});
      // 1 while the equal-period mass scaling is on (docs/model.md section 6.6)
      c.push_back({"equal_period", [](const Source &s) { return std::string(s.dem->equal_period() ? "1" : "0"); }});
      c.push_back({"steps", [](const Source &s) { return std::to_string(s.loop.steps); }});
      c.push_back({"wall_time_s", [](const Source &s) { return num(s.wall_time); }});
      if (content.two_particles)
        {
          c.push_back({"centre_distance_m", [](const Source &s) {
                         const auto &P = s.dem->particles();
                         return num(std::sqrt(std::pow(P.x[1] - P.x[0], 2) + std::pow(P.y[1] - P.y[0], 2) +
                                              std::pow(P.z[1] - P.z[0], 2)));
                       }});
          // the current neck radius a = a0 radius_scale of the bonded pair (0 unbonded)
          c.push_back({"neck_radius_m", [](const Source &s) {
                         const auto &C = s.dem->pairs();
                         return num(C.size() && !C.maxwell.empty() && (C.flags[0] & dem::PairContacts::bonded)
                                      ? C.maxwell.neck[0] * s.dem->radius_scale() : 0.0);
                       }});
        }
      if (content.coupled)
        {
          add_tooling_state(c, /*coupled=*/true);
          c.push_back({"exchanges", [](const Source &s) { return std::to_string(s.interface.exchanges); }});
          c.push_back({"interface_iterations", [](const Source &s) { return std::to_string(s.interface.last_iterations); }});
          c.push_back({"interface_residual", [](const Source &s) { return num(s.interface.last_residual); }});
        }
    }
  } // namespace

  HistoryTable::HistoryTable(const HistoryContent &content)
  {
    if (content.particles)
      add_particles(columns_, content);
    else
      add_tooling_only(columns_);
  }

  std::vector<std::string> HistoryTable::names() const
  {
    std::vector<std::string> n;
    n.reserve(columns_.size());
    for (const auto &c : columns_)
      n.push_back(c.name);
    return n;
  }

  std::vector<std::string> HistoryTable::row(const HistoryRowSource &source) const
  {
    std::vector<std::string> r;
    r.reserve(columns_.size());
    for (const auto &c : columns_)
      r.push_back(c.value(source));
    return r;
  }
} // namespace hotpress::run
