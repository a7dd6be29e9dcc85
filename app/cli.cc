// The hotpress command line: option parsing, the command table with every
// command's usage and help text (one table for dispatch and --help, app/cli.h),
// the commands run, check, params and material, and the one mapping from errors
// to exit codes (exit_code_of, app/exit_codes.h). Past 500 lines because the
// help texts (~170 lines) belong with the table; the other commands are in
// cli_*.cc.
#include "app/cli.h"

#include "app/exit_codes.h"
#include "benchmarks/dem_bench.h"

#include "common/file_output.h"
#include "common/stop_signals.h"
#include "run/checkpoint.h"
#include "run/output_directory.h"
#include "run/process_run.h"
#include "run/run_output.h"
#include "scene/scene.h"
#include "scene/scene_text.h"
#include "scene/specimen_source.h"
#include "dem/specimen/specimen.h"
#include "material/niai_material.h"

#include "common/json.h"

#include <algorithm>
#include <cstdio>
#include <deal.II/base/exceptions.h>
#include <new>
#include <regex>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace hotpress::app
{
  namespace fs = std::filesystem;

  namespace
  {
    /// Options that take a value; the rest are flags.
    bool takes_value(const std::string &opt)
    {
      return opt == "--set" || opt == "--output" || opt == "-o" || opt == "--vary" ||
             opt == "--resume" || opt == "--particles" || opt == "--threads" || opt == "--steps" ||
             opt == "--range" || opt == "--repeats" || opt == "--reference" || opt == "--specimens" ||
             opt == "--format" || opt == "--tolerance" || opt == "--cases" || opt == "--process" ||
             opt == "--time" || opt == "--field" || opt == "--tooling-field" || opt == "--size";
    }

    CliOptions parse_options(const std::vector<std::string> &args, std::size_t first)
    {
      CliOptions o;
      for (std::size_t k = first; k < args.size(); ++k)
        {
          const std::string &a = args[k];
          if (a == "--help" || a == "-h")
            o.help = true;
          else if (a == "--force")
            o.force = true;
          else if (a == "--quiet" || a == "-q")
            o.quiet = true;
          else if (a.rfind("-", 0) == 0 && a.size() > 1)
            {
              if (!takes_value(a))
                throw std::invalid_argument("unknown option '" + a + "' (see 'hotpress " +
                                            args[0] + " --help')");
              if (k + 1 >= args.size())
                throw std::invalid_argument("option " + a + " needs a value");
              const std::string v = args[++k];
              if (v.empty() && (a == "--output" || a == "-o" || a == "--resume"))
                throw std::invalid_argument("option " + a + " needs a directory name, not an empty one");
              if (a == "--set")
                {
                  // each entry once: a second --set of it would silently replace the first
                  const scene::Override mine = scene::parse_override(v);
                  for (const auto &earlier : o.overrides)
                    {
                      const scene::Override e = scene::parse_override(earlier);
                      if (e.path == mine.path && scene::collapse_whitespace(e.entry) == scene::collapse_whitespace(mine.entry))
                        throw std::invalid_argument("--set '" + v + "' and --set '" + earlier +
                                                    "' set the same entry; give it once");
                    }
                  o.overrides.push_back(v);
                }
              else if (a == "--output" || a == "-o")
                o.output = v;
              else if (a == "--vary")
                o.vary.push_back(v);
              else if (a == "--resume")
                o.resume = v;
              else
                o.extra.emplace_back(a.substr(2), v);
            }
          else
            o.positional.push_back(a);
        }
      return o;
    }

    std::string default_output(const std::string &scene_file)
    {
      return (fs::path("results") / fs::path(scene_file).stem()).string();
    }

    void print_general_help()
    {
      std::printf("hotpress: DEM + FEM simulation of uniaxial hot pressing of powders.\n\n"
                  "Usage: hotpress COMMAND [options]   (hotpress COMMAND --help for details)\n\n"
                  "Commands:\n");
      for (const auto &c : commands())
        std::printf("  %-10s %s\n", c.name.c_str(), c.summary.c_str());
      std::printf("\nScene files (.prm) describe a run in process-engineer units; "
                  "'hotpress params' lists every entry.\n\n%s",
                  exit_code_table());
    }

    /// The reference listing: each subsection, and each entry with its
    /// default, what is allowed and its documentation, walked from
    /// ParameterHandler's own JSON listing of the declarations (in its order).
    void print_reference(const Json::Tree &node, const std::string &indent)
    {
      auto text = [](const Json::Tree &entry, const char *key) {
        const auto it = entry.find(key);
        return it != entry.end() && it->is_string() ? it->get<std::string>() : std::string();
      };
      for (const auto &[name, child] : node.items())
        if (child.is_object() && child.contains("default_value"))
          {
            std::printf("%sset %s = %s\n", indent.c_str(), name.c_str(), text(child, "default_value").c_str());
            std::string        line;
            std::istringstream in(text(child, "documentation"));
            while (std::getline(in, line))
              std::printf("%s    %s\n", indent.c_str(), line.c_str());
            std::printf("%s    allowed: %s\n", indent.c_str(), text(child, "pattern_description").c_str());
          }
      for (const auto &[name, child] : node.items())
        if (child.is_object() && !child.contains("default_value"))
          {
            std::printf("%ssubsection %s\n", indent.c_str(), name.c_str());
            print_reference(child, indent + "  ");
            std::printf("%send\n", indent.c_str());
          }
    }

    const scene::Scene load_or_throw(const CliOptions &o, const std::string &command)
    {
      if (o.positional.size() != 1)
        throw std::invalid_argument("'hotpress " + command + "' needs exactly one scene file (see --help)");
      return scene::load_scene(o.positional[0], o.overrides);
    }
  } // namespace

  int command_run(const CliOptions &o)
  {
    run::RunOptions opt;
    opt.quiet = o.quiet;
    std::string out;
    scene::Scene       scene;
    if (!o.resume.empty())
      {
        // continue a run from DIR/checkpoint.bin: the scene of the run (default DIR/scene.prm)
        out = o.resume;
        if (!fs::is_directory(out))
          throw std::invalid_argument("--resume '" + out + "': no such run directory");
        if (!o.output.empty() && fs::path(o.output) != fs::path(out))
          throw std::invalid_argument("--resume DIR continues in DIR: --output must be omitted or the same");
        if (o.positional.size() > 1)
          throw std::invalid_argument("'hotpress run' needs at most one scene file with --resume");
        scene      = scene::load_scene(o.positional.empty() ? (fs::path(out) / "scene.prm").string() : o.positional[0],
                                o.overrides);
        opt.resume = true;
      }
    else
      {
        scene = load_or_throw(o, "run");
        out   = o.output.empty() ? default_output(scene.file) : o.output;
      }
    // DIR belongs to this run while it lives (run/output_directory.h)
    const run::OutputDirectory dir(out, {o.force, opt.resume, "run", scene.input_files()});
    for (const auto &n : dir.notes())
      std::fprintf(stderr, "hotpress run: note: %s\n", n.c_str());
    opt.output_dir = out;
    if (!o.quiet)
      std::printf("hotpress run %s -> %s\n  %s\n", scene.file.c_str(), out.c_str(),
                  scene.run.title.c_str());
    run::RunResult r;
    try
      {
        r = run::run_scene(scene, opt);
      }
    catch (const Interrupted &e) // before the time loop: while the specimen was generated
      {
        throw Interrupted(std::string(e.what()) + "; nothing of the run was kept but " + out + "/scene.prm");
      }
    for (const auto &w : r.warnings)
      std::fprintf(stderr, "hotpress run: warning: %s\n", w.c_str());
    if (r.interrupted)
      {
        if (scene.needs_particles())
          std::fprintf(stderr,
                       "hotpress run: stopped by %s; the state is in %s/checkpoint.bin (history.csv and "
                       "summary.json up to it). Continue with: hotpress run %s --resume %s\n",
                       stop_signal_name().c_str(), out.c_str(), scene.file.c_str(), out.c_str());
        else
          std::fprintf(stderr,
                       "hotpress run: stopped by %s; %s/history.csv keeps the rows so far and summary.json says "
                       "the run was interrupted. Tooling-only runs keep no checkpoint (they take seconds): run "
                       "the scene again\n",
                       stop_signal_name().c_str(), out.c_str());
        return exit_interrupted;
      }
    if (!o.quiet)
      {
        if (!r.measured.empty())
          {
            std::printf("model against measurement (%s):\n  t_heating [min]  measured  model   error\n",
                        scene.measured.file.c_str());
            for (const auto &p : r.measured)
              std::printf("  %15.3f  %8.3f  %6.3f  %+6.3f\n", p.t_heating_min, p.measured, p.model,
                          p.model - p.measured);
          }
        std::printf("done: results in %s (history.csv, summary.json, scene.prm)\n", out.c_str());
      }
    return exit_ok;
  }

  int command_check(const CliOptions &o)
  {
    const scene::Scene scene = load_or_throw(o, "check");
    std::printf("%s: ok (mode %s, %s%s)\n", scene.file.c_str(),
                scene.run.mode == scene::RunMode::dem ? "dem" : scene.run.mode == scene::RunMode::coupled ? "coupled" : "tooling",
                scene.needs_particles() ? "particles" : "no particles",
                scene.can_sinter() ? ", sintering" : "");
    return 0;
  }

  int command_params(const CliOptions &o)
  {
    dealii::ParameterHandler prm;
    scene::declare_scene(prm);
    if (o.get("format", "reference") == "reference")
      std::printf("hotpress scene reference: every subsection and entry with its default, its\n"
                  "unit (in the name), its documentation and the values allowed. Generated from\n"
                  "the declarations in the code. A scene file sets only what differs from the\n"
                  "defaults: 'set entry = value' lines inside 'subsection Name' ... 'end'.\n\n");
    const std::string format = o.get("format", "reference");
    if (format == "prm")
      prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
    else if (format == "short")
      prm.print_parameters(std::cout, dealii::ParameterHandler::ShortPRM);
    else if (format == "json")
      prm.print_parameters(std::cout, dealii::ParameterHandler::JSON);
    else if (format == "reference")
      {
        std::stringstream js;
        prm.print_parameters(js, dealii::ParameterHandler::JSON);
        print_reference(Json::raw(js.str()), "");
      }
    else
      throw std::invalid_argument("--format must be reference, prm, short or json");
    return exit_ok;
  }

  int command_material(const CliOptions &o)
  {
    if (o.positional.empty())
      {
        const material::NiAlInputs inputs; // the NiAl table (material/niai_data.h)
        std::printf("%s", material::report(inputs, material::derive(inputs)).c_str());
        return 0;
      }
    // the derivation a run of the scene uses: the table with the scene's Powder entries
    const scene::Scene scene = load_or_throw(o, "material");
    const auto        &p     = scene.powder;
    std::printf("%s: the derivation with the scene's Powder entries (theoretical density, E(T), "
                "nu(T), GB width)\n",
                scene.file.c_str());
    for (const char *entry : {"surface energy [J/m^2]", "dihedral angle [deg]", "GB diffusion prefactor [m^2/s]",
                              "atomic volume [m^3]", "activation temperature [degC]"})
      if (std::find(p.derived.begin(), p.derived.end(), entry) == p.derived.end())
        std::printf("  Powder/%s is given by the scene, not derived\n", entry);
    std::printf("\n%s", material::report(p.niai_inputs, material::derive(p.niai_inputs)).c_str());
    return 0;
  }

  int command_snapshot(const CliOptions &o); // app/cli_snapshot.cc

  const std::vector<Command> &commands()
  {
    static const std::vector<Command> table{
      {"run", "run a scene", "hotpress run SCENE [--output DIR] [--set \"Sub/entry=value\" ...] [--force] [--quiet]\n"
       "       hotpress run [SCENE] --resume DIR [--set ...]",
       "Runs the scene: the modules it needs (particles, sintering, tooling), the process\n"
       "schedule, and writes DIR/history.csv, DIR/summary.json and DIR/scene.prm.\n"
       "DIR defaults to results/<scene name>; an existing non-empty DIR is refused unless\n"
       "--force is given and it holds an earlier run. --force removes only what hotpress\n"
       "writes (history.csv, summary.json, scene.prm, checkpoint.bin, specimen.csv, plots/,\n"
       "vtk/, snapshot*.png, ...), never an input of the run nor a file or folder of yours,\n"
       "which it names. DIR is locked (DIR/.hotpress.lock) while the run lives: a second\n"
       "run --force or run --resume into it is refused naming the pid; the lock of a run\n"
       "that died is taken over with a note. --set overrides an entry with the same\n"
       "validation as the file (several --set allowed, each entry once). Every write is\n"
       "checked: a failed one stops the run (exit code 3) naming the file, and history.csv\n"
       "ends with a whole row.\n"
       "Checkpoints: every 'Output/checkpoint interval [min]' of simulated time, and when the run\n"
       "is stopped by SIGINT (Ctrl-C) or SIGTERM (exit code 130), the whole state goes to\n"
       "DIR/checkpoint.bin. --resume DIR continues the run in DIR from it (the scene defaults to\n"
       "DIR/scene.prm and must be the one of the run); history.csv continues without lost or\n"
       "repeated rows, and the result is bitwise that of an uninterrupted run for DEM-only scenes\n"
       "(coupled: within the tooling solver's round-off).",
       command_run},
      {"check", "validate a scene without running it", "hotpress check SCENE [--set \"Sub/entry=value\" ...]",
       "Parses and validates the scene and everything a run of it reads, the checks a run\n"
       "makes before it writes anything: patterns and ranges (inclusive bounds inclusive),\n"
       "contradictions, included files (relative to the including file; cycles, entries\n"
       "set twice and empty scenes refused), the specimen file (columns, finite numbers,\n"
       "radii > 0, particles inside the die, overlaps below 10 % of the smaller radius),\n"
       "the measured data (finite, densities in (0, 1], instants increasing, at least one\n"
       "row), intervals too small to advance the clock, temperatures at or above the\n"
       "melting point, and a memory estimate against the machine's memory.\n"
       "Exit code 0 and one line if it is valid; otherwise one message naming the file\n"
       "and line, the entry, the value and what is allowed, and exit code 1.",
       command_check},
      {"params", "print the documented parameter reference", "hotpress params [--format reference|prm|short|json]",
       "Prints every subsection and entry with its default, documentation and allowed values,\n"
       "generated from the declarations in the code. --format prm prints a complete scene file\n"
       "with the documentation as comments; --format short the entries and defaults only.",
       command_params},
      {"material", "print the NiAl data derived from physical constants",
       "hotpress material [SCENE] [--set \"Sub/entry=value\" ...]",
       "Prints each derived material value (atomic volume, diffusion prefactor, surface energy,\n"
       "dihedral angle, ...) with its formula, inputs and the published value (docs/model.md\n"
       "section 5), then the tabulated NiAl data with the source of each number. With SCENE, the\n"
       "derivation that a run of the scene uses: the scene's Powder entries (theoretical density,\n"
       "E(T), nu(T), GB width) replace the tabulated ones, e.g. Omega follows rho_theo.",
       command_material},
      {"calibrate", "fit the GB activation enthalpy to measured densities",
       "hotpress calibrate SCENE [--output DIR] [--range LOW:HIGH] [--tolerance T] [--set ...] [--force]",
       "Fits Powder/GB activation enthalpy [kJ/mol] (the model's one fitted parameter) to the\n"
       "measured densities named in the scene's 'Measured data/file', minimising the rms\n"
       "difference at the measured instants: a scan of the range (default 150:250 kJ/mol),\n"
       "then a golden-section search to the tolerance (default 0.5 kJ/mol). Each evaluation runs\n"
       "the scene up to the last measured instant. Writes DIR/calibration.csv (every evaluation,\n"
       "with its status: ok, stopped, interrupted) and DIR/summary.json (fitted value, error at\n"
       "each point); prints both. SIGINT/SIGTERM stop it within a step or two: the evaluations\n"
       "so far are kept in calibration.csv, the interrupted one marked so (exit code 130).",
       command_calibrate},
      {"generate", "generate a specimen file", "hotpress generate SCENE [--output DIR] [--force]",
       "Generates the specimen of a scene with Specimen/source = generate (loose cloud, dynamic\n"
       "compaction, rest) and writes DIR/specimen.csv, DIR/summary.json and DIR/scene.prm.\n"
       "SIGINT/SIGTERM stop it within a second: nothing is written (exit code 130).",
       command_generate},
      {"plot", "(re)write the PNG plots of a run directory", "hotpress plot DIR [--quiet]",
       "Writes DIR/plots/*.png (and the gnuplot scripts *.gp beside them) from DIR/history.csv\n"
       "and DIR/summary.json: density with temperature, punch stress and the measured points;\n"
       "densification rate; shrinkages; punch and wall stresses; punch and ram travel; bore\n"
       "strain and tooling stresses. A DIR/study.csv gives DIR/plots/error_vs_wall_time.png.\n"
       "Needs gnuplot with the pngcairo terminal (Debian: gnuplot-nox); says so if it is absent.",
       command_plot},
      {"snapshot", "render the standard picture of a run (die, punches, particles) to PNG",
       "hotpress snapshot DIR [--time MIN] [--output FILE.png] [--field NAME] [--tooling-field NAME] "
       "[--size WxH] [--quiet]",
       "Renders the run in DIR (made with Output/vtk = true) at one instant of DIR/vtk/run.pvd:\n"
       "left, the die and punches in axial section coloured by a tooling stress, with the\n"
       "particles in the bore; right, the particles close up, spheres of their radii coloured\n"
       "by a particle field; each with its colour bar and unit; the time, stage, temperature,\n"
       "punch stress and relative density (from DIR/history.csv) in the caption.\n"
       "--time MIN: the snapshot nearest to MIN minutes (default: the last one).\n"
       "--output: default DIR/snapshot.png (DIR/snapshot_tMINmin.png with --time).\n"
       "--field: neck_ratio (default), coordination, bonded_contacts, mean_stress, speed,\n"
       "force, radius. --tooling-field: hoop_stress (default), von_mises_stress,\n"
       "radial_stress, axial_stress, shear_stress, temperature. --size: default 1600x900.\n"
       "Rendered offscreen by VTK; without an X display (DISPLAY unset) under a virtual one\n"
       "started with xvfb-run (Debian packages xvfb, xauth).",
       command_snapshot},
      {"bench", "time the DEM loop on packed specimens (ns per particle-step) and process I",
       "hotpress bench [SCENE] [--specimens A.csv,B.csv] [--threads 1,2] [--steps N] [--repeats R] "
       "[--cases cold,bonded,process] [--process SCENE] [--set ...]",
       "Loads each specimen (default: the scene's, then inputs/specimens/large.csv if present)\n"
       "to the scene's pressure with the servo (Process/loading time, load hold time), then\n"
       "times the force and integration loop under load for each thread count from the same\n"
       "packed state and prints one line per case:\n"
       "  bench: specimen=S particles=N threads=T steps=K repeats=R ns_per_particle_step=X rebuilds=B extensions=E\n"
       "(the minimum over R repeats; in one repeat's K steps B neighbour rebuilds and E list\n"
       "extensions for a few fast particles). SCENE defaults to inputs/cold_compaction.prm (NiAl,\n"
       "30 MPa, 20 degC): the workload of the LAMMPS/LIGGGHTS peer comparison (README.md, Speed).\n"
       "The same packing bonded and sintering (heated at once to the scene's sintering\n"
       "temperature, or 1400 degC below activation; every touching contact bonds; K settling\n"
       "steps, then K timed steps, mass conservation included):\n"
       "  bench: specimen=S particles=N threads=T state=bonded ns_per_particle_step=X steps=K repeats=R rebuilds=B extensions=E\n"
       "And the whole run of --process SCENE (default inputs/process_I.prm), one thread, no\n"
       "plots, in a temporary directory:\n"
       "  bench: process=process_I threads=1 steps=K process_I_wall_s=X\n"
       "--cases: which of cold, bonded, process to run (default all three).\n"
       "SIGINT/SIGTERM stop it within a few steps; the lines printed are the cases measured.",
       bench::command_bench},
      {"study", "run a scene at several levels of entries: error against the finest, cost",
       "hotpress study SCENE --vary \"Sub/entry=v1,v2,...\" [--vary ...] [--output DIR] [--set ...] [--force] [--quiet]",
       "Runs SCENE once per level; level k sets the k-th value of every --vary (several --vary\n"
       "are zipped). The LAST level is the reference: list the values from coarse to fine.\n"
       "Writes DIR/level_K/ (each a full run), DIR/study.csv and DIR/study.md (values,\n"
       "wall_time_s, steps, final density, error_history = max |rho - rho_ref| over the density\n"
       "history, error_final, error_measured = at the measured instants, rms_vs_measurement)\n"
       "and DIR/plots/error_vs_wall_time.png. A level that stops (unstable, out of range) is\n"
       "reported as stopped with its diagnostic; every level is validated before any runs.\n"
       "SIGINT/SIGTERM stop the level running with a checkpoint and the study after it:\n"
       "study.csv lists each level as reference, ok, stopped, interrupted or not run\n"
       "(exit code 130).\n"
       "Default DIR: results/study_SCENE.",
       command_study},
    };
    return table;
  }

  namespace
  {
    /// The message of a deal.II exception on one line (no stack trace).
    std::string deal_ii_message(const dealii::ExceptionBase &e)
    {
      std::ostringstream info;
      e.print_info(info);
      return std::regex_replace(info.str(), std::regex("\\s+"), " ");
    }
  } // namespace

  int exit_code_of(const std::exception_ptr &error, const std::string &command, std::string &message)
  {
    // one table (app/exit_codes.h); the order matters: derived types first
    try
      {
        std::rethrow_exception(error);
      }
    catch (const Interrupted &e)
      {
        message = e.what();
        return exit_interrupted;
      }
    catch (const scene::InputError &e)
      {
        message = std::string("input error: ") + e.what();
        return exit_bad_input;
      }
    catch (const run::CheckpointError &e)
      {
        message = std::string("cannot resume: ") + e.what() + " (nothing was written)";
        return exit_bad_input;
      }
    catch (const std::invalid_argument &e)
      {
        message = e.what();
        return exit_bad_input;
      }
    catch (const OutputError &e)
      {
        message = std::string("write error: ") + e.what() + "; stopped";
        return exit_write_error;
      }
    catch (const fs::filesystem_error &e)
      {
        message = std::string("write error: ") + e.what() + "; stopped";
        return exit_write_error;
      }
    catch (const run::RunStopped &e)
      {
        message = e.what();
        return exit_stopped;
      }
    catch (const std::bad_alloc &)
      {
        message = "out of memory ('hotpress check' estimates what a scene needs); stopped";
        return exit_stopped;
      }
    catch (const dealii::ExceptionBase &e)
      {
        message = "internal error (please report): deal.II: " + deal_ii_message(e);
        return exit_internal;
      }
    catch (const std::logic_error &e)
      {
        message = std::string("internal error (please report): ") + e.what();
        return exit_internal;
      }
    catch (const std::runtime_error &e)
      {
        message = std::string("error: ") + e.what();
        return exit_stopped;
      }
    catch (const std::exception &e)
      {
        message = std::string("internal error (please report): ") + e.what();
        return exit_internal;
      }
    catch (...)
      {
        message = "internal error (please report): an unknown exception in 'hotpress " + command + "'";
        return exit_internal;
      }
  }

  int cli_main(const std::vector<std::string> &args)
  {
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help")
      {
        print_general_help();
        return args.empty() ? exit_bad_input : exit_ok;
      }
    if (args[0] == "--version")
      {
        std::printf("%s\n", run::version_info().dump(2).c_str());
        return exit_ok;
      }
    for (const auto &c : commands())
      if (c.name == args[0])
        {
          CliOptions o;
          try
            {
              o = parse_options(args, 1);
            }
          catch (...)
            {
              std::string message;
              const int   code = exit_code_of(std::current_exception(), c.name, message);
              std::fprintf(stderr, "hotpress %s: %s\nusage: %s\n", c.name.c_str(), message.c_str(), c.usage.c_str());
              return code;
            }
          if (o.help)
            {
              std::printf("usage: %s\n\n%s\n", c.usage.c_str(), c.help.c_str());
              return exit_ok;
            }
          try
            {
              return c.run(o);
            }
          catch (...)
            {
              std::string message;
              const int   code = exit_code_of(std::current_exception(), c.name, message);
              std::fprintf(stderr, "hotpress %s: %s\n", c.name.c_str(), message.c_str());
              return code;
            }
        }
    std::fprintf(stderr, "hotpress: unknown command '%s' (hotpress --help lists them)\n", args[0].c_str());
    return exit_bad_input;
  }
} // namespace hotpress::app
