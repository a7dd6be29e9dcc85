// The parameter layer and the output contract as a user meets them through
// the hotpress command.

#include "cli_test_utils.h"
#include "tests/support/doc_citations.h"
#include "common/csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;
using namespace hotpress::testing;

namespace
{
  std::vector<std::string> shipped_inputs()
  {
    std::vector<std::string> files;
    for (const auto &e : fs::recursive_directory_iterator(fs::path(HOTPRESS_SOURCE_DIR) / "inputs"))
      if (e.path().extension() == ".prm")
        files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
  }

  /// A minimal valid DEM scene around the small specimen.
  std::string base_scene()
  {
    return "subsection Run\n  set mode = dem\nend\n"
           "subsection Specimen\n  set file = " HOTPRESS_SOURCE_DIR "/inputs/specimens/small.csv\nend\n";
  }

  /// A bad scene: exit code 1 (bad input, app/exit_codes.h), the message contains each of @p parts, and the
  /// output directory is not created.
  void expect_rejected(const std::string &scene_text, const std::vector<std::string> &parts,
                       const std::vector<std::string> &extra_args = {})
  {
    const std::string scene = write_scene("bad", scene_text);
    const std::string out   = temp_path("bad_out");
    std::vector<std::string> args{"run", scene, "--output", out, "--quiet"};
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    const Result r = run_hotpress(args);
    EXPECT_EQ(r.code, 1) << r.output;
    for (const auto &p : parts)
      EXPECT_TRUE(contains(r.output, p)) << "message lacks '" << p << "':\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << "a rejected scene must write nothing";
    // the message is one line (plus the newline)
    EXPECT_LE(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    // check gives the same verdict
    std::vector<std::string> cargs{"check", scene};
    cargs.insert(cargs.end(), extra_args.begin(), extra_args.end());
    EXPECT_EQ(run_hotpress(cargs).code, 1);
    fs::remove(scene);
  }
} // namespace

TEST(Cli, EveryShippedInputPassesCheck)
{
  const auto files = shipped_inputs();
  ASSERT_GE(files.size(), 8u);
  for (const auto &f : files)
    {
      const Result r = run_hotpress({"check", f});
      EXPECT_EQ(r.code, 0) << f << ":\n" << r.output;
      EXPECT_TRUE(contains(r.output, "ok")) << r.output;
    }
}

TEST(Cli, EveryShippedInputOpensWithADescription)
{
  for (const auto &f : shipped_inputs())
    {
      std::ifstream in(f);
      std::string   first;
      std::getline(in, first);
      EXPECT_EQ(first.rfind("# ", 0), 0u) << f << " must open with a comment saying what the case is";
      EXPECT_GT(first.size(), 20u) << f;
    }
}

TEST(Cli, UnknownEntryIsNamedWithASuggestion)
{
  expect_rejected(base_scene() + "subsection Process\n  set presure [MPa] = 30\nend\n",
                  {"bad", ":8: in subsection Process", "unknown entry 'presure [MPa]'",
                   "did you mean 'pressure [MPa]'"});
}

TEST(Cli, MisspeltSubsectionIsNamed)
{
  expect_rejected(base_scene() + "subsection Procss\n  set pressure [MPa] = 30\nend\n",
                  {"unknown subsection 'Procss'", "did you mean 'Process'"});
}

TEST(Cli, WrongTypeNamesEntryValueAndWhatIsAllowed)
{
  expect_rejected(base_scene() + "subsection Process\n  set pressure [MPa] = thirty\nend\n",
                  {"entry 'pressure [MPa]'", "'thirty'", "a number in [0, 2000] MPa"});
}

TEST(Cli, OutOfRangeNamesEntryValueAndRange)
{
  expect_rejected(base_scene() + "subsection Time integration\n  set safety factor = 1.5\nend\n",
                  {"subsection Time integration", "entry 'safety factor' = '1.5'", "(0, 1]"});
}

TEST(Cli, MissingFilesAreNamed)
{
  expect_rejected("subsection Specimen\n  set file = /nonexistent/specimen.csv\nend\n",
                  {"Specimen/file", "/nonexistent/specimen.csv", "no such file"});
  const Result r = run_hotpress({"check", "/nonexistent/scene.prm"});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(contains(r.output, "/nonexistent/scene.prm: no such scene file")) << r.output;
}

TEST(Cli, ContradictorySettingsAreNamed)
{
  expect_rejected("subsection Run\n  set mode = coupled\nend\n"
                  "subsection Specimen\n  set source = two particles\nend\n",
                  {"Run/mode = coupled", "Specimen/source = two particles"});
  expect_rejected(base_scene() + "subsection Process\n  set sintering temperature [degC] = 10\nend\n",
                  {"Process/sintering temperature [degC] = 10", "room temperature"});
  expect_rejected(base_scene() +
                    "subsection Tooling\n  subsection Geometry\n    set die outer diameter [mm] = 15\n  end\nend\n",
                  {"Tooling/Geometry/die outer diameter [mm]", "15"});
}

TEST(Cli, OverridesGoThroughTheSameValidation)
{
  expect_rejected(base_scene(), {"--set", "entry 'pressure [MPa]' = '-5'", "MPa"},
                  {"--set", "Process/pressure [MPa]=-5"});
  expect_rejected(base_scene(), {"unknown subsection 'Proces'", "did you mean 'Process'"},
                  {"--set", "Proces/pressure [MPa]=5"});
  // a unit with a slash stays part of the entry name
  const std::string scene = write_scene("ovr", base_scene());
  const Result      ok    = run_hotpress({"check", scene, "--set", "Process/heating rate [degC/min]=20"});
  EXPECT_EQ(ok.code, 0) << ok.output;
  fs::remove(scene);
}

TEST(Cli, ParamsPrintsEveryDocumentedSubsection)
{
  const Result r = run_hotpress({"params"});
  EXPECT_EQ(r.code, 0);
  for (const char *s : {"subsection Run", "subsection Specimen", "subsection Process", "subsection Powder",
                        "subsection Contact", "subsection Sintering", "subsection Die",
                        "subsection Time integration", "subsection Pressure control",
                        "subsection Tooling", "subsection Coupling", "subsection Output",
                        "subsection Measured data", "set pressure [MPa] = 30", "allowed: a number in [0, 2000] MPa",
                        "Axial stress on the upper punch"})
    EXPECT_TRUE(contains(r.output, s)) << s;
}

TEST(Cli, HelpForEveryCommand)
{
  const Result top = run_hotpress({"--help"});
  EXPECT_EQ(top.code, 0);
  for (const char *c : {"run", "check", "params", "material", "generate", "calibrate", "plot", "bench", "study"})
    {
      EXPECT_TRUE(contains(top.output, c)) << c;
      const Result r = run_hotpress({c, "--help"});
      EXPECT_EQ(r.code, 0) << c;
      EXPECT_TRUE(contains(r.output, std::string("usage: hotpress ") + c)) << r.output;
    }
  const Result bad = run_hotpress({"frobnicate"});
  EXPECT_NE(bad.code, 0);
  EXPECT_TRUE(contains(bad.output, "unknown command 'frobnicate'"));
}

TEST(Cli, MaterialPrintsTheDerivationAndTheTable)
{
  const Result r = run_hotpress({"material"});
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char *s : {"(docs/model.md section 5)", "Omega", "D_0gb", "gamma_s", "Psi", "T_act",
                        "rho_theo = 5910 kg/m^3", "tabulated NiAl data", "11.5e-6 1/K", "181.9 kJ/mol"})
    EXPECT_TRUE(contains(r.output, s)) << s;
  // with a scene: the scene's Powder entries enter the derivation (Omega follows rho_theo)
  const std::string scene = write_scene("material", base_scene() +
                                                      "subsection Powder\n  set surface energy [J/m^2] = 1.6\nend\n");
  const Result      s = run_hotpress({"material", scene, "--set", "Powder/theoretical density [kg/m^3]=6000"});
  EXPECT_EQ(s.code, 0) << s.output;
  EXPECT_TRUE(contains(s.output, "rho_theo = 6000 kg/m^3")) << s.output;
  EXPECT_TRUE(contains(s.output, "1.185e-29 m^3")) << s.output; // 85.67 u / (2 * 6000 kg/m^3)
  EXPECT_TRUE(contains(s.output, "Powder/surface energy [J/m^2] is given by the scene")) << s.output;
  // a bad scene is refused like by every other command
  EXPECT_EQ(run_hotpress({"material", scene, "--set", "Powder/theoretical density [kg/m^3]=-1"}).code, 1);
  fs::remove(scene);
}

