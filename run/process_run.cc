// One run of a scene: set-up, the output contract (scene.prm, summary.json,
// plots), the snapshots a trial restores. The loops are in step_loop.cc,
// coupled_exchange.cc and tooling_loop.cc (see run/process_run_impl.h).
#include "run/process_run_impl.h"

#include "run/checkpoint.h"
#include "run/run_summary.h"
#include "scene/specimen_source.h"
#include "viz/run_plots.h"
#include "viz/snapshot.h"

#include <cstdio>
#include <filesystem>

namespace hotpress::run
{
  namespace
  {
    coupling::RigidBoreExpansion rigid_bore_expansion(const scene::BoreExpansion e)
    {
      switch (e)
        {
          case scene::BoreExpansion::graphite: return coupling::RigidBoreExpansion::graphite;
          case scene::BoreExpansion::constant: return coupling::RigidBoreExpansion::constant;
          case scene::BoreExpansion::none: return coupling::RigidBoreExpansion::none;
        }
      return coupling::RigidBoreExpansion::none;
    }
  } // namespace

  ProcessRun::ProcessRun(const scene::Scene &scene, const RunOptions &options)
    : scene_(scene), options_(options), schedule_(scene.process.schedule), servo_(scene.dem.servo),
      progress_(scene.output.progress_interval, options.quiet)
  {
    // the earlier of Run/stop time and the caller's stop time (0: none)
    const double a = options.stop_time, b = scene.run.stop_time;
    stop_time_     = a > 0.0 && b > 0.0 ? std::min(a, b) : std::max(a, b);
  }

