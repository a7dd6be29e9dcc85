// `hotpress bench`: the speed of the DEM force and integration loop on packed
// specimens under load, with one thread and with several.
//
// For each specimen file: the particles (with the scene's material, contact
// and wall parameters, at the scene's room temperature, no gravity) are loaded
// by the pressure servo to the scene's pressure over Process/loading time and
// held for Process/load hold time: the packed state under load that the
// LAMMPS/LIGGGHTS peer harness (outside this repository) times. That state is saved and
// restored into one system per thread count, which then runs a fixed number of
// steps under the servo (neighbour rebuilds, time-step updates and wall
// reactions included, as in a run; no output). The minimum over the repeats is
// reported, as the peer harness does: these machines are noisy.
//
// Besides the cold packing (--cases cold), where a sintering run spends its
// time: the same packed state bonded and sintering (--cases bonded) at the
// scene's sintering temperature, or process I's 1400 degC when the scene
// stays below the activation temperature: the state is heated at once with
// the particle centres and the walls expanded by the particles' thermal
// expansion (so that no overlap jumps), every touching contact bonds in the
// first step (docs/model.md section 4), and after a settling of as many steps
// as are timed the Maxwell contacts, mass conservation included, are timed
// like the cold ones. And the whole of process I, rigid die, one thread
// (--cases process, scene --process, default inputs/process_I.prm), its wall
// time with the run's own outputs written to a temporary directory.

