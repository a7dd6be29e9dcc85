// Reading a scene file: ParameterHandler parsing with one clear message per
// error (file, line, subsection, entry, value, what is allowed, and the
// nearest declared name for a misspelling), overrides through the same
// validation, conversion to SI (each subsection on its own), the values one
// subsection gives another (link_sections), and checks across subsections.

#include "common/csv.h"
#include "common/text.h"
#include "scene/scene.h"
#include "scene/scene_text.h"
#include "scene/measured_data_file.h"
#include "scene/scene_section.h"
#include "dem/specimen/specimen.h"

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <regex>
#include <sstream>

namespace hotpress::scene
{
  namespace
  {
    std::string join(const std::vector<std::string> &v, const std::string &sep)
    {
      std::string s;
      for (const auto &x : v)
        s += (s.empty() ? "" : sep) + x;
      return s;
    }

    /// The declared subsections and entries, from the handler's own listing.
    struct Declared
    {
      std::map<std::string, std::vector<std::string>> entries;     // path -> entry names
      std::map<std::string, std::vector<std::string>> subsections; // path -> child names
    };

    Declared declared_names(const dealii::ParameterHandler &prm)
    {
      std::ostringstream out;
      prm.print_parameters(out, dealii::ParameterHandler::ShortPRM);
      Declared                 d;
      std::vector<std::string> path;
      std::istringstream       in(out.str());
      std::string              line;
      while (std::getline(in, line))
        {
          const std::string t = trim(line);
          if (t.rfind("subsection ", 0) == 0)
            {
              const std::string name = trim(t.substr(11));
              d.subsections[join(path, "/")].push_back(name);
              path.push_back(name);
            }
          else if (t == "end" && !path.empty())
            path.pop_back();
          else if (t.rfind("set ", 0) == 0)
            {
              const auto eq = t.find('=');
              d.entries[join(path, "/")].push_back(trim(t.substr(4, eq - 4)));
            }
        }
      return d;
    }

    std::size_t edit_distance(const std::string &a, const std::string &b)
    {
      std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
      for (std::size_t j = 0; j <= b.size(); ++j)
        prev[j] = j;
      for (std::size_t i = 1; i <= a.size(); ++i)
        {
          cur[0] = i;
          for (std::size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1,
                               prev[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1)});
          std::swap(prev, cur);
        }
      return prev[b.size()];
    }

    std::string nearest(const std::string &name, const std::vector<std::string> &candidates)
    {
      std::string best;
      std::size_t best_d = std::string::npos;
      for (const auto &c : candidates)
        {
          const std::size_t d = edit_distance(name, c);
          if (d < best_d)
            best_d = d, best = c;
        }
      return best_d <= std::max<std::size_t>(3, name.size() / 3) ? best : "";
    }

    /// Subsection path at each line of a prm text (for error messages).
    std::vector<std::vector<std::string>> subsection_at_lines(const std::string &text)
    {
      std::vector<std::vector<std::string>> at{{}};
      std::vector<std::string>              path;
      std::istringstream                    in(text);
      std::string                           line;
      while (std::getline(in, line))
        {
          std::string t = trim(line.substr(0, line.find('#')));
          at.push_back(path);
          if (t.rfind("subsection ", 0) == 0)
            path.push_back(trim(t.substr(11)));
          else if (t == "end" && !path.empty())
            path.pop_back();
        }
      return at;
    }

    /// One-line message from a deal.II parser exception.
    /// The message of a deal.II exception on one line (no stack trace).
    std::string one_line(const dealii::ExceptionBase &e)
    {
      std::ostringstream info;
      e.print_info(info);
      std::string msg = info.str();
      std::replace(msg.begin(), msg.end(), '\n', ' ');
      return trim(std::regex_replace(msg, std::regex("\\s+"), " "));
    }