  RunResult ProcessRun::run()
  {
    // SIGINT/SIGTERM from here on stop the run cleanly: in the time loop with a
    // checkpoint, before it (a specimen being generated) with Interrupted
    const StopSignals signals;
    // a resumed run reads and verifies its whole checkpoint before anything is written
    if (options_.resume)
      parsed_.emplace(read_run_checkpoint(scene_, options_.output_dir));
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
      auto t = timer_.scope(scene_.needs_particles() ? "time loop" : "tooling loop");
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
          std::printf("plots: %zu written to %s/plots\n", p.files.size(), options_.output_dir.c_str());
        if (!options_.quiet)
          for (const auto &x : p.skipped)
            std::printf("plots: skipped %s\n", x.c_str());
      }
    // the standard picture of the run's last instant (DIR/snapshot.png)
    if (scene_.output.vtk && !s_.loop.interrupted)
      {
        auto t = timer_.scope("snapshot");
        if (const std::string why = viz::snapshot_at_run_end(options_.output_dir); !why.empty())
          std::fprintf(stderr, "hotpress run: warning: %s\n", why.c_str());
        else if (!options_.quiet)
          std::printf("snapshot: %s/snapshot.png\n", options_.output_dir.c_str());
      }
    RunResult r;
    r.summary = summary_;
    if (measured_)
      r.measured = measured_->points(), r.rms_error = measured_->rms_error();
    r.warnings    = s_.stats.warnings;
    r.interrupted = s_.loop.interrupted;
    return r;
  }

  void ProcessRun::setup()
  {
    vis_ = make_visualization(scene_, options_.output_dir);
    if (scene_.needs_tooling())
      {
        tooling_                     = std::make_unique<coupling::Tooling>(scene_.tooling);
        summary_["tooling"]["cells"] = tooling_->n_cells();
        summary_["tooling"]["dofs"]  = tooling_->n_dofs();
      }
    if (scene_.needs_particles())
      setup_particles();
    else
      {
        table_.emplace(HistoryContent{/*particles=*/false, false, false});
        history_.open(history_file(options_.output_dir), table_->names());
      }
  }

  void ProcessRun::setup_particles()
  {
    dem::GeneratorReport report;
    // a resumed run takes the specimen it generated before (the particles
    // themselves come from the checkpoint) instead of generating it again
    const std::string generated = options_.output_dir + "/specimen.csv";
    const bool        generate  = scene_.specimen.source == scene::SpecimenSource::generate;
    const bool        reuse     = parsed_ && generate && std::filesystem::exists(generated);
    const dem::Specimen specimen =
      reuse ? dem::read_specimen(generated) : scene::make_specimen(scene_, options_.quiet, &report);
    if (generate && !reuse)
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
    update_equal_period(); // (off from the start in a scene that begins above T_act)
    // the generated pack settled with gravity; a process run has none
    // (docs/model.md sections 2 (specimen generation) and 6 (gravity))
    dem_->set_gravity(0.0);
    if (!parsed_ && schedule_.stage() == coupling::Stage::loading)
      start_loading();
    if (!coupled())
      rigid_bore_.emplace(rigid_bore_expansion(scene_.die.bore_expansion), scene_.tooling.graphite,
                          scene_.die.bore_cte, scene_.process.schedule.room_temperature);
    R0_      = dem_->walls().radius;
    has_die_ = dem_->walls().present[dem::die_wall] && R0_ > 0.0;
    if (has_die_)
      dem_->walls().radius = die_radius(0.0);
    measure_options_.core_margin = scene_.output.core_margin;
    reference_    = dem::measure(*dem_, measure_options_);
    initial_mass_ = dem_->particles().total_mass();
    z_top0_       = dem_->walls().z_top;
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
    s_.loop.current = reference_;
    table_.emplace(HistoryContent{/*particles=*/true, dem_->particles().size() == 2, coupled()});
    s_.loop.dt = dem_->stable_time_step();
    if (parsed_)
      apply_checkpoint();
    else
      history_.open(history_file(options_.output_dir), table_->names());
  }

  /// The loading stage's mass scaling and the hand-over of the specimen's
  /// settling force (docs/model.md sections 6 and 7): the generator left the
  /// packing at rest under a body force; kept, it is the force that holds
  /// the packing together until the punch takes over.
  void ProcessRun::start_loading()
  {
    dem_->set_mass_scaling(scene_.dem.dem.integration.loading_mass_scaling);
    // (with no punch load there is nothing to hand the force over to: it is
    // dropped at t = 0, as the reference does)
    if (!scene_.process.schedule.settling_force_handover || !dem_->walls().present[dem::bottom_punch] ||
        !(scene_.process.schedule.pressure > 0.0))
      return;
    // the body force that balances the walls' reactions at rest: M g = N_bottom + F_friction,die
    const dem::WallReactions r = dem_->reactions_at_rest();
    double                   M = 0.0;
    for (const double im : dem_->particles().inv_mass)
      M += 1.0 / im;
    const double g            = (r.normal_force[dem::bottom_punch] + r.die_axial_friction) / M;
    s_.loop.settling_gravity  = std::isfinite(g) ? std::max(g, 0.0) : 0.0;
    dem_->set_gravity(s_.loop.settling_gravity);
  }

  void ProcessRun::finish_summary()
  {
    SummaryInputs in{s_.loop, s_.interface, s_.stats};
    if (dem_)
      {
        in.reference            = &reference_;
        in.mass_relative_change = dem_->particles().total_mass() / initial_mass_ - 1.0;
        in.heating_start        = schedule_.heating_start();
        in.counters             = dem_->counters();
        in.threads              = dem_->threads();
        if (measured_)
          summary_["model_vs_measurement"] = measured_->json();
      }
    in.tooling  = tooling_ != nullptr;
    in.iterated = coupled() && scene_.coupling.scheme == scene::CouplingScheme::iterated;
    summary_["results"] = results_json(in);
    if (dem_)
      for (auto &w : diagnostics(s_.stats))
        s_.stats.warnings.push_back(std::move(w));
    Json w = Json::array();
    for (const auto &x : s_.stats.warnings)
      w.push_back(x);
    summary_["warnings"]    = w;
    summary_["wall_time_s"] = timer_.json();
    const double loop       = [&] {
      for (const auto &[n, s] : timer_.phases())
        if (n == "time loop")
          return s;
      return 0.0;
    }();
    if (dem_ && s_.loop.steps > 0)
      summary_["performance"]["ns_per_particle_step"] =
        1e9 * loop / (double(s_.loop.steps) * double(dem_->particles().size()));
    write_text_file(options_.output_dir + "/summary.json", summary_.dump(2) + "\n");
    history_.flush();
  }

  Snapshot ProcessRun::snapshot() const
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

  void ProcessRun::restore(const Snapshot &sn)
  {
    s_ = sn.run;
    dem_->restore_state(sn.dem);
    schedule_.set_state(sn.schedule);
    servo_.set_filtered_stress(sn.servo_filter);
    if (measured_ && sn.measured)
      *measured_ = *sn.measured;
  }

  RunResult run_scene(const scene::Scene &scene, const RunOptions &options)
  {
    ProcessRun run(scene, options);
    return run.run();
  }
} // namespace hotpress::run
