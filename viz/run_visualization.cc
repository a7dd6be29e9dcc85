#include "viz/run_visualization.h"

#include "viz/display_frame.h"
#include "viz/particle_fields.h"
#include "viz/particle_vtk_writer.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace hotpress::viz
{
  namespace fs = std::filesystem;

  RunVisualization::RunVisualization(const std::string &run_dir, const bool contacts,
                                     const ParticleOutput &fields)
    : dir_((fs::path(run_dir) / "vtk").lexically_normal().string()), contacts_(contacts), fields_(fields),
      run_((fs::path(dir_) / "run.pvd").string()), dem_series_((fs::path(dir_) / "dem.pvd").string())
  {
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec || !fs::is_directory(dir_))
      throw std::runtime_error("viz: cannot create the VTK output directory '" + dir_ +
                               "': " + ec.message());
  }

  std::string RunVisualization::index_text(const unsigned k) const
  {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%04u", k);
    return buf;
  }

  std::string RunVisualization::next_tooling_base() const
  {
    return (fs::path(dir_) / ("tooling_" + index_text(count_))).string();
  }

  void RunVisualization::remember(const std::string &file)
  {
    if (std::find(files_.begin(), files_.end(), file) == files_.end())
      files_.push_back(file);
  }

  void RunVisualization::forget_step(const PvdSeries::Step &step)
  {
    for (const auto &p : step.parts)
      {
        if (p.name == "tooling") // the caller's file
          continue;
        const std::string f = (fs::path(dir_) / p.file).lexically_normal().string();
        std::error_code   ec;
        fs::remove(f, ec);
        files_.erase(std::remove(files_.begin(), files_.end(), f), files_.end());
      }
  }

  void RunVisualization::snapshot(const double time_s, const dem::DemSystem *dem,
                                  const std::string &tooling_vtu, const double compact_bottom_m,
                                  const double bore_radius_m, const double compact_height_m)
  {
    // preconditions first: nothing is written for a rejected snapshot
    const auto &steps = run_.steps();
    if (!steps.empty() && time_s < steps.back().time_s)
      throw std::invalid_argument("viz::RunVisualization: snapshot at t = " + std::to_string(time_s) +
                                  " s is before the previous one at t = " +
                                  std::to_string(steps.back().time_s) + " s");
    if (!tooling_vtu.empty() && !fs::is_regular_file(tooling_vtu))
      throw std::invalid_argument("viz::RunVisualization: the tooling file '" + tooling_vtu +
                                  "' does not exist (write it before the snapshot)");
    const bool replaces = !steps.empty() && time_s == steps.back().time_s;
    if (replaces)
      {
        forget_step(run_.steps().back());
        if (!dem_series_.steps().empty() && dem_series_.steps().back().time_s == time_s)
          forget_step(dem_series_.steps().back());
      }

    const std::string        nnnn = index_text(count_);
    auto                     path = [&](const std::string &stem) {
      return (fs::path(dir_) / (stem + "_" + nnnn + ".vtp")).string();
    };
    std::vector<PvdSeries::Part> in_die, in_dem;
    if (!tooling_vtu.empty())
      in_die.push_back({"tooling", tooling_vtu});
    if (dem)
      {
        const ContactNetwork net    = contact_network(*dem);
        const ParticleFields fields = particle_fields(*dem, net, fields_.stress);
        // the DEM frame, true coordinates
        const DisplayFrame identity = DisplayFrame::identity();
        write_particles_vtp(path("particles"), *dem, fields, identity, time_s, fields_);
        remember(path("particles"));
        in_dem.push_back({"particles", path("particles")});
        if (contacts_)
          {
            write_contacts_vtp(path("contacts"), *dem, net, identity, time_s);
            remember(path("contacts"));
            in_dem.push_back({"contacts", path("contacts")});
          }
        // the die frame: the specimen in the bore at the real compact's position
        if (bore_radius_m > 0.0 && compact_height_m > 0.0)
          {
            const DisplayFrame frame = die_frame(*dem, compact_bottom_m, bore_radius_m, compact_height_m);
            write_particles_vtp(path("particles_die"), *dem, fields, frame, time_s, fields_);
            remember(path("particles_die"));
            in_die.push_back({"particles", path("particles_die")});
            if (contacts_)
              {
                write_contacts_vtp(path("contacts_die"), *dem, net, frame, time_s);
                remember(path("contacts_die"));
                in_die.push_back({"contacts", path("contacts_die")});
              }
          }
        else
          in_die.insert(in_die.end(), in_dem.begin(), in_dem.end());
        dem_series_.add_step(time_s, in_dem);
        dem_series_.write();
        remember(dem_series_.file());
      }
    run_.add_step(time_s, in_die);
    run_.write();
    remember(run_.file());
    ++count_;
  }
} // namespace hotpress::viz