    /// @p where_of_line: "FILE:LINE" of a line of @p text (0: the source as a whole).
    std::string describe(const dealii::ExceptionBase &e, const std::function<std::string(int)> &where_of_line,
                         const std::string &text, const Declared &declared)
    {
      std::ostringstream info;
      e.print_info(info);
      std::string msg = info.str();
      int         line = -1;
      std::smatch m;
      if (std::regex_search(msg, m, std::regex("Line <(\\d+)>")))
        line = std::stoi(m[1]);
      const auto  at   = subsection_at_lines(text);
      const auto  path = line > 0 && std::size_t(line) < at.size() ? at[line] : std::vector<std::string>{};
      const std::string where = where_of_line(std::max(line, 0)) + ": " +
                                (path.empty() ? "at top level" : "in subsection " + join(path, "/"));
      const std::string key = join(path, "/");

      if (std::regex_search(msg, m, std::regex("The entry value\\s+(.*?)\\s+for the entry named\\s+(.*?)\\s+does not match the given pattern:\\s+([\\s\\S]*)$")))
        return where + ": entry '" + trim(m[2]) + "' = '" + trim(m[1]) + "' is not allowed; expected " + trim(m[3]);
      if (std::regex_search(msg, m, std::regex("No entry with name <(.*?)> was declared")))
        {
          const auto it = declared.entries.find(key);
          const std::string guess = it != declared.entries.end() ? nearest(m[1], it->second) : "";
          return where + ": unknown entry '" + std::string(m[1]) + "'" +
                 (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
                 " ('hotpress params' lists every entry)";
        }
      if (std::regex_search(msg, m, std::regex("no such subsection to be entered: (.*)")))
        {
          const auto it = declared.subsections.find(key);
          const std::string name  = trim(m[1]);
          const std::string guess = it != declared.subsections.end() ? nearest(name, it->second) : "";
          return where + ": unknown subsection '" + name + "'" +
                 (guess.empty() ? "" : "; did you mean '" + guess + "'?");
        }
      if (msg.find("unequal numbers of 'subsection' and 'end'") != std::string::npos)
        return where_of_line(0) + ": the numbers of 'subsection' and 'end' lines differ";
      // anything else: deal.II's text, on one line
      std::replace(msg.begin(), msg.end(), '\n', ' ');
      return where + ": " + trim(std::regex_replace(msg, std::regex("\\s+"), " "));
    }

    void check_readable(const std::string &file, const std::string &entry, const std::string &what)
    {
      if (file.empty())
        throw InputError(entry + " is empty, but " + what + " needs a file");
      if (!std::filesystem::is_regular_file(file))
        throw InputError(entry + " = '" + file + "': no such file (" + what + ")");
    }
  } // namespace

  Override parse_override(const std::string &text)
  {
    check_override_text(text);
    const auto eq = text.find('=');
    if (eq == std::string::npos)
      throw InputError("--set '" + text + "': expected \"Subsection/entry=value\"");
    const std::string lhs = trim(text.substr(0, eq));
    Override          o;
    o.value = trim(text.substr(eq + 1));
    // split on '/' outside square brackets (units like [degC/min] keep theirs)
    std::string part;
    int         depth = 0;
    std::vector<std::string> pieces;
    for (const char c : lhs)
      {
        if (c == '[')
          ++depth;
        if (c == ']')
          --depth;
        if (c == '/' && depth == 0)
          pieces.push_back(trim(part)), part.clear();
        else
          part += c;
      }
    pieces.push_back(trim(part));
    if (pieces.size() < 2 || pieces.back().empty())
      throw InputError("--set '" + text + "': expected \"Subsection/entry=value\" (the entry needs its subsection)");
    for (const auto &p : pieces)
      if (p.empty())
        throw InputError("--set '" + text + "': an empty subsection name (a '/' at the start or '//'); expected "
                         "\"Subsection/entry=value\"");
    o.entry = pieces.back();
    pieces.pop_back();
    o.path = pieces;
    return o;
  }

  void declare_scene(dealii::ParameterHandler &prm)
  {
    RunParameters::declare(prm);
    SpecimenParameters::declare(prm);
    ProcessParameters::declare(prm);
    PowderParameters::declare(prm);
    DemSectionParameters::declare(prm);
    DieParameters::declare(prm);
    fem::ToolingParameters::declare(prm);
    CouplingParameters::declare(prm);
    OutputParameters::declare(prm);
    MeasuredDataParameters::declare(prm);
  }

  void link_sections(Scene &scene)
  {
    // the powder's radii are r0 at the process's room temperature
    scene.powder.material.reference_temperature = scene.process.schedule.room_temperature;
    // the DEM force loop runs on the run's threads
    scene.dem.dem.integration.threads = scene.run.threads;
    scene.dem.dem.integration.threads_from_particles = scene.run.threads_from_particles;
    // the die bore and the punch faces are the particles' wall contact partners
    scene.dem.dem.die_wall = scene.die.die_wall;
    scene.dem.dem.punch    = scene.die.punch;
  }