TEST(Cli, NoOutputCitesTheModelFileOutsideTheRepository)
{
  // the documentation the commands print points to docs/model.md
  std::vector<std::vector<std::string>> commands{{"material"}, {"--help"}};
  for (const char *format : {"reference", "prm", "short", "json"})
    commands.push_back({"params", "--format", format});
  for (const char *c : {"run", "check", "params", "material", "generate", "calibrate", "plot", "bench", "study"})
    commands.push_back({c, "--help"});
  for (const auto &args : commands)
    {
      const Result r = run_hotpress(args);
      EXPECT_EQ(r.code, 0) << args[0];
      EXPECT_TRUE(cites_only_docs_model(r.output)) << args[0] << (args.size() > 1 ? " " + args[1] : "");
    }
}

TEST(Cli, ShortRunWritesTheOutputContractAndRefusesToOverwrite)
{
  // a short cold compaction: a few minutes of process time
  const std::string scene = write_scene(
    "short", base_scene() +
               "subsection Process\n  set pressure [MPa] = 10\n  set loading time [min] = 0.5\n"
               "  set load hold time [min] = 0.2\n  set max load hold time [min] = 0.3\n"
               "  set sintering temperature [degC] = 20\n  set holding time [min] = 0\n"
               "  set unloading time [min] = 0.2\n  set unloaded rest time [min] = 0.1\nend\n"
               "subsection Output\n  set history interval [min] = 0.1\n  set plots = false\nend\n"
               // a 0.5 min ramp: the quasi-static loading's punch-speed cap (1.5 um/min)
               // would not reach 10 MPa in it; this test is about the output contract
               "subsection Pressure control\n  set maximum loading speed [um/min] = 6\nend\n"
               "subsection Time integration\n  set loading mass scaling = 1e17\nend\n");
  const std::string out = temp_path("short_out");
  const Result      r   = run_hotpress({"run", scene, "--output", out, "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char *f : {"history.csv", "summary.json", "scene.prm"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  // history: units in the names, one row per interval, the stages in order
  const auto t = hotpress::read_csv(out + "/history.csv");
  for (const char *c : {"time_s", "stage", "temperature_C", "punch_stress_MPa", "relative_density",
                        "phi_x", "phi_y", "phi_z", "phi_V", "densification_rate_per_s",
                        "mean_neck_ratio", "fraction_bonded", "coordination", "kinetic_elastic_ratio",
                        "time_step_s"})
    EXPECT_TRUE(t.has_column(c)) << c;
  EXPECT_GE(t.rows.size(), 10u);
  const auto stage = t.column("stage");
  EXPECT_EQ(t.rows.front()[stage], "loading");
  EXPECT_EQ(t.rows.back()[stage], "finished");
  const auto p = t.numeric_column("punch_stress_MPa");
  EXPECT_NEAR(*std::max_element(p.begin(), p.end()), 10.0, 1.0);
  // summary: scene, versions, modules, wall time, results
  std::ifstream     in(out + "/summary.json");
  const std::string js((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char *k : {"\"scene\"", "\"versions\"", "\"deal.II\"", "\"modules\"", "\"wall_time_s\"",
                        "\"results\"", "\"final_relative_density\""})
    EXPECT_TRUE(contains(js, k)) << k;
  EXPECT_TRUE(contains(js, "\"dem\"")) << "the modules run";
  EXPECT_FALSE(contains(js, "\"fem\"")) << "a DEM-only scene builds no tooling model";
  EXPECT_FALSE(contains(js, "\"sintering\"")) << "a cold scene builds no sintering state";
  // scene.prm is the scene as run and runs again
  const Result again = run_hotpress({"check", out + "/scene.prm"});
  EXPECT_EQ(again.code, 0) << again.output;
  // an existing output directory is not overwritten silently
  const Result refuse = run_hotpress({"run", scene, "--output", out, "--quiet"});
  EXPECT_NE(refuse.code, 0);
  EXPECT_TRUE(contains(refuse.output, "--force")) << refuse.output;
  const Result forced = run_hotpress({"run", scene, "--output", out, "--quiet", "--force"});
  EXPECT_EQ(forced.code, 0) << forced.output;
  fs::remove_all(out);
  fs::remove(scene);
}

TEST(Cli, StudyTabulatesErrorAgainstTheFinestLevelAndCost)
{
  const std::string scene = HOTPRESS_SOURCE_DIR "/inputs/two_particle_sintering.prm";
  const std::string out   = temp_path("study_out");
  fs::remove_all(out);
  // mismatched zipped values: rejected before anything runs or is written
  const Result bad = run_hotpress({"study", scene, "--output", out, "--quiet", "--vary",
                                   "Time integration/mass scaling=1e18,1e17", "--vary",
                                   "Time integration/safety factor=0.5,0.4,0.3"});
  EXPECT_NE(bad.code, 0);
  EXPECT_TRUE(contains(bad.output, "same number")) << bad.output;
  EXPECT_FALSE(fs::exists(out));
  const Result r = run_hotpress({"study", scene, "--output", out, "--quiet", "--set",
                                 "Process/isothermal duration [min]=10", "--vary",
                                 "Time integration/mass scaling=1e18,1e17"});
  ASSERT_EQ(r.code, 0) << r.output;
  const auto t = hotpress::read_csv(out + "/study.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  for (const char *c : {"Time integration/mass scaling", "wall_time_s", "steps", "error_history",
                        "error_final", "status"})
    EXPECT_TRUE(t.has_column(c)) << c;
  EXPECT_EQ(t.rows[1][t.column("status")], "reference");
  EXPECT_EQ(t.numeric_column("error_history")[1], 0.0);
  EXPECT_GT(t.numeric_column("steps")[1], t.numeric_column("steps")[0]) << "smaller beta, more steps";
  EXPECT_TRUE(fs::exists(out + "/study.md"));
  EXPECT_TRUE(fs::exists(out + "/level_1/history.csv"));
  EXPECT_TRUE(fs::exists(out + "/plots/error_vs_wall_time.png"));
  fs::remove_all(out);
}
