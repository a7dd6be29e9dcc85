#include "run/process_run.h"

#include "common/csv.h"
#include "common/units.h"
#include "run/checkpoint.h"
#include "run/measured_data.h"
#include "run/progress.h"
#include "run/run_output.h"
#include "run/run_state.h"
#include "scene/specimen_source.h"
#include "coupling/sundials_adapter.h"
#include "coupling/tooling.h"
#include "dem/engine/dem_system.h"
#include "dem/engine/measurements.h"
#include "dem/engine/pressure_servo.h"
#include "viz/run_plots.h"
#include "viz/run_visualization.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace hotpress::run
{
  namespace
  {
    std::string num(const double v) { return format_number(v, 10); }
    double      to_C(const double T) { return units::kelvin_to_celsius(T); }

    /// Stops a run with a diagnostic naming the cause and what to change.
    [[noreturn]] void stop(const std::string &cause, const std::string &change)
    {
      throw std::runtime_error("run stopped: " + cause + ". " + change);
    }

  } // namespace

  class ProcessRun
  {
  public:
    ProcessRun(const scene::Scene &scene, const RunOptions &options)
      : scene_(scene), options_(options), schedule_(scene.process.schedule),
        servo_(scene.dem.servo), progress_(scene.output.progress_interval, options.quiet)
    {
      // the earlier of Run/stop time and the caller's stop time (0: none)
      const double a = options.stop_time, b = scene.run.stop_time;
      stop_time_     = a > 0.0 && b > 0.0 ? std::min(a, b) : std::max(a, b);
    }

    RunResult run()
    {
      // a resumed run reads and verifies its whole checkpoint before anything is written
      if (options_.resume)
        parse_checkpoint(read_checkpoint_file(options_.output_dir));
      summary_["scene"]    = Json::raw(scene_.json_as_run);
      summary_["versions"] = version_info();
      write_text_file(options_.output_dir + "/scene.prm", scene_.prm_as_run);
      Json modules = Json::array();
      if (scene_.needs_particles())
        modules.push_back("dem");
      if (scene_.can_sinter())
        modules.push_back("sintering");
      if (scene_.needs_tooling())
        modules.push_back("fem");
      summary_["modules"] = modules;

      {
        auto t = timer_.scope("setup");
        setup();
      }
      {
        auto              t = timer_.scope(scene_.needs_particles() ? "time loop" : "tooling loop");
        const StopSignals signals;
        if (scene_.needs_particles())
          particle_loop();
        else
          tooling_loop();
      }
      progress_.finish();
      finish_summary();
      if (scene_.output.plots)
        {
          auto                  t = timer_.scope("plots");
          const viz::PlotReport p = viz::write_run_plots(options_.output_dir);
          if (!options_.quiet)
            std::printf("plots: %zu written to %s/plots\n", p.files.size(),
                        options_.output_dir.c_str());
          if (!options_.quiet)
            for (const auto &x : p.skipped)
              std::printf("plots: skipped %s\n", x.c_str());
        }
      RunResult r;
      r.summary = summary_;
      if (measured_)
        r.measured = measured_->points(), r.rms_error = measured_->rms_error();
      r.warnings    = s_.warnings;
      r.interrupted = s_.interrupted;
      return r;
    }

  private:
    /// What a trial needs to restore: the run state and every stateful piece.
    struct Snapshot
    {
      RunState                 run;
      dem::DemSystem::State    dem;
      coupling::ProcessSchedule::State   schedule;
      double                   servo_filter = 0.0;
      std::optional<MeasuredComparison> measured;
    };

    // ------------------------------------------------------------------ setup
    void setup()
    {
      if (scene_.output.vtk)
        vis_ = std::make_unique<viz::RunVisualization>(options_.output_dir,
                                                       scene_.output.vtk_contacts, vtk_fields());
      if (scene_.needs_tooling())
        {
          tooling_ = std::make_unique<coupling::Tooling>(scene_.tooling);
          summary_["tooling"]["cells"] = tooling_->n_cells();
          summary_["tooling"]["dofs"]  = tooling_->n_dofs();
        }
      if (!scene_.needs_particles())
        {
          add_tooling_columns();
          history_.open(options_.output_dir + "/history.csv");
          return;
        }
      dem::GeneratorReport report;
      // a resumed run takes the specimen it generated before (the particles
      // themselves come from the checkpoint) instead of generating it again
      const std::string generated = options_.output_dir + "/specimen.csv";
      const bool        reuse     = resumed_ && scene_.specimen.source == scene::SpecimenSource::generate &&
                         std::filesystem::exists(generated);
      const dem::Specimen specimen =
        reuse ? dem::read_specimen(generated) : scene::make_specimen(scene_, options_.quiet, &report);
      if (scene_.specimen.source == scene::SpecimenSource::generate && !reuse)
        {
          dem::write_specimen(options_.output_dir + "/specimen.csv", specimen);
          summary_["generation"]["poured_relative_density"] = report.poured_relative_density;
          summary_["generation"]["fill_height_um"]          = report.height * 1e6;
          summary_["generation"]["steps"]                   = report.steps;
        }
      dem::DemParameters p = scene_.dem.dem;
      p.sintering.enabled  = scene_.can_sinter(); // no sintering state unless it can occur
      dem_ = std::make_unique<dem::DemSystem>(specimen, scene_.powder.material, p);
      dem_->set_temperature(schedule_.temperature(0.0));
      // the generated pack settled with gravity; a process run has none (MODEL.md 6)
      dem_->set_gravity(0.0);
      R0_      = dem_->walls().radius;
      has_die_ = dem_->walls().present[dem::die_wall] && R0_ > 0.0;
      if (has_die_)
        dem_->walls().radius = die_radius(0.0);
      reference_    = dem::measure(*dem_);
      initial_mass_ = dem_->particles().total_mass();
      z_top0_    = dem_->walls().z_top;
      summary_["specimen"]["particles"]                = specimen.size();
      summary_["specimen"]["initial_relative_density"] = reference_.relative_density;
      summary_["specimen"]["die_diameter_um"]          = 2e6 * specimen.die_radius;
      summary_["specimen"]["height_um"]                = reference_.height * 1e6;
      Json prov = Json::array();
      for (const auto &line : specimen.provenance)
        prov.push_back(line);
      summary_["specimen"]["provenance"] = prov;
      if (!scene_.measured.file.empty())
        measured_ = std::make_unique<MeasuredComparison>(scene_.measured.file);
      s_.current = reference_;
      add_particle_columns();
      s_.dt = dem_->stable_time_step();
      if (resumed_)
        apply_checkpoint();
      else
        history_.open(history_file());
    }

    std::string history_file() const { return options_.output_dir + "/history.csv"; }

    viz::ParticleOutput vtk_fields() const
    {
      const auto &o = scene_.output;
      return {o.vtk_velocity, o.vtk_force, o.vtk_stress, o.vtk_particle_contacts, o.vtk_neck_ratio};
    }

    // ------------------------------------------------------------ checkpoints
    /// The payload in both directions (run/checkpoint.h): one list.
    template <class A>
    void checkpoint_io(A &a, Snapshot &sn, CheckpointExtras &x, viz::RunVisualization *vis)
    {
      io(a, sn.run);
      io(a, sn.dem);
      io(a, sn.schedule);
      io(a, sn.servo_filter);
      bool has_measured = sn.measured.has_value();
      io(a, has_measured);
      if (has_measured != (measured_ != nullptr || !scene_.measured.file.empty()))
        throw CheckpointError("the checkpoint and the scene disagree on measured data");
      if (has_measured)
        {
          if (!sn.measured)
            sn.measured.emplace(scene_.measured.file);
          io(a, *sn.measured);
        }
      io(a, x);
      bool has_vis = vis != nullptr;
      io(a, has_vis);
      if (has_vis != scene_.output.vtk)
        throw CheckpointError("the checkpoint and the scene disagree on Output/vtk");
      if (vis)
        io(a, *vis);
    }

    /// Writes DIR/checkpoint.bin with the state now (a consistent point: between steps,
    /// outside trials).
    void write_checkpoint()
    {
      history_.flush();
      CheckpointExtras x;
      x.next_vtk      = next_vtk_;
      x.last_vtk_time = last_vtk_time_;
      x.history_bytes = std::filesystem::file_size(history_file());
      x.history_rows  = history_.rows_written();
      Snapshot         sn = snapshot();
      CheckpointWriter w;
      std::string      text = scene_.prm_as_run;
      io(w, text);
      checkpoint_io(w, sn, x, vis_.get());
      write_checkpoint_file(options_.output_dir, w.data());
    }

    /// Parses and checks a whole checkpoint (before anything is written).
    void parse_checkpoint(const std::string &payload)
    {
      CheckpointReader r(payload);
      std::string      text;
      io(r, text);
      if (text != scene_.prm_as_run)
        throw CheckpointError("the checkpoint in '" + options_.output_dir +
                              "' was written by another scene (or other --set overrides): resume "
                              "with the scene and overrides of the run, or with DIR/scene.prm");
      if (scene_.output.vtk)
        parsed_vis_ = std::make_unique<viz::RunVisualization>(options_.output_dir,
                                                              scene_.output.vtk_contacts, vtk_fields());
      checkpoint_io(r, parsed_, parsed_extras_, parsed_vis_.get());
      if (!r.at_end())
        throw CheckpointError("the checkpoint holds more than this hotpress reads (written by another build)");
      if (!std::filesystem::exists(history_file()) ||
          std::filesystem::file_size(history_file()) < parsed_extras_.history_bytes)
        throw CheckpointError("'" + history_file() + "' is shorter than at the checkpoint: rows were lost");
      resumed_ = true;
    }

    /// After setup: the parsed state replaces the initial one; history.csv loses
    /// the rows written after the checkpoint and continues from there.
    void apply_checkpoint()
    {
      if (parsed_.dem.particles.size() != dem_->particles().size())
        throw CheckpointError("the checkpoint holds " + std::to_string(parsed_.dem.particles.size()) +
                              " particles, the scene's specimen " +
                              std::to_string(dem_->particles().size()));
      restore(parsed_);
      next_vtk_      = parsed_extras_.next_vtk;
      last_vtk_time_ = parsed_extras_.last_vtk_time;
      if (parsed_vis_)
        vis_ = std::move(parsed_vis_);
      std::filesystem::resize_file(history_file(), parsed_extras_.history_bytes);
      history_.open(history_file(), /*append=*/true);
      history_.set_rows_written(parsed_extras_.history_rows);
      // the tooling model is linear and holds no history: solving the last
      // loads again restores its fields (for the VTK output)
      if (tooling_ && s_.exchanges > 0)
        tooling_->solve(s_.last_loads);
    }

    /// A checkpoint if one is due or a stop was asked for; true if the run must stop now.
    bool checkpoint_point()
    {
      if (in_trial_)
        return false;
      const double every = scene_.output.checkpoint_interval;
      const bool   due   = every > 0.0 && s_.t >= s_.next_checkpoint;
      if (!due && !stop_requested())
        return false;
      if (every > 0.0)
        while (s_.next_checkpoint <= s_.t)
          s_.next_checkpoint += every;
      write_checkpoint();
      if (stop_requested())
        {
          s_.interrupted = true;
          return true;
        }
      return false;
    }

    /// Die radius R0 (1 + bore strain) at time t (MODEL.md 7, 9).
    double die_radius(const double t) const
    {
      if (scene_.run.mode == scene::RunMode::coupled)
        return R0_ * (1.0 + s_.bore.at(t));
      const double T = schedule_.temperature(t);
      switch (scene_.die.bore_expansion)
        {
          case scene::BoreExpansion::graphite:
            return R0_ * (1.0 + coupling::graphite_free_strain(scene_.tooling.graphite, T));
          case scene::BoreExpansion::constant:
            return R0_ * (1.0 + scene_.die.bore_cte * (T - scene_.process.schedule.room_temperature));
          case scene::BoreExpansion::none: return R0_;
        }
      return R0_;
    }

    // ------------------------------------------------------------ the DEM loop
    void particle_loop()
    {
      const bool coupled = scene_.run.mode == scene::RunMode::coupled;
      if (!resumed_)
        {
          if (coupled)
            exchange(0.0, /*initial=*/true);
          write_history_row(); // t = 0
          vtk_output(true);
          s_.next_history    = scene_.output.history_interval;
          s_.next_checkpoint = scene_.output.checkpoint_interval;
        }
      while (!done())
        {
          if (!coupled)
            advance_until(INFINITY);
          else if (scene_.coupling.scheme == scene::CouplingScheme::staggered)
            {
              if (s_.t >= s_.next_exchange - 1e-9 * scene_.coupling.interval)
                exchange(s_.t, false);
              advance_until(s_.next_exchange);
            }
          else
            {
              iterated_interval();
              vtk_output(false); // at interval ends: trials write nothing
              checkpoint_point();
            }
        }
      if (s_.interrupted)
        return; // the checkpoint holds the state; the resumed run writes the rest
      write_history_row(); // the final state
      vtk_output(true);
    }

    bool done() const
    {
      return schedule_.stage() == coupling::Stage::finished || s_.stopped_early || s_.interrupted;
    }

    /// DEM steps until t_end (or the end of the schedule, or an early stop).
    void advance_until(const double t_end)
    {
      dem::DemSystem &s        = *dem_;
      const auto     &sched    = scene_.process.schedule;
      const unsigned  dt_every = scene_.dem.dem.integration.time_step_interval;
      const bool      has_top  = s.walls().present[dem::top_punch] && has_die_;
      const bool      coupled  = scene_.run.mode == scene::RunMode::coupled;
      // (t_end may be +infinity: run to the end of the schedule)
      const double t_stop = std::isfinite(t_end) ? t_end - 1e-12 * std::max(1.0, std::fabs(t_end)) : t_end;
      while (s_.t < t_stop)
        {
          // 1. schedule
          if (schedule_.stage() == coupling::Stage::loading &&
              s_.t - schedule_.stage_start() >= sched.loading_time + sched.load_hold_time &&
              s_.steps % 100 == 0)
            s_.at_rest = dem::measure(s).energy_ratio < sched.rest_energy_ratio;
          const coupling::Stage before = schedule_.stage();
          if (schedule_.update(s_.t, s_.at_rest))
            on_stage_change(before);
          if (schedule_.stage() == coupling::Stage::finished)
            return;
          // 2. temperature
          s.set_temperature(schedule_.temperature(s_.t));
          // 3-4. die radius and its rate over the step (coupled: interpolated)
          if (has_die_)
            {
              const double R_now = die_radius(s_.t), R_next = die_radius(s_.t + s_.dt);
              s.walls().radius      = R_now;
              s.walls().radius_rate = (R_next - R_now) / s_.dt;
            }
          // 5. pressure control of the upper punch
          double v_top = 0.0;
          if (has_top)
            {
              const auto  &r = s.reactions();
              const double A = s.walls().face_area();
              v_top          = servo_.velocity(schedule_.pressure(s_.t), r.normal_force[dem::top_punch] / A,
                                               r.stiffness[dem::top_punch], A, s_.dt);
              s.walls().v_top = v_top;
            }
          // 6. one DEM step
          s.step(s_.dt);
          // 7. loads for the next exchange
          if (coupled)
            s_.loads.add(s, s_.current.height, s_.dt);
          s_.t += s_.dt;
          ++s_.steps;
          if (s_.steps % dt_every == 0)
            s_.dt = s.stable_time_step();
          // 8. outputs and checks
          if (s_.steps % 200 == 0)
            quick_stability_check();
          if (measured_)
            measured_->check(s_.t, schedule_, [&]() { return dem::measure(s).relative_density; });
          if (s_.t >= s_.next_history)
            {
              write_history_row();
              while (s_.next_history <= s_.t)
                s_.next_history += scene_.output.history_interval;
            }
          vtk_output(false);
          if (checkpoint_point())
            return;
          if ((options_.stop_after_measurements && measured_ && measured_->complete()) ||
              (stop_time_ > 0.0 && s_.t >= stop_time_))
            {
              s_.stopped_early = true;
              return;
            }
          if (s_.steps % 64 == 0)
            progress_.report(coupling::stage_name(schedule_.stage()), s_.t,
                             s_.t / std::max(schedule_.estimated_end(), 1e-30),
                             "rho = " + format_number(s_.current.relative_density, 4));
        }
    }

    void on_stage_change(const coupling::Stage before)
    {
      const dem::Measurements m = dem::measure(*dem_);
      Json st                   = Json::object();
      st["stage_ended"]         = coupling::stage_name(before);
      st["time_s"]              = s_.t;
      st["relative_density"]    = m.relative_density;
      st["temperature_C"]       = to_C(dem_->temperature());
      st["energy_ratio"]        = m.energy_ratio;
      s_.stages.push_back(st.dump(0));
      if (before == coupling::Stage::loading && m.energy_ratio >= scene_.process.schedule.rest_energy_ratio)
        s_.warnings.push_back("heating started after Process/max load hold time [min] although the "
                              "packing was not at rest (kinetic/elastic energy " +
                              format_number(m.energy_ratio, 3) + ")");
    }

    /// Cheap checks every few steps: non-finite state, particles escaping.
    void quick_stability_check()
    {
      const double v = dem_->max_speed();
      if (!std::isfinite(v))
        stop("non-finite particle velocities at t = " + num(s_.t) + " s (the explicit integration "
             "became unstable)",
             "Reduce 'Time integration/safety factor' or raise 'Time integration/mass scaling'.");
      if (has_die_)
        {
          const auto &P = dem_->particles();
          const auto &w = dem_->walls();
          for (std::size_t p = 0; p < P.size(); ++p)
            {
              const double rho = std::hypot(P.x[p], P.y[p]);
              if (rho > w.radius + P.r[p] || P.z[p] < w.z_bottom - P.r[p] ||
                  (w.present[dem::top_punch] && P.z[p] > w.z_top + P.r[p]))
                stop("particle " + std::to_string(P.id[p]) + " left the die at t = " + num(s_.t) +
                       " s (contacts too soft or too fast for the time step)",
                     "Reduce 'Time integration/safety factor' or 'Pressure control/maximum punch speed [um/min]'.");
            }
        }
    }

    // ------------------------------------------------------------ coupling
    /// The powder's loads on the tooling over the interval just ended,
    /// scaled to the real compact (MODEL.md 9), at temperature T.
    coupling::PowderLoads powder_loads(const double T, const bool initial) const
    {
      coupling::PowderLoads l;
      l.temperature = T;
      if (!initial && s_.loads.time > 0.0)
        {
          l.radial_stress     = s_.loads.radial / s_.loads.time;
          l.wall_shear_stress = s_.loads.shear / s_.loads.time;
          l.axial_stress      = s_.loads.axial / s_.loads.time;
        }
      const double H_ratio = s_.current.height > 0.0 ? s_.current.height / reference_.height : 1.0;
      l.compact_height     = scene_.tooling.geometry.compact_height * H_ratio; // H_real = H_real0 H/H0
      return l;
    }

    coupling::ToolingState solve_tooling(const coupling::PowderLoads &l)
    {
      const coupling::ToolingState ts = tooling_->solve(l);
      // balance of the interface: applied traction integral vs DEM stress x area
      if (ts.band_area > 0.0)
        {
          const double expected = l.radial_stress * ts.band_area;
          const double err      = std::fabs(ts.interface_radial_force - expected);
          s_.balance_error =
            std::max(s_.balance_error, expected != 0.0 ? err / std::fabs(expected) : err);
        }
      return ts;
    }

    /// Staggered exchange at time t: the wall stresses averaged over the
    /// interval just ended and the temperature at the end of the next give
    /// the bore strain there; the DEM die radius is interpolated between.
    void exchange(const double t, const bool initial)
    {
      const double       t_next = t + scene_.coupling.interval;
      const coupling::PowderLoads  l      = powder_loads(schedule_.temperature(t_next), initial);
      const coupling::ToolingState ts     = solve_tooling(l);
      s_.bore.t0 = t, s_.bore.e0 = initial ? ts.bore_radial_strain : s_.bore.at(t);
      s_.bore.t1 = t_next, s_.bore.e1 = ts.bore_radial_strain;
      s_.tooling_state   = ts;
      s_.last_loads      = l;
      s_.last_iterations = 1;
      s_.last_residual   = 0.0;
      ++s_.exchanges;
      s_.next_exchange = t_next;
      s_.loads.reset();
    }

    /// Iterated interval: the bore strain at the end of the interval is
    /// converged with the loads of the same interval (KINSOL fixed point
    /// with Anderson acceleration). Each iteration restores the committed
    /// state and runs the interval as a trial; the trial of the converged
    /// iterate is committed (its history rows are written then).
    void iterated_interval()
    {
      const double t0 = s_.t, t1 = t0 + scene_.coupling.interval;
      const double e0 = s_.bore.at(t0);
      // predictor: the staggered value (loads of the interval just ended)
      const coupling::PowderLoads  lp = powder_loads(schedule_.temperature(t1), false);
      const coupling::ToolingState tp = solve_tooling(lp);
      const Snapshot     committed = snapshot();
      Snapshot           last_trial;
      coupling::ToolingState       last_ts;
      coupling::PowderLoads        last_l;
      double             last_x = NAN;
      auto G = [&](const std::vector<double> &x, std::vector<double> &g) {
        restore(committed);
        in_trial_ = true;
        s_.loads.reset();
        s_.bore.t0 = t0, s_.bore.e0 = e0, s_.bore.t1 = t1, s_.bore.e1 = x[0];
        history_.begin_buffer();
        advance_until(t1);
        const coupling::PowderLoads  l  = powder_loads(schedule_.temperature(t1), false);
        const coupling::ToolingState ts = solve_tooling(l);
        g.assign(1, ts.bore_radial_strain);
        last_trial = snapshot();
        last_ts = ts, last_l = l, last_x = x[0];
      };
      std::vector<double>    x{tp.bore_radial_strain};
      const coupling::FixedPointResult fp = coupling::solve_fixed_point(x, G, scene_.coupling.tolerance,
                                                    scene_.coupling.max_iterations,
                                                    scene_.coupling.anderson_depth);
      in_trial_ = false;
      // commit the trial whose iterate was evaluated last
      restore(last_trial);
      history_.commit();
      s_.tooling_state   = last_ts;
      s_.last_loads      = last_l;
      s_.last_iterations = fp.iterations;
      s_.last_residual   = fp.residual;
      s_.max_iterations_used = std::max(s_.max_iterations_used, fp.iterations);
      if (!fp.converged)
        ++s_.unconverged_intervals;
      s_.bore.e1 = last_x;
      ++s_.exchanges;
      s_.next_exchange = t1;
      s_.loads.reset();
    }

    Snapshot parsed_; ///< the state of a checkpoint being resumed

    Snapshot snapshot() const
    {
      Snapshot sn;
      sn.run          = s_;
      sn.dem          = dem_->save_state();
      sn.schedule     = schedule_.state();
      sn.servo_filter = servo_.filtered_stress();
      if (measured_)
        sn.measured = *measured_;
      return sn;
    }
    void restore(const Snapshot &sn)
    {
      s_ = sn.run;
      dem_->restore_state(sn.dem);
      schedule_.set_state(sn.schedule);
      servo_.set_filtered_stress(sn.servo_filter);
      if (measured_ && sn.measured)
        *measured_ = *sn.measured;
    }

    // ------------------------------------------------------------ ParaView output
    /// A snapshot now if one is due (or @p force): the tooling mesh (if any)
    /// and the particles, at the same time, into RUN_DIR/vtk (viz/run_visualization.h).
    void vtk_output(const bool force)
    {
      if (!vis_ || in_trial_ || (!force && s_.t < next_vtk_))
        return;
      if (force && last_vtk_time_ >= s_.t)
        return; // this state was written already
      std::string tooling_file;
      const auto &g = scene_.tooling.geometry;
      double      H = g.compact_height;
      if (tooling_)
        {
          tooling_file = tooling_->write_vtu(vis_->next_tooling_base(), s_.t);
          H            = s_.last_loads.compact_height > 0.0 ? s_.last_loads.compact_height : H;
        }
      const bool die_frame = tooling_ != nullptr;
      vis_->snapshot(s_.t, dem_.get(), tooling_file, g.compact_bottom(),
                     die_frame ? g.bore_radius : 0.0, H);
      last_vtk_time_ = s_.t;
      while (next_vtk_ <= s_.t)
        next_vtk_ += scene_.output.vtk_interval;
    }

    // ------------------------------------------------------------ tooling only
    void tooling_loop()
    {
      const double h  = scene_.output.history_interval;
      const double H0 = scene_.tooling.geometry.compact_height;
      for (;;)
        {
          schedule_.update(s_.t, true);
          if (schedule_.stage() == coupling::Stage::finished)
            break;
          if (stop_time_ > 0.0 && s_.t > stop_time_)
            {
              s_.stopped_early = true;
              break;
            }
          if (stop_requested())
            throw std::runtime_error("stopped by a signal at t = " + num(s_.t) +
                                     " s; tooling-only runs write no checkpoints (they take "
                                     "seconds): run the scene again");
          coupling::PowderLoads l;
          l.temperature       = schedule_.temperature(s_.t);
          l.axial_stress      = schedule_.pressure(s_.t);
          l.radial_stress     = scene_.die.tooling_radial_stress_ratio * l.axial_stress;
          l.wall_shear_stress = scene_.dem.dem.die_wall.friction * l.radial_stress;
          l.compact_height    = H0;
          s_.tooling_state    = solve_tooling(l);
          s_.last_loads       = l;
          ++s_.exchanges;
          history_.write_row();
          vtk_output(false);
          s_.t += h;
          progress_.report(coupling::stage_name(schedule_.stage()), s_.t, s_.t / schedule_.estimated_end());
        }
    }

    // ------------------------------------------------------------ history
    void add_common_columns()
    {
      history_.add_column("time_s", [this] { return num(s_.t); });
      history_.add_column("time_min", [this] { return num(s_.t / 60.0); });
      history_.add_column("stage", [this] { return std::string(coupling::stage_name(schedule_.stage())); });
      history_.add_column("temperature_C", [this] { return num(to_C(schedule_.temperature(s_.t))); });
      history_.add_column("target_stress_MPa", [this] { return num(units::to_MPa(schedule_.pressure(s_.t))); });
    }

    void add_tooling_state_columns()
    {
      const coupling::ToolingState &ts = s_.tooling_state;
      // the tooling state of a row is that of the last exchange, solved at the
      // temperature of the end of its interval (staggered) or now (tooling only)
      history_.add_column("tooling_temperature_C", [this] { return num(to_C(s_.last_loads.temperature)); });
      // coupled: the interface strain the DEM uses at the row's time (interpolated
      // between exchanges, MODEL.md 9); tooling only: the tooling's own
      history_.add_column("bore_radial_strain", [this, &ts] {
        return num(scene_.run.mode == scene::RunMode::coupled ? s_.bore.at(s_.t) : ts.bore_radial_strain);
      });
      history_.add_column("bore_radial_displacement_m", [&ts] { return num(ts.bore_radial_displacement); });
      history_.add_column("ram_travel_m", [&ts] { return num(ts.ram_travel); });
      history_.add_column("max_von_mises_MPa", [&ts] { return num(units::to_MPa(ts.max_von_mises)); });
      history_.add_column("max_hoop_stress_MPa", [&ts] { return num(units::to_MPa(ts.max_hoop_stress)); });
    }

    void add_tooling_columns()
    {
      add_common_columns();
      const coupling::PowderLoads &l = s_.last_loads;
      history_.add_column("die_radial_stress_MPa", [&l] { return num(units::to_MPa(l.radial_stress)); });
      history_.add_column("wall_shear_stress_MPa", [&l] { return num(units::to_MPa(l.wall_shear_stress)); });
      add_tooling_state_columns();
    }

    void add_particle_columns()
    {
      add_common_columns();
      const dem::Measurements &m = s_.current;
      auto MPa                   = [](double v) { return num(units::to_MPa(v)); };
      history_.add_column("punch_stress_MPa", [&m, MPa] { return MPa(m.top_stress); });
      history_.add_column("bottom_punch_stress_MPa", [&m, MPa] { return MPa(m.bottom_stress); });
      history_.add_column("die_radial_stress_MPa", [&m, MPa] { return MPa(m.radial_stress); });
      history_.add_column("wall_shear_stress_MPa", [&m, MPa] { return MPa(m.wall_shear_stress); });
      history_.add_column("relative_density", [&m] { return num(m.relative_density); });
      history_.add_column("densification_rate_per_s", [this] { return num(s_.densification_rate); });
      history_.add_column("phi_x", [this, &m] { return num(m.radius_x / reference_.radius_x); });
      history_.add_column("phi_y", [this, &m] { return num(m.radius_y / reference_.radius_y); });
      history_.add_column("phi_z", [this, &m] { return num(m.height / reference_.height); });
      history_.add_column("phi_V", [this, &m] { return num(m.volume / reference_.volume); });
      history_.add_column("specimen_height_m", [&m] { return num(m.height); });
      history_.add_column("radius_x_m", [&m] { return num(m.radius_x); });
      history_.add_column("radius_y_m", [&m] { return num(m.radius_y); });
      history_.add_column("punch_travel_m", [this] { return num(has_die_ ? z_top0_ - dem_->walls().z_top : 0.0); });
      history_.add_column("particle_radius_scale", [this] { return num(dem_->radius_scale()); });
      history_.add_column("die_radius_m", [this] { return num(has_die_ ? dem_->walls().radius : 0.0); });
      history_.add_column("coordination", [&m] { return num(m.coordination); });
      history_.add_column("contacts", [&m] { return std::to_string(m.contacts); });
      history_.add_column("fraction_bonded", [&m] { return num(m.fraction_bonded); });
      history_.add_column("mean_neck_ratio", [&m] { return num(m.mean_neck_ratio); });
      history_.add_column("neck_ratio_p10", [&m] { return num(m.neck_ratio_p10); });
      history_.add_column("neck_ratio_p50", [&m] { return num(m.neck_ratio_p50); });
      history_.add_column("neck_ratio_p90", [&m] { return num(m.neck_ratio_p90); });
      history_.add_column("fraction_capped", [&m] { return num(m.fraction_capped); });
      history_.add_column("kinetic_elastic_ratio", [&m] { return num(m.energy_ratio); });
      history_.add_column("time_step_s", [this] { return num(s_.dt); });
      history_.add_column("steps", [this] { return std::to_string(s_.steps); });
      history_.add_column("wall_time_s", [this] { return num(progress_.elapsed()); });
      if (dem_->particles().size() == 2)
        {
          history_.add_column("centre_distance_m", [this] {
            const auto &P = dem_->particles();
            return num(std::sqrt(std::pow(P.x[1] - P.x[0], 2) + std::pow(P.y[1] - P.y[0], 2) +
                                 std::pow(P.z[1] - P.z[0], 2)));
          });
          history_.add_column("neck_radius_m", [this] {
            const auto &C = dem_->pairs();
            return num(C.size() && !C.maxwell.empty() && (C.flags[0] & dem::PairContacts::bonded)
                         ? C.maxwell[0].neck * dem_->radius_scale() : 0.0);
          });
        }
      if (scene_.run.mode == scene::RunMode::coupled)
        {
          add_tooling_state_columns();
          history_.add_column("exchanges", [this] { return std::to_string(s_.exchanges); });
          history_.add_column("interface_iterations", [this] { return std::to_string(s_.last_iterations); });
          history_.add_column("interface_residual", [this] { return num(s_.last_residual); });
        }
    }

    void write_history_row()
    {
      const double rho_prev = s_.current.relative_density, t_prev = s_.last_row_time;
      s_.current            = dem::measure(*dem_);
      if (!s_.current.finite)
        stop("the state became non-finite at t = " + num(s_.t) + " s",
             "Reduce 'Time integration/safety factor'.");
      // The neck cap a_max = rbar sin(Psi/2) allows overlaps of ~0.45 rbar, a
      // packing of spheres at ~1.1 "relative density" (overlapping volume
      // counted twice): beyond 1.25 the state is not what the model describes.
      if (s_.current.relative_density > 1.25 || s_.current.relative_density <= 0.0)
        stop("relative density " + num(s_.current.relative_density) + " at t = " + num(s_.t) +
               " s is outside [0, 1.25]: overlaps have grown beyond what the sintering model describes",
             "Check the Powder entries (GB activation enthalpy, bond strength) and the Process pressure.");
      s_.densification_rate =
        history_.rows() > 0 && s_.t > t_prev ? (s_.current.relative_density - rho_prev) / (s_.t - t_prev) : 0.0;
      s_.last_row_time = s_.t;
      track_results();
      history_.write_row();
    }

    void track_results()
    {
      const auto &m = s_.current;
      if (schedule_.stage() != coupling::Stage::loading &&
          std::fabs(s_.densification_rate) > std::fabs(s_.max_rate))
        s_.max_rate = s_.densification_rate, s_.rho_at_max_rate = m.relative_density,
        s_.t_max_rate = s_.t, s_.T_max_rate = schedule_.temperature(s_.t);
      s_.max_energy_ratio =
        std::max(s_.max_energy_ratio, schedule_.stage() == coupling::Stage::loading ? 0.0 : m.energy_ratio);
      // the pressure is not held: the specimen shrinks faster than the punch may follow
      const coupling::Stage  st     = schedule_.stage();
      const double target = schedule_.pressure(s_.t);
      const bool   held   = st == coupling::Stage::heating || st == coupling::Stage::holding || st == coupling::Stage::cooling;
      if (held && has_die_ && target > 0.0 && m.top_stress < 0.8 * target &&
          (s_.worst_pressure_ratio < 0.0 || m.top_stress / target < s_.worst_pressure_ratio))
        {
          s_.worst_pressure_ratio = m.top_stress / target;
          s_.worst_pressure_time  = s_.t;
        }
      // not quasi-static: kinetic energy above the elastic energy of the packing
      // (kinetic energy above the elastic energy in 3 history rows running:
      // a transient, e.g. at activation, is not flagged)
      s_.dynamic_rows = held && has_die_ && m.energy_ratio > 1.0 ? s_.dynamic_rows + 1 : 0;
      if (s_.dynamic_rows >= 3 && m.energy_ratio > s_.worst_dynamic_ratio)
        s_.worst_dynamic_ratio = m.energy_ratio, s_.worst_dynamic_time = s_.t,
        s_.dynamic_without_load = !(target > 0.0);
    }

    /// Warnings for what the run did not do as asked (summary.json and the console).
    void diagnose()
    {
      if (s_.worst_pressure_ratio >= 0.0)
        s_.warnings.push_back(
          "the punch stress fell to " + format_number(100.0 * s_.worst_pressure_ratio, 3) +
          " % of the target at t = " + format_number(s_.worst_pressure_time / 60.0, 4) +
          " min: the specimen shrank faster than the punch may follow; raise 'Pressure "
          "control/maximum punch speed [um/min]' or lower 'Process/heating rate [degC/min]'");
      if (s_.worst_dynamic_ratio > 0.0 && s_.dynamic_without_load)
        s_.warnings.push_back(
          "kinetic/elastic energy ratio " + format_number(s_.worst_dynamic_ratio, 3) + " at t = " +
          format_number(s_.worst_dynamic_time / 60.0, 4) +
          " min without load: with no pressure and no gravity nothing holds the packing together "
          "and the particles drift apart instead of sintering; set a small 'Process/pressure "
          "[MPa]' (e.g. 0.05)");
      else if (s_.worst_dynamic_ratio > 0.0)
        s_.warnings.push_back(
          "kinetic/elastic energy ratio " + format_number(s_.worst_dynamic_ratio, 3) +
          " under load at t = " + format_number(s_.worst_dynamic_time / 60.0, 4) +
          " min: the packing was not quasi-static there; lower 'Time integration/mass scaling' "
          "or 'Process/heating rate [degC/min]'");
    }

    // ------------------------------------------------------------ summary
    void finish_summary()
    {
      Json r = Json::object();
      if (dem_)
        {
          const auto &m = s_.current;
          r["final_relative_density"]        = m.relative_density;
          r["mass_relative_change"]          = dem_->particles().total_mass() / initial_mass_ - 1.0;
          r["initial_relative_density"]      = reference_.relative_density;
          r["max_densification_rate_per_s"]  = s_.max_rate;
          r["relative_density_at_max_rate"]  = s_.rho_at_max_rate;
          r["time_of_max_rate_s"]            = s_.t_max_rate;
          r["temperature_at_max_rate_C"]     = to_C(s_.T_max_rate);
          r["final_phi_V"]                   = m.volume / reference_.volume;
          r["final_phi_z"]                   = m.height / reference_.height;
          r["final_mean_neck_ratio"]         = m.mean_neck_ratio;
          r["final_fraction_bonded"]         = m.fraction_bonded;
          r["max_kinetic_elastic_ratio_after_loading"] = s_.max_energy_ratio;
          r["steps"]                         = s_.steps;
          r["simulated_time_s"]              = s_.t;
          r["heating_start_s"]               = schedule_.heating_start();
          r["stopped_early"]                 = s_.stopped_early;
          r["interrupted"]                   = s_.interrupted;
          r["neighbour_rebuilds"]            = dem_->counters().rebuilds;
          r["bonds_formed"]                  = dem_->counters().bonds_formed;
          r["bonds_broken"]                  = dem_->counters().bonds_broken;
          r["threads"]                       = dem_->threads();
          Json st = Json::array();
          for (const auto &x : s_.stages)
            st.push_back(Json::raw(x));
          r["stages"] = st;
          if (measured_)
            summary_["model_vs_measurement"] = measured_->json();
        }
      if (tooling_)
        {
          r["exchanges"]                   = s_.exchanges;
          r["final_bore_radial_strain"]    = s_.tooling_state.bore_radial_strain;
          r["final_ram_travel_m"]          = s_.tooling_state.ram_travel;
          r["interface_balance_rel_error"] = s_.balance_error;
          if (scene_.run.mode == scene::RunMode::coupled && scene_.coupling.scheme == scene::CouplingScheme::iterated)
            {
              r["max_interface_iterations"]   = s_.max_iterations_used;
              r["unconverged_intervals"]      = s_.unconverged_intervals;
            }
        }
      summary_["results"] = r;
      if (dem_)
        diagnose();
      Json w              = Json::array();
      for (const auto &x : s_.warnings)
        w.push_back(x);
      summary_["warnings"]    = w;
      summary_["wall_time_s"] = timer_.json();
      const double loop = [&] {
        for (const auto &[n, s] : timer_.phases())
          if (n == "time loop")
            return s;
        return 0.0;
      }();
      if (dem_ && s_.steps > 0)
        summary_["performance"]["ns_per_particle_step"] =
          1e9 * loop / (double(s_.steps) * double(dem_->particles().size()));
      write_text_file(options_.output_dir + "/summary.json", summary_.dump(2) + "\n");
      history_.flush();
    }

    const scene::Scene       &scene_;
    RunOptions         options_;
    coupling::ProcessSchedule    schedule_;
    dem::PressureServo servo_;
    Progress           progress_;
    PhaseTimer         timer_;
    HistoryWriter      history_;
    Json               summary_;
    std::unique_ptr<dem::DemSystem>     dem_;
    std::unique_ptr<coupling::Tooling>            tooling_;
    std::unique_ptr<MeasuredComparison> measured_;
    std::unique_ptr<viz::RunVisualization> vis_; ///< null unless Output/vtk output = true
    double                                 next_vtk_ = 0.0, last_vtk_time_ = -INFINITY;
    bool                                   in_trial_ = false; ///< iterated scheme: no output
    // resume (hotpress run --resume): the checkpoint, parsed before set-up
    bool                                   resumed_ = false;
    CheckpointExtras                       parsed_extras_;
    std::unique_ptr<viz::RunVisualization> parsed_vis_;
    // fixed after set-up
    double            initial_mass_ = 0.0; ///< [kg] (scaled masses), for the conservation check
    double            stop_time_ = 0.0; ///< [s]; 0: none (Run/stop time, RunOptions::stop_time)
    dem::Measurements reference_;
    double            R0_ = 0.0, z_top0_ = 0.0;
    bool              has_die_ = false;
    // evolving
    RunState s_;
  };

  RunResult run_scene(const scene::Scene &scene, const RunOptions &options)
  {
    ProcessRun run(scene, options);
    return run.run();
  }
} // namespace hotpress::run
