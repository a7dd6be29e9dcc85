#pragma once
// The process schedule (docs/model.md section 1): temperature T(t) and punch stress p(t)
// through the stages of uniaxial hot pressing, all in one simulation:
//   loading    at room temperature, p ramped 0 -> p over the loading time,
//              then held until the packing is at rest (at least the hold time);
//   heating    at the heating rate to the sintering temperature, p held;
//   holding    at the sintering temperature for the holding time, p held;
//   cooling    at the cooling rate to the final temperature, p held;
//   unloading  p ramped p -> 0 over the unloading time, then a short rest.
// An isothermal schedule (free sintering, two-particle scenes) has a single
// holding stage at a constant temperature and stress.
//
// The schedule is a small state machine: the end of the loading hold depends
// on the packing being at rest, so the stage and its start time are state
// (advanced by update(), saved in checkpoints), never inferred from t == 0.
// Times in s, temperatures in K, stresses in Pa.

#include <string>

namespace hotpress::coupling
{
  enum class Stage
  {
    loading,
    heating,
    holding,
    cooling,
    unloading,
    finished
  };
  const char *stage_name(Stage s);

  enum class ScheduleKind
  {
    hot_pressing,
    isothermal
  };

  struct ScheduleParameters
  {
    ScheduleKind kind                 = ScheduleKind::hot_pressing;
    double room_temperature           = 293.15;  ///< [K]
    double pressure                   = 30.0e6;  ///< p [Pa]
    double loading_time               = 180.0;   ///< ramp 0 -> p [s]
    double load_hold_time             = 60.0;    ///< minimum hold after the ramp [s]
    double max_load_hold_time         = 600.0;   ///< heating starts at the latest then [s]
    double rest_energy_ratio          = 1.0e-3;  ///< "at rest": kinetic/elastic below this
    /// The specimen's settling body force (the generator's) is kept at t = 0
    /// and faded out linearly over the loading ramp, so the punch takes the
    /// load over instead of the packing springing back (docs/model.md section 7).
    bool   settling_force_handover    = true;
    double heating_rate               = 0.25;    ///< [K/s] (15 degC/min)
    double sintering_temperature      = 1673.15; ///< Ts [K]
    double holding_time               = 1800.0;  ///< ts [s]
    double cooling_rate               = 1.0 / 6.0; ///< [K/s] (10 degC/min)
    double final_temperature          = 293.15;  ///< end of cooling [K]
    double unloading_time             = 60.0;    ///< ramp p -> 0 [s]
    double unloaded_rest_time         = 30.0;    ///< after unloading [s]
    double isothermal_temperature     = 1673.15; ///< [K]
    double isothermal_duration        = 3600.0;  ///< [s]
  };

  class ProcessSchedule
  {
  public:
    explicit ProcessSchedule(const ScheduleParameters &p);

    /// Advances the stage if the current one has ended at time t; @p at_rest
    /// tells whether the loading hold may end. Returns true on a stage change.
    bool update(double t, bool at_rest);

    Stage  stage() const { return stage_; }
    double stage_start() const { return stage_start_; }
    /// Prescribed temperature [K] and punch stress [Pa] at t in the current stage.
    double temperature(double t) const;
    double pressure(double t) const;
    /// Start of heating [s] (NaN before heating began).
    double heating_start() const { return heating_start_; }
    /// Estimated end time [s] (exact once heating has started).
    double estimated_end() const;
    /// Highest temperature the schedule reaches [K].
    double peak_temperature() const;
    const ScheduleParameters &parameters() const { return p_; }

    /// State for checkpoints.
    struct State
    {
      Stage  stage;
      double stage_start, heating_start;
    };
    State state() const { return {stage_, stage_start_, heating_start_}; }
    void  set_state(const State &s);

    /// Durations of the fixed-length stages [s].
    double heating_duration() const;
    double cooling_duration() const;

  private:
    ScheduleParameters p_;
    Stage              stage_;
    double             stage_start_   = 0.0;
    double             heating_start_;
  };
} // namespace hotpress::coupling