#include "common/csv.h"
#include "common/stop_signals.h"
#include "common/text.h"
#include "common/units.h"
#include "benchmarks/dem_bench.h"
#include "run/output_directory.h"
#include "run/process_run.h"
#include "scene/scene.h"
#include "dem/engine/dem_system.h"
#include "dem/engine/measurements.h"
#include "dem/engine/pressure_servo.h"
#include "dem/specimen/specimen.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace hotpress::bench
{
  namespace
  {
    /// The comma-separated values as given (no trimming: "--threads 1,2").
    std::vector<std::string> nonempty_fields(const std::string &s)
    {
      std::vector<std::string> out;
      for (const auto &f : split(s, ','))
        if (!f.empty())
          out.push_back(f);
      return out;
    }

    unsigned parse_count(const std::string &key, const std::string &value, const unsigned lo,
                         const unsigned hi)
    {
      std::size_t used = 0;
      long        v    = 0;
      try
        {
          v = std::stol(value, &used);
        }
      catch (const std::exception &)
        {
          used = 0;
        }
      if (used != value.size() || v < long(lo) || v > long(hi))
        throw std::invalid_argument("--" + key + " = '" + value + "': expected an integer in [" +
                                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return unsigned(v);
    }

    /// Steps of the system under the servo at the schedule's target stress.
    void servo_steps(dem::DemSystem &s, dem::PressureServo &servo, const double target,
                     const std::uint64_t n, const unsigned dt_every, double &dt)
    {
      for (std::uint64_t k = 0; k < n; ++k)
        {
          const auto  &r = s.reactions();
          const double A = s.walls().face_area();
          const double v = servo.velocity(target, r.normal_force[dem::top_punch] / A,
                                          r.stiffness[dem::top_punch], A, dt);
          s.walls().v_top = v;
          s.step(dt);
          if ((k + 1) % dt_every == 0)
            dt = s.stable_time_step();
          // SIGINT/SIGTERM: stop within a few steps (the cases printed so far are the result)
          if (k % 16 == 0 && stop_requested())
            throw Interrupted("bench stopped by " + stop_signal_name() +
                              ": the lines printed above are the cases measured; the case running was dropped");
        }
    }

    /// A packed state under load and what a timed run starts from with it.
    struct Packed
    {
      dem::DemSystem::State state;
      double                servo_filter; ///< the servo's filtered stress [Pa]
      double                dt;           ///< the time step [s]
    };

    struct Timed
    {
      int           threads;
      double        ns_per_particle_step; ///< the minimum over the repeats
      std::uint64_t rebuilds;             ///< neighbour rebuilds in one repeat's steps
      std::uint64_t extensions;           ///< neighbour lists extended for a few fast particles instead
    };

    /// @p steps steps under the servo from @p packed, with @p threads threads,
    /// @p repeats times; the fastest.
    Timed time_steps(const dem::Specimen &spec, const scene::Scene &scene, dem::DemParameters p,
                     const Packed &packed, const int threads, const double target,
                     const unsigned steps, const unsigned repeats, const unsigned dt_every)
    {
      p.integration.threads = threads;
      dem::DemSystem s(spec, scene.powder.material, p);
      s.set_temperature(scene.process.schedule.room_temperature);
      s.set_gravity(0.0);
      double        best     = std::numeric_limits<double>::infinity();
      std::uint64_t rebuilds = 0, extensions = 0;
      for (unsigned r = 0; r < repeats; ++r)
        {
          s.restore_state(packed.state);
          dem::PressureServo sv(scene.dem.servo);
          sv.set_filtered_stress(packed.servo_filter);
          double     dt = packed.dt;
          const auto a  = std::chrono::steady_clock::now();
          const std::uint64_t before = s.counters().rebuilds, before_x = s.counters().list_extensions;
          servo_steps(s, sv, target, steps, dt_every, dt);
          best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
          rebuilds = s.counters().rebuilds - before, extensions = s.counters().list_extensions - before_x;
        }
      return {s.threads(), 1e9 * best / (double(steps) * double(spec.size())), rebuilds, extensions};
    }

    /// The cold packing bonded and sintering: heated at once to the scene's
    /// sintering temperature (process I's 1400 degC if the scene stays below
    /// the activation temperature) with the centres and walls expanded with the
    /// particles, then @p steps settling steps under the servo.
    Packed bond_packing(const dem::Specimen &spec, const scene::Scene &scene,
                        const dem::DemParameters &p, const Packed &cold, const double target,
                        const unsigned steps, const unsigned dt_every)
    {
      const auto  &mat = scene.powder.material;
      const double T_s = scene.process.schedule.sintering_temperature >= mat.activation_temperature
                           ? scene.process.schedule.sintering_temperature
                           : units::celsius_to_kelvin(1400.0);
      dem::DemSystem s(spec, mat, p);
      s.set_gravity(0.0);
      s.restore_state(cold.state);
      const double f = mat.radius_scale(T_s) / mat.radius_scale(s.temperature());
      dem::ParticleStore &P = s.particles_mutable();
      for (std::size_t k = 0; k < P.size(); ++k)
        P.x[k] *= f, P.y[k] *= f, P.z[k] *= f;
      s.walls().radius *= f, s.walls().z_bottom *= f, s.walls().z_top *= f;
      s.invalidate_neighbours();
      s.set_temperature(T_s);
      dem::PressureServo servo(scene.dem.servo);
      servo.set_filtered_stress(cold.servo_filter);
      double dt = s.stable_time_step();
      servo_steps(s, servo, target, steps, dt_every, dt);
      return {s.save_state(), servo.filtered_stress(), dt};
    }

    /// The whole run of @p file (one thread, no plots) in a temporary
    /// directory: its steps and wall time [s].
    std::pair<std::uint64_t, double> time_process(const std::string &file)
    {
      const scene::Scene ps = scene::load_scene(file, {"Run/threads=1", "Output/plots=false"});
      if (!ps.needs_particles())
        throw std::invalid_argument(file + ": --process needs a scene with particles");
      std::string tmpl = (std::filesystem::temp_directory_path() / "hotpress_bench_XXXXXX").string();
      if (!mkdtemp(tmpl.data()))
        throw std::runtime_error("bench: cannot make a temporary directory in " +
                                 std::filesystem::temp_directory_path().string());
      const std::string dir = tmpl + "/run";
      double            wall = 0.0;
      std::uint64_t     steps = 0;
      try
        {
          const run::OutputDirectory owned(dir, {false, false, "bench", ps.input_files()});
          run::RunOptions opt;
          opt.quiet      = true;
          opt.output_dir = dir;
          const auto a   = std::chrono::steady_clock::now();
          const run::RunResult r = run::run_scene(ps, opt);
          wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
          if (r.interrupted)
            throw Interrupted("bench stopped by " + stop_signal_name() +
                              ": the lines printed above are the cases measured; the process run was dropped");
          steps = std::uint64_t(r.summary.at("results").at("steps").number());
        }
      catch (...)
        {
          std::error_code ec;
          std::filesystem::remove_all(tmpl, ec);
          throw;
        }
      std::error_code ec;
      std::filesystem::remove_all(tmpl, ec);
      return {steps, wall};
    }
  } // namespace

  int command_bench(const CliOptions &o)
  {
    if (o.positional.size() > 1)
      throw std::invalid_argument("'hotpress bench' takes at most one scene (see --help)");
    const StopSignals  signals; // SIGINT/SIGTERM end the bench cleanly (servo_steps)
    const scene::Scene scene =
      scene::load_scene(o.positional.empty() ? "inputs/cold_compaction.prm" : o.positional[0], o.overrides);
    if (!scene.needs_particles())
      throw std::invalid_argument(scene.file + ": 'hotpress bench' needs a scene with particles");

    std::vector<std::string> files = nonempty_fields(o.get("specimens"));
    const bool               defaults = files.empty();
    for (const auto &[key, value] : o.extra)
      if (key == "specimens" && files.empty())
        throw std::invalid_argument("--specimens '" + value + "': expected A.csv[,B.csv...]");
    if (defaults)
      files = {scene.specimen.file, "inputs/specimens/large.csv"};
    std::vector<int> threads;
    for (const auto &t : nonempty_fields(o.get("threads", "1,2")))
      threads.push_back(int(parse_count("threads", t, 1, 256)));
    const unsigned repeats = parse_count("repeats", o.get("repeats", "3"), 1, 100);
    std::set<std::string> cases;
    for (const auto &c : nonempty_fields(o.get("cases", "cold,bonded,process")))
      {
        if (c != "cold" && c != "bonded" && c != "process")
          throw std::invalid_argument("--cases: '" + c + "' is not one of cold, bonded, process");
        cases.insert(c);
      }
    if (cases.empty())
      throw std::invalid_argument("--cases '" + o.get("cases") + "': expected cold,bonded,process or a part");
    // default: ~2e7 particle-steps per repeat (a second or two per case)
    const std::string steps_text = o.get("steps");

    const auto  &sched  = scene.process.schedule;
    const double target = sched.pressure;
    if (!(target > 0.0))
      throw std::invalid_argument(scene.file + ": Process/pressure [MPa] must be > 0 for a bench "
                                  "under load");
    dem::DemParameters p = scene.dem.dem;
    p.sintering.enabled  = false;
    const unsigned dt_every = std::max(1u, p.integration.time_step_interval);

    // every specimen read (and checked whole) before any case runs
    std::vector<std::pair<std::string, dem::Specimen>> specimens;
    for (const auto &file : files)
      {
        if (!std::filesystem::is_regular_file(file))
          {
            if (defaults && file != scene.specimen.file)
              {
                std::printf("bench: %s not found: skipped (make it with 'hotpress generate "
                            "inputs/specimen_large.prm --output DIR' and copy DIR/specimen.csv "
                            "there, ~1 h on one core)\n",
                            file.c_str());
                continue;
              }
            throw std::invalid_argument("specimen file '" + file + "' not found");
          }
        try
          {
            specimens.emplace_back(file, dem::read_specimen(file)); // checked whole (dem/specimen/specimen.h)
          }
        catch (const std::runtime_error &e)
          {
            throw scene::InputError(e.what()); // bad input, exit code 1
          }
      }
    for (const auto &[file, spec] : specimens)
      {
        const std::size_t   N    = spec.size();
        const unsigned      steps =
          steps_text.empty() ? unsigned(std::clamp<double>(2e7 / double(N), 200.0, 20000.0))
                             : parse_count("steps", steps_text, 1, 100000000);
        const std::string stem = std::filesystem::path(file).stem().string();

        // 1. pack under load (with the most threads asked for: only the state matters)
        dem::DemParameters pp     = p;
        pp.integration.threads    = *std::max_element(threads.begin(), threads.end());
        dem::DemSystem     packer(spec, scene.powder.material, pp);
        packer.set_temperature(sched.room_temperature);
        packer.set_gravity(0.0);
        dem::PressureServo servo(scene.dem.servo);
        double             dt   = packer.stable_time_step();
        const auto         t0   = std::chrono::steady_clock::now();
        const double       ramp = sched.loading_time, hold = sched.load_hold_time;
        // ramp in 20 pieces, then the hold
        for (int k = 1; k <= 20; ++k)
          servo_steps(packer, servo, target * k / 20.0, std::uint64_t(ramp / 20.0 / dt) + 1,
                      dt_every, dt);
        servo_steps(packer, servo, target, std::uint64_t(hold / dt) + 1, dt_every, dt);
        const double pack_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const dem::Measurements m = dem::measure(packer);
        std::printf("bench: %s: %zu particles packed at %.1f MPa (punch %.1f MPa, relative "
                    "density %.4f, coordination %.2f, dt %.3g s) in %.1f s\n",
                    file.c_str(), N, units::to_MPa(target), units::to_MPa(m.top_stress),
                    m.relative_density, m.coordination, dt, pack_s);
        const Packed cold{packer.save_state(), servo.filtered_stress(), dt};

        // 2. time each thread count from the same state
        if (cases.count("cold"))
          for (const int T : threads)
            {
              const Timed t = time_steps(spec, scene, p, cold, T, target, steps, repeats, dt_every);
              std::printf("bench: specimen=%s particles=%zu threads=%d steps=%u repeats=%u "
                          "ns_per_particle_step=%.1f rebuilds=%llu extensions=%llu\n",
                          stem.c_str(), N, t.threads, steps, repeats, t.ns_per_particle_step,
                          static_cast<unsigned long long>(t.rebuilds),
                          static_cast<unsigned long long>(t.extensions));
              std::fflush(stdout);
            }

        // 3. the same packing bonded and sintering
        if (cases.count("bonded"))
          {
            dem::DemParameters bp = scene.dem.dem;
            bp.sintering.enabled  = true;
            bp.integration.threads = pp.integration.threads;
            const Packed bonded = bond_packing(spec, scene, bp, cold, target, steps, dt_every);
            for (const int T : threads)
              {
                const Timed t = time_steps(spec, scene, bp, bonded, T, target, steps, repeats, dt_every);
                std::printf("bench: specimen=%s particles=%zu threads=%d state=bonded "
                            "ns_per_particle_step=%.1f steps=%u repeats=%u rebuilds=%llu extensions=%llu\n",
                            stem.c_str(), N, t.threads, t.ns_per_particle_step, steps, repeats,
                            static_cast<unsigned long long>(t.rebuilds),
                            static_cast<unsigned long long>(t.extensions));
                std::fflush(stdout);
              }
          }
      }

    // 4. the whole process, one thread
    if (cases.count("process"))
      {
        const std::string process_file = o.get("process", "inputs/process_I.prm");
        const auto [steps, wall] = time_process(process_file);
        const std::string name = std::filesystem::path(process_file).stem().string();
        std::printf("bench: process=%s threads=1 steps=%llu %s_wall_s=%.1f\n", name.c_str(),
                    static_cast<unsigned long long>(steps), name.c_str(), wall);
        std::fflush(stdout);
      }
    return 0;
  }
} // namespace hotpress::bench
