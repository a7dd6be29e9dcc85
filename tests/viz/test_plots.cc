// The gnuplot plots of a synthetic run directory (history.csv + summary.json
// written here). Skipped when gnuplot is not installed.

#include "viz/gnuplot.h"
#include "viz/run_plots.h"
#include "viz_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace hotpress;
namespace fs = std::filesystem;

namespace
{
  /// A coupled-run-like history: loading, heating to 1400 C, densification.
  void write_history(const std::string &dir, const bool particles, const std::size_t rows = 40)
  {
    std::ofstream h(dir + "/history.csv");
    h << "time_s,time_min,stage,temperature_C,target_stress_MPa";
    if (particles)
      h << ",punch_stress_MPa,die_radial_stress_MPa,wall_shear_stress_MPa,relative_density,"
           "densification_rate_per_s,phi_x,phi_y,phi_z,phi_V,punch_travel_m";
    else
      h << ",die_radial_stress_MPa,wall_shear_stress_MPa";
    h << ",bore_radial_strain,ram_travel_m,max_von_mises_MPa,max_hoop_stress_MPa\n";
    double rho_prev = 0.62;
    for (std::size_t k = 0; k < rows; ++k)
      {
        const double t   = 60.0 * double(k); // one row a minute
        const double T   = std::min(20.0 + 30.0 * double(k), 1400.0);
        const double rho = 0.62 + 0.3 * (1.0 - std::exp(-double(k) / 15.0));
        const double p   = std::min(30.0, 3.0 * double(k));
        h << t << "," << t / 60 << "," << (k < 5 ? "loading" : "heating") << "," << T << "," << p;
        if (particles)
          h << "," << 0.98 * p << "," << 0.4 * p << "," << 0.1 * p << "," << rho << ","
            << (k ? (rho - rho_prev) / 60.0 : 0.0) << "," << 1.0 << "," << 1.0 << ","
            << 0.62 / rho << "," << 0.62 / rho << "," << 98e-6 * (1 - 0.62 / rho);
        else
          h << "," << 0.4 * p << "," << 0.1 * p;
        h << "," << 1e-5 * T << "," << 1e-3 * (1 - 0.62 / rho) << "," << 2 * p << "," << 1.5 * p << "\n";
        rho_prev = rho;
      }
  }

  void write_summary(const std::string &dir, const bool with_points)
  {
    std::ofstream s(dir + "/summary.json");
    s << "{\n  \"results\": {\"final_relative_density\": 0.9, \"heating_start_s\": 300},\n";
    if (with_points)
      s << "  \"model_vs_measurement\": {\"file\": \"data/x.csv\", \"points\": [\n"
           "    {\"point\": \"1\", \"t_heating_min\": 5, \"measured_relative_density\": 0.75, "
           "\"model_relative_density\": 0.74, \"error\": -0.01},\n"
           "    {\"point\": \"2\", \"t_heating_min\": 20, \"measured_relative_density\": 0.85, "
           "\"model_relative_density\": 0.86, \"error\": 0.01},\n"
           "    {\"point\": \"3\", \"t_heating_min\": 90, \"measured_relative_density\": 0.93, "
           "\"model_relative_density\": null, \"error\": null}\n"
           "  ], \"rms_error\": 0.01},\n";
    s << "  \"warnings\": []\n}\n";
  }

  bool gnuplot_usable()
  {
    const auto gp = viz::Gnuplot::find();
    return gp && gp->has_pngcairo();
  }

  std::string joined(const std::vector<std::string> &v)
  {
    std::string s;
    for (const auto &x : v)
      s += "\n  " + x;
    return s;
  }

  void expect_png(const std::string &file)
  {
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_GT(fs::file_size(file), 1000u) << file;
    EXPECT_TRUE(viz::testing::has_png_signature(file)) << file;
  }
} // namespace