  std::vector<std::string> Scene::input_files() const
  {
    std::vector<std::string> files = sources;
    for (const auto &f : {specimen.file, specimen.table_file, measured.file})
      if (!f.empty())
        files.push_back(f);
    return files;
  }

  bool Scene::can_sinter() const
  {
    if (!needs_particles() || !dem.dem.sintering.enabled)
      return false;
    const auto &s = process.schedule;
    const double peak = s.kind == coupling::ScheduleKind::isothermal ? s.isothermal_temperature
                                                            : s.sintering_temperature;
    return peak >= powder.material.activation_temperature;
  }

  Scene load_scene(const std::string &filename, const std::vector<std::string> &overrides)
  {
    if (!std::filesystem::is_regular_file(filename))
      throw InputError(filename + ": no such scene file");
    dealii::ParameterHandler prm;
    declare_scene(prm);
    const Declared    declared = declared_names(prm);
    // includes expanded, duplicates, subnormal numbers and an empty scene refused (scene/scene_text.h)
    const SceneText   st       = read_scene_text(filename);
    try
      {
        std::istringstream in(st.text);
        prm.parse_input(in, filename, "", false);
      }
    catch (const dealii::ExceptionBase &e)
      {
        throw InputError(describe(
          e, [&](const int line) { return line > 0 ? st.where(line) : filename; }, st.text, declared));
      }

    std::map<std::string, std::string> overridden; // "Sub/entry" given with --set -> its --set text
    for (const auto &o_text : overrides)
      {
        const Override    o   = parse_override(o_text);
        const std::string key = collapse_whitespace(join(o.path, "/") + "/" + o.entry);
        // once: a second override of the entry would silently replace the first
        if (const auto it = overridden.find(key); it != overridden.end())
          throw InputError("--set '" + o_text + "' and --set '" + it->second + "' both set " + key +
                           "; give each entry once");
        overridden.emplace(key, o_text);
        check_numbers_in_value("--set '" + o_text + "'", o.entry, o.value);
        if (!prm.subsection_path_exists(o.path))
          {
            // find the first missing level for a useful suggestion
            std::vector<std::string> p;
            for (const auto &name : o.path)
              {
                p.push_back(name);
                if (!prm.subsection_path_exists(p))
                  {
                    p.pop_back();
                    const auto it = declared.subsections.find(join(p, "/"));
                    const std::string guess = it != declared.subsections.end() ? nearest(name, it->second) : "";
                    throw InputError("--set '" + o_text + "': unknown subsection '" + name + "'" +
                                     (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
                  }
              }
          }
        std::string s;
        for (const auto &name : o.path)
          s += "subsection " + name + "\n";
        s += "set " + o.entry + " = " + o.value + "\n";
        for (std::size_t k = 0; k < o.path.size(); ++k)
          s += "end\n";
        try
          {
            prm.parse_input_from_string(s, "--set '" + o_text + "'");
          }
        catch (const dealii::ExceptionBase &e)
          {
            // the line number of the generated text means nothing to the user
            throw InputError(describe(
              e, [&](int) { return "--set '" + o_text + "'"; }, s, declared));
          }
      }

    Scene scene;
    scene.file      = filename;
    for (const auto &o : st.origin)
      if (std::find(scene.sources.begin(), scene.sources.end(), o.file) == scene.sources.end())
        scene.sources.push_back(o.file);
    // absolute, so that the resolved paths in scene.prm (the scene as run) hold from
    // any directory, in particular from the run directory (hotpress run --resume DIR)
    scene.directory = std::filesystem::absolute(filename).parent_path().lexically_normal().string();
    try
      {
        // each subsection on its own ...
        scene.run.parse(prm);
        scene.specimen.parse(prm, scene.directory);
        scene.process.parse(prm);
        scene.powder.parse(prm);
        scene.dem.parse(prm);
        scene.die.parse(prm);
        scene.tooling.parse(prm);
        scene.coupling.parse(prm);
        scene.output.parse(prm);
        scene.measured.parse(prm, scene.directory);
        // ... then what they give each other, and the checks that need it
        link_sections(scene);
        scene.powder.validate();
      }
    catch (const InputError &e)
      {
        throw InputError(filename + ": " + e.what());
      }
    catch (const dealii::ExceptionBase &e)
      {
        throw InputError(filename + ": " + one_line(e));
      }
    catch (const std::exception &e)
      {
        throw InputError(filename + ": " + e.what());
      }
    // a file named in an included file is relative to that file (like its includes)
    {
      auto directory_of = [&](const std::string &key) {
        const auto it = st.entry_directory.find(key);
        return overridden.count(key) || it == st.entry_directory.end() ? scene.directory : it->second;
      };
      scene.specimen.file = resolve(prm.get({"Specimen"}, "file"), directory_of("Specimen/file"));
      scene.specimen.table_file =
        resolve(prm.get({"Specimen", "Generation"}, "table file"), directory_of("Specimen/Generation/table file"));
      scene.measured.file = resolve(prm.get({"Measured data"}, "file"), directory_of("Measured data/file"));
    }

    // --- checks across subsections (contradictory settings) ---
    auto fail = [&](const std::string &msg) { throw InputError(filename + ": " + msg); };
    const auto src = scene.specimen.source;
    const bool no_die = src == SpecimenSource::two_particles || src == SpecimenSource::single_particle;
    if (scene.run.mode == RunMode::coupled && no_die)
      fail("Run/mode = coupled needs particles in a die, but Specimen/source = " +
           prm.get({"Specimen"}, "source") + " has no die (use Run/mode = dem)");
    std::size_t particles = 0; // for the memory estimate
    try
      {
        if (scene.needs_particles() && src == SpecimenSource::file)
          {
            check_readable(scene.specimen.file, "Specimen/file", "Specimen/source = file");
            // the whole file, as the run will read it (dem/specimen/specimen.h)
            particles = dem::read_specimen(scene.specimen.file).size();
          }
        if (scene.needs_particles())
          particles = src == SpecimenSource::generate        ? scene.specimen.generation.particles
                      : src == SpecimenSource::two_particles ? 2
                      : src == SpecimenSource::single_particle ? 1
                                                               : particles;
        if (scene.needs_particles() && src == SpecimenSource::generate)
          {
            if (scene.specimen.distribution != DistributionKind::log_normal)
              check_readable(scene.specimen.table_file, "Specimen/Generation/table file",
                             "a table size distribution");
            const auto d = scene.specimen.size_distribution(); // validates the distribution
            if (d.d_max() >= 2.0 * scene.specimen.generation.die_radius)
              fail("Specimen/Generation/maximum diameter [um] must be smaller than Specimen/Generation/die diameter [um]");
          }
        if (!scene.measured.file.empty())
          {
            check_readable(scene.measured.file, "Measured data/file", "the comparison with measurements");
            read_measured_data(scene.measured.file); // checked whole (scene/measured_data_file.h)
          }
      }
    catch (const InputError &)
      {
        throw;
      }
    catch (const std::exception &e)
      {
        fail(e.what());
      }
    if (scene.run.mode == RunMode::tooling && scene.process.schedule.kind != coupling::ScheduleKind::hot_pressing)
      fail("Run/mode = tooling needs Process/schedule = hot pressing");
    // what a run can do: intervals, melting point, memory (scene_limits.cc)
    try
      {
        check_intervals(scene);
        check_melting(scene);
        check_memory(scene, particles, physical_memory_bytes());
      }
    catch (const InputError &e)
      {
        fail(e.what());
      }

    // the scene as run: resolved paths so that scene.prm re-runs from anywhere
    auto set_at = [&prm](const std::vector<std::string> &path, const std::string &entry,
                         const std::string &value) {
      for (const auto &p : path)
        prm.enter_subsection(p);
      prm.set(entry, value);
      for (std::size_t k = 0; k < path.size(); ++k)
        prm.leave_subsection();
    };
    set_at({"Specimen"}, "file", scene.specimen.file);
    set_at({"Specimen", "Generation"}, "table file", scene.specimen.table_file);
    set_at({"Measured data"}, "file", scene.measured.file);
    {
      std::ostringstream out;
      prm.print_parameters(out, dealii::ParameterHandler::ShortPRM);
      scene.prm_as_run = out.str();
      std::ostringstream js;
      prm.print_parameters(js, dealii::ParameterHandler::ShortJSON);
      scene.json_as_run = js.str();
    }
    return scene;
  }
} // namespace hotpress::scene
