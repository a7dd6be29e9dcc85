#include "run/run_summary.h"

#include "common/csv.h"
#include "common/units.h"

#include <algorithm>

namespace hotpress::run
{
  void record_row(RunStatistics &s, const RowInstant &row)
  {
    const auto &m = row.m;
    using coupling::Stage;
    if (row.stage != Stage::loading && std::fabs(row.densification_rate) > std::fabs(s.max_rate))
      s.max_rate = row.densification_rate, s.rho_at_max_rate = m.relative_density, s.t_max_rate = row.t,
      s.T_max_rate = row.temperature;
    s.max_energy_ratio = std::max(s.max_energy_ratio, row.stage == Stage::loading ? 0.0 : m.energy_ratio);
    // the pressure is not held: the specimen shrinks faster than the punch may follow
    const double target = row.target;
    const bool   held = row.stage == Stage::heating || row.stage == Stage::holding || row.stage == Stage::cooling;
    if (held && row.has_die && target > 0.0 && m.top_stress < 0.8 * target &&
        (s.worst_pressure_ratio < 0.0 || m.top_stress / target < s.worst_pressure_ratio))
      {
        s.worst_pressure_ratio = m.top_stress / target;
        s.worst_pressure_time  = row.t;
      }
    // not quasi-static: kinetic energy above the elastic energy of the packing
    // (kinetic energy above the elastic energy in 3 history rows running:
    // a transient, e.g. at activation, is not flagged)
    s.dynamic_rows = held && row.has_die && m.energy_ratio > 1.0 ? s.dynamic_rows + 1 : 0;
    if (s.dynamic_rows >= 3 && m.energy_ratio > s.worst_dynamic_ratio)
      s.worst_dynamic_ratio = m.energy_ratio, s.worst_dynamic_time = row.t, s.dynamic_without_load = !(target > 0.0);
  }

  std::vector<std::string> diagnostics(const RunStatistics &s)
  {
    std::vector<std::string> w;
    if (s.worst_pressure_ratio >= 0.0)
      w.push_back("the punch stress fell to " + format_number(100.0 * s.worst_pressure_ratio, 3) +
                  " % of the target at t = " + format_number(s.worst_pressure_time / 60.0, 4) +
                  " min: the specimen shrank faster than the punch may follow; raise 'Pressure "
                  "control/maximum punch speed [um/min]' or lower 'Process/heating rate [degC/min]'");
    if (s.worst_dynamic_ratio > 0.0 && s.dynamic_without_load)
      w.push_back("kinetic/elastic energy ratio " + format_number(s.worst_dynamic_ratio, 3) + " at t = " +
                  format_number(s.worst_dynamic_time / 60.0, 4) +
                  " min without load: with no pressure and no gravity nothing holds the packing together "
                  "and the particles drift apart instead of sintering; set a small 'Process/pressure "
                  "[MPa]' (e.g. 0.05)");
    else if (s.worst_dynamic_ratio > 0.0)
      w.push_back("kinetic/elastic energy ratio " + format_number(s.worst_dynamic_ratio, 3) +
                  " under load at t = " + format_number(s.worst_dynamic_time / 60.0, 4) +
                  " min: the packing was not quasi-static there; lower 'Time integration/mass scaling' "
                  "or 'Process/heating rate [degC/min]'");
    return w;
  }

  std::string stage_end_json(const coupling::Stage ended, const double t, const dem::Measurements &m,
                             const double T)
  {
    Json st                = Json::object();
    st["stage_ended"]      = coupling::stage_name(ended);
    st["time_s"]           = t;
    st["relative_density"] = m.relative_density;
    st["temperature_C"]    = units::kelvin_to_celsius(T);
    st["energy_ratio"]     = m.energy_ratio;
    return st.dump(0);
  }

  std::string not_at_rest_warning(const double energy_ratio)
  {
    return "heating started after Process/max load hold time [min] although the "
           "packing was not at rest (kinetic/elastic energy " +
           format_number(energy_ratio, 3) + ")";
  }

  Json results_json(const SummaryInputs &in)
  {
    Json        r = Json::object();
    const auto &s = in.stats;
    if (in.reference)
      {
        const auto &m   = in.loop.current;
        const auto &ref = *in.reference;
        r["final_relative_density"]                  = m.relative_density;
        r["mass_relative_change"]                    = in.mass_relative_change;
        r["initial_relative_density"]                = ref.relative_density;
        r["max_densification_rate_per_s"]            = s.max_rate;
        r["relative_density_at_max_rate"]            = s.rho_at_max_rate;
        r["time_of_max_rate_s"]                      = s.t_max_rate;
        r["temperature_at_max_rate_C"]               = units::kelvin_to_celsius(s.T_max_rate);
        r["final_phi_V"]                             = m.volume / ref.volume;
        r["final_phi_z"]                             = m.height / ref.height;
        r["final_mean_neck_ratio"]                   = m.mean_neck_ratio;
        r["final_fraction_bonded"]                   = m.fraction_bonded;
        r["max_kinetic_elastic_ratio_after_loading"] = s.max_energy_ratio;
        r["steps"]                                   = in.loop.steps;
        r["simulated_time_s"]                        = in.loop.t;
        r["heating_start_s"]                         = in.heating_start;
        r["stopped_early"]                           = in.loop.stopped_early;
        r["interrupted"]                             = in.loop.interrupted;
        r["neighbour_rebuilds"]                      = in.counters.rebuilds;
        r["neighbour_list_extensions"]               = in.counters.list_extensions;
        r["bonds_formed"]                            = in.counters.bonds_formed;
        r["bonds_broken"]                            = in.counters.bonds_broken;
        r["threads"]                                 = in.threads;
        Json st                                      = Json::array();
        for (const auto &x : s.stages)
          st.push_back(Json::raw(x));
        r["stages"] = st;
      }
    else // tooling-only: how the run ended, as for particle runs
      {
        r["stopped_early"] = in.loop.stopped_early;
        r["interrupted"]   = in.loop.interrupted;
      }
    if (in.tooling)
      {
        r["exchanges"]                   = in.interface.exchanges;
        r["final_bore_radial_strain"]    = in.interface.tooling_state.bore_radial_strain;
        r["final_ram_travel_m"]          = in.interface.tooling_state.ram_travel;
        r["interface_balance_rel_error"] = s.balance_error;
        if (in.iterated)
          {
            r["max_interface_iterations"] = s.max_iterations_used;
            r["unconverged_intervals"]    = s.unconverged_intervals;
          }
      }
    return r;
  }
} // namespace hotpress::run
