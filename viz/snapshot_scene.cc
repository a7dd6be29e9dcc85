#include "viz/snapshot_scene.h"

#include "common/csv.h"
#include "common/json.h"
#include "viz/pvd_series.h"

#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLGenericDataObjectReader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace hotpress::viz
{
  namespace fs = std::filesystem;

  namespace
  {
    std::string fixed(const double v, const int decimals)
    {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
      return buf;
    }

    /// The history row nearest in time to @p t (history rows and snapshots
    /// come from the same loop but at their own intervals).
    std::string state_line(const std::string &history, const double t)
    {
      const std::string when = "t = " + fixed(t / 60.0, 1) + " min";
      if (!fs::is_regular_file(history))
        return when;
      const CsvTable h = read_csv(history);
      if (h.rows.empty() || !h.has_column("time_s"))
        return when;
      const std::vector<double> time = h.numeric_column("time_s");
      std::size_t               best = 0;
      for (std::size_t k = 1; k < time.size(); ++k)
        if (std::fabs(time[k] - t) < std::fabs(time[best] - t))
          best = k;
      std::string line = when;
      if (h.has_column("stage"))
        line += " (" + h.rows[best][h.column("stage")] + ")";
      if (h.has_column("temperature_C"))
        line += "    T = " + fixed(h.numeric_column("temperature_C")[best], 0) + " \u00b0C";
      if (h.has_column("punch_stress_MPa"))
        line += "    punch " + fixed(h.numeric_column("punch_stress_MPa")[best], 1) + " MPa";
      if (h.has_column("relative_density"))
        line += "    relative density " + fixed(h.numeric_column("relative_density")[best], 3);
      return line;
    }

    std::string run_title(const std::string &run_dir)
    {
      const std::string name = fs::path(run_dir).lexically_normal().filename().string();
      const fs::path    summary = fs::path(run_dir) / "summary.json";
      try
        {
          if (fs::is_regular_file(summary))
            {
              const Json        j = read_json_file(summary.string());
              const Json::Tree::json_pointer p("/scene/Run/title");
              if (j.contains(p) && j.at(p).is_string() && !j.at(p).get<std::string>().empty())
                return j.at(p).get<std::string>() + "  (" + name + ")";
            }
        }
      catch (const std::exception &)
        {
          // an unreadable summary costs the title only
        }
      return name;
    }

    /// Field data value @p name of @p file (NaN if absent).
    double field_value(const std::string &file, const char *name)
    {
      vtkNew<vtkXMLGenericDataObjectReader> r;
      r->SetFileName(file.c_str());
      r->Update();
      vtkDataObject *d = r->GetOutput();
      auto          *a = d && d->GetFieldData() ? d->GetFieldData()->GetArray(name) : nullptr;
      return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : NAN;
    }

    /// @p wanted from @p table if the file has its array; an explicit request
    /// the file cannot serve is an error, a default falls back to the first
    /// field the file has.
    SnapshotField choose(const std::vector<SnapshotField> &table, const std::string &wanted,
                         const std::string &file, const std::string &what,
                         std::vector<std::string> &notes)
    {
      const std::vector<std::string> arrays = point_arrays(file);
      auto has = [&](const SnapshotField &f) {
        return std::find(arrays.begin(), arrays.end(), f.array) != arrays.end();
      };
      if (!wanted.empty())
        {
          const SnapshotField &f = snapshot_field(table, wanted, what);
          if (!has(f))
            throw std::invalid_argument("the " + what + " file " + file + " has no array '" + f.array +
                                        "'" +
                                        (what == "particle" ? " (see Output/vtk particle fields)" : ""));
          return f;
        }
      for (const SnapshotField &f : table)
        if (has(f))
          {
            if (&f != &table.front())
              notes.push_back(what + " coloured by " + f.name + ": the files have no " +
                              table.front().array);
            return f;
          }
      throw std::invalid_argument("the " + what + " file " + file + " has none of the arrays the picture draws");
    }
  } // namespace

  const std::vector<SnapshotField> &particle_snapshot_fields()
  {
    static const std::vector<SnapshotField> t{
      {"neck_ratio", "neck_ratio", 1.0, 0.0, false, "neck ratio a/r [-]", false, true, 0.0, 1.0},
      {"coordination", "coordination", 1.0, 0.0, false, "coordination [-]", false, false, 0, 1},
      {"bonded_contacts", "bonded_contacts", 1.0, 0.0, false, "bonded contacts [-]", false, false, 0, 1},
      {"mean_stress", "mean_stress", 1e-6, 0.0, false, "mean stress [MPa], compression +", true, false, 0, 1},
      {"speed", "velocity", 1.0, 0.0, true, "speed [m/s]", false, false, 0, 1},
      {"force", "force", 1.0, 0.0, true, "|force| [N]", false, false, 0, 1},
      {"radius", "radius", 1e6, 0.0, false, "radius [\u00b5m]", false, false, 0, 1},
    };
    return t;
  }

  const std::vector<SnapshotField> &tooling_snapshot_fields()
  {
    static const std::vector<SnapshotField> t{
      {"hoop_stress", "hoop_stress", 1e-6, 0.0, false, "hoop stress [MPa], tension +", true, false, 0, 1},
      {"von_mises_stress", "von_mises_stress", 1e-6, 0.0, false, "von Mises stress [MPa]", false, false, 0, 1},
      {"radial_stress", "radial_stress", 1e-6, 0.0, false, "radial stress [MPa], tension +", true, false, 0, 1},
      {"axial_stress", "axial_stress", 1e-6, 0.0, false, "axial stress [MPa], tension +", true, false, 0, 1},
      {"shear_stress", "shear_stress", 1e-6, 0.0, false, "shear stress [MPa]", true, false, 0, 1},
      {"temperature", "temperature", 1.0, -273.15, false, "temperature [\u00b0C]", false, false, 0, 1},
    };
    return t;
  }

  const SnapshotField &snapshot_field(const std::vector<SnapshotField> &table, const std::string &name,
                                      const std::string &what)
  {
    std::string names;
    for (const SnapshotField &f : table)
      {
        if (f.name == name)
          return f;
        names += (names.empty() ? "" : ", ") + f.name;
      }
    throw std::invalid_argument("unknown " + what + " field '" + name + "' (allowed: " + names + ")");
  }

  std::vector<std::string> point_arrays(const std::string &file)
  {
    vtkNew<vtkXMLGenericDataObjectReader> r;
    r->SetFileName(file.c_str());
    r->Update();
    auto *d = vtkDataSet::SafeDownCast(r->GetOutput());
    if (!d)
      throw std::runtime_error("viz: VTK cannot read '" + file + "'");
    std::vector<std::string> names;
    for (int k = 0; k < d->GetPointData()->GetNumberOfArrays(); ++k)
      if (const char *n = d->GetPointData()->GetArrayName(k))
        names.emplace_back(n);
    return names;
  }

  SnapshotScene prepare_snapshot(const SnapshotRequest &q)
  {
    if (!fs::is_directory(q.run_dir))
      throw std::invalid_argument("'" + q.run_dir + "' is not a directory");
    const fs::path pvd = fs::path(q.run_dir) / "vtk" / "run.pvd";
    if (!fs::is_regular_file(pvd))
      throw std::invalid_argument("'" + q.run_dir + "' has no vtk/run.pvd: run the scene with "
                                  "'Output/vtk = true' (e.g. --set \"Output/vtk=true\")");
    if (q.width < 200 || q.height < 200 || q.width > 8192 || q.height > 8192)
      throw std::invalid_argument("the picture size must be 200 to 8192 pixels a side");
    const std::vector<PvdSeries::Step> steps = PvdSeries::read(pvd.string());
    if (steps.empty())
      throw std::invalid_argument(pvd.string() + " lists no snapshot yet");

    SnapshotScene s;
    s.width  = q.width;
    s.height = q.height;
    // the instant nearest to the one asked for (snapshots fall on the first
    // step past each output interval, a little after the round minute)
    std::size_t k = steps.size() - 1;
    if (q.time_min >= 0.0)
      {
        const double wanted = 60.0 * q.time_min;
        k                   = 0;
        for (std::size_t j = 1; j < steps.size(); ++j)
          if (std::fabs(steps[j].time_s - wanted) < std::fabs(steps[k].time_s - wanted))
            k = j;
        if (std::fabs(steps[k].time_s - wanted) > 1.0)
          s.notes.push_back("instant t = " + fixed(steps[k].time_s / 60.0, 2) +
                            " min: the snapshot nearest to " + fixed(q.time_min, 2) + " min");
      }
    s.time_s = steps[k].time_s;
    for (const auto &p : steps[k].parts)
      {
        if (p.name == "tooling")
          s.tooling_file = p.file;
        else if (p.name == "particles")
          s.particles_file = p.file;
      }
    for (const std::string *f : {&s.tooling_file, &s.particles_file})
      if (!f->empty() && !fs::is_regular_file(*f))
        throw std::runtime_error("viz: " + pvd.string() + " lists '" + *f + "', which does not exist");
    if (s.tooling_file.empty() && s.particles_file.empty())
      throw std::invalid_argument(pvd.string() + " has neither tooling nor particles at t = " +
                                  fixed(s.time_s, 3) + " s");
    s.die_frame = !s.tooling_file.empty();
    if (!s.tooling_file.empty())
      s.tooling_field = choose(tooling_snapshot_fields(), q.tooling_field, s.tooling_file, "tooling", s.notes);
    if (!s.particles_file.empty())
      {
        s.particle_field = choose(particle_snapshot_fields(), q.particle_field, s.particles_file, "particle", s.notes);
        const double scale = field_value(s.particles_file, "display_scale");
        s.particles_note = std::isfinite(scale) && scale != 1.0
                             ? "particles: spheres of their radii, the specimen drawn x" + fixed(scale, 1) +
                                 " into the bore"
                             : "particles: spheres of their radii (true size)";
      }
    s.caption = {run_title(q.run_dir), state_line((fs::path(q.run_dir) / "history.csv").string(), s.time_s)};
    if (!q.output.empty())
      s.output = q.output;
    else
      s.output = (fs::path(q.run_dir) /
                  (q.time_min >= 0.0 ? "snapshot_t" + fixed(q.time_min, 0) + "min.png" : "snapshot.png"))
                   .string();
    return s;
  }
} // namespace hotpress::viz