TEST(Plots, CoupledRunGivesEveryPlot)
{
  if (!gnuplot_usable())
    GTEST_SKIP() << viz::Gnuplot::not_found_message() << " (or it lacks pngcairo)";
  const auto dir = viz::testing::scratch_dir("plots_coupled");
  write_history(dir, true);
  write_summary(dir, true);
  const viz::PlotReport r = viz::write_run_plots(dir);
  EXPECT_TRUE(r.skipped.empty()) << joined(r.skipped);
  EXPECT_TRUE(r.notes.empty()) << joined(r.notes);
  ASSERT_EQ(r.files.size(), 6u) << joined(r.files);
  for (const char *name : {"density", "rate", "shrinkage", "stresses", "travel", "tooling"})
    {
      expect_png(dir + "/plots/" + name + ".png");
      EXPECT_TRUE(fs::exists(dir + "/plots/" + name + ".gp")) << name;
    }
  // the measured points went in at run time (300 s + 60 * t_heating) / 60
  std::ifstream gp(dir + "/plots/density.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
  EXPECT_NE(script.find("$measured << EOD\n10,0.75,0.74\n25,0.85,0.86\n95,0.93,\nEOD"), std::string::npos)
    << script;
}

TEST(Plots, ToolingOnlyRunSkipsTheParticlePlots)
{
  if (!gnuplot_usable())
    GTEST_SKIP() << viz::Gnuplot::not_found_message() << " (or it lacks pngcairo)";
  const auto dir = viz::testing::scratch_dir("plots_tooling");
  write_history(dir, false);
  const viz::PlotReport r = viz::write_run_plots(dir); // no summary.json: fine
  ASSERT_EQ(r.files.size(), 3u) << joined(r.files) << joined(r.skipped);
  for (const char *name : {"stresses", "travel", "tooling"})
    expect_png(dir + "/plots/" + name + ".png");
  EXPECT_EQ(r.skipped.size(), 3u) << joined(r.skipped); // density, rate, shrinkage
  EXPECT_FALSE(fs::exists(dir + "/plots/density.png"));
}

TEST(Plots, MissingInputsAreReportedNotThrown)
{
  const auto empty = viz::testing::scratch_dir("plots_empty");
  viz::PlotReport r = viz::write_run_plots(empty);
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_NE(r.skipped[0].find("history.csv"), std::string::npos) << r.skipped[0];
  EXPECT_TRUE(r.files.empty());

  // header only (a run that stopped before its first row)
  std::ofstream(empty + "/history.csv") << "time_s,time_min,relative_density\n";
  r = viz::write_run_plots(empty);
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_NE(r.skipped[0].find("no data rows"), std::string::npos) << r.skipped[0];

  // no gnuplot: a clear message, no plot, no exception
  const auto dir = viz::testing::scratch_dir("plots_nognuplot");
  write_history(dir, true, 5);
  ::setenv("HOTPRESS_GNUPLOT", "/nonexistent/gnuplot", 1);
  r = viz::write_run_plots(dir);
  ::unsetenv("HOTPRESS_GNUPLOT");
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_NE(r.skipped[0].find("gnuplot not found"), std::string::npos) << r.skipped[0];
  EXPECT_TRUE(r.files.empty());
  EXPECT_FALSE(fs::exists(dir + "/plots/density.png"));
}

TEST(Plots, MeasuredPointsNeedTheHeatingStart)
{
  if (!gnuplot_usable())
    GTEST_SKIP() << viz::Gnuplot::not_found_message();
  const auto dir = viz::testing::scratch_dir("plots_noheating");
  write_history(dir, true, 3);
  std::ofstream(dir + "/summary.json")
    << R"({"results": {"heating_start_s": null}, "model_vs_measurement": {"points": [)"
       R"({"t_heating_min": 5, "measured_relative_density": 0.7, "model_relative_density": null}]}})";
  const viz::PlotReport r = viz::write_run_plots(dir);
  expect_png(dir + "/plots/density.png");
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("heating_start_s"), std::string::npos) << r.notes[0];
}

TEST(Plots, StudyErrorAgainstWallTime)
{
  if (!gnuplot_usable())
    GTEST_SKIP() << viz::Gnuplot::not_found_message();
  const auto dir = viz::testing::scratch_dir("plots_study");
  {
    std::ofstream s(dir + "/study.csv");
    s << "run,time_step_factor,wall_time_s,final_density_error,rms_error,note\n";
    for (int k = 0; k < 5; ++k)
      s << k << "," << std::pow(2.0, -k) << "," << 10.0 * std::pow(2.0, k) << ","
        << -0.1 * std::pow(2.0, -k) << "," << 0.05 * std::pow(4.0, -k) << ",x\n";
  }
  const viz::PlotReport r = viz::write_study_plot(dir + "/study.csv", dir + "/out/error_vs_time.png");
  EXPECT_TRUE(r.skipped.empty()) << joined(r.skipped);
  ASSERT_EQ(r.files.size(), 1u);
  expect_png(dir + "/out/error_vs_time.png");
  std::ifstream gp(dir + "/out/error_vs_time.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
  EXPECT_NE(script.find("set logscale xy"), std::string::npos);
  EXPECT_NE(script.find("'final_density_error'"), std::string::npos);
  EXPECT_NE(script.find("'rms_error'"), std::string::npos);
  EXPECT_EQ(script.find("'note'"), std::string::npos);

  std::ofstream(dir + "/bad.csv") << "wall_time_s,density\n1,0.9\n";
  const viz::PlotReport none = viz::write_study_plot(dir + "/bad.csv", dir + "/bad.png");
  ASSERT_EQ(none.skipped.size(), 1u);
  EXPECT_NE(none.skipped[0].find("no error column"), std::string::npos);
}
