// What the standard picture shows, decided without rendering: the instant,
// the files, the fields with their units, the caption.

#include "viz/run_visualization.h"
#include "viz/snapshot_scene.h"
#include "viz_test_utils.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace hotpress;
namespace fs = std::filesystem;

namespace
{
  bool contains(const std::string &s, const std::string &what)
  {
    return s.find(what) != std::string::npos;
  }

  /// The message of the std::invalid_argument prepare_snapshot throws ("" if none).
  std::string refusal(const viz::SnapshotRequest &q)
  {
    try
      {
        viz::prepare_snapshot(q);
      }
    catch (const std::invalid_argument &e)
      {
        return e.what();
      }
    return "";
  }

  /// A run directory as a coupled run with Output/vtk leaves it: snapshots at
  /// 0, 10 and 20 min, history rows every 5 min, a summary with the title.
  std::string fake_run(const std::string &name, const viz::ParticleOutput &fields = {},
                       const bool tooling = true)
  {
    const auto dir = viz::testing::scratch_dir(name);
    const auto sys = viz::testing::small_pressed_system(293.15, 3);
    viz::RunVisualization vis(dir, false, fields);
    for (const double t : {0.0, 600.0, 1200.0})
      vis.snapshot(t, sys.get(), tooling ? viz::testing::write_tooling_vtu(vis.next_tooling_base(), t) : "",
                   17.5e-3, tooling ? 10e-3 : 0.0, 5e-3);
    std::ofstream h(dir + "/history.csv");
    h << "time_s,time_min,stage,temperature_C,punch_stress_MPa,relative_density\n";
    for (int k = 0; k <= 4; ++k)
      h << 300.0 * k << "," << 5.0 * k << "," << (k < 2 ? "loading" : "heating") << "," << 20 + 270 * k
        << "," << 10.0 * k << "," << 0.64 + 0.01 * k << "\n";
    std::ofstream(dir + "/summary.json") << R"({"scene": {"Run": {"title": "Process I, short"}}})";
    return dir;
  }
} // namespace

TEST(SnapshotScene, TheLastInstantWithTheDefaultFields)
{
  const std::string   dir = fake_run("snap_defaults");
  viz::SnapshotRequest q;
  q.run_dir                 = dir;
  const viz::SnapshotScene s = viz::prepare_snapshot(q);
  EXPECT_EQ(s.time_s, 1200.0);
  EXPECT_TRUE(s.die_frame);
  EXPECT_EQ(fs::path(s.tooling_file).filename(), "tooling_0002.vtu");
  EXPECT_EQ(fs::path(s.particles_file).filename(), "particles_die_0002.vtp");
  EXPECT_EQ(s.tooling_field.name, "hoop_stress");
  EXPECT_EQ(s.particle_field.name, "neck_ratio");
  EXPECT_TRUE(contains(s.tooling_field.title, "[MPa]"));
  EXPECT_EQ(s.tooling_field.scale, 1e-6);
  EXPECT_TRUE(s.particle_field.fixed_range);
  EXPECT_EQ(s.output, (fs::path(dir) / "snapshot.png").string());
  ASSERT_EQ(s.caption.size(), 2u);
  EXPECT_EQ(s.caption[0], "Process I, short  (snap_defaults)");
  // the history row of t = 20 min: time, stage, temperature, punch stress, density
  EXPECT_TRUE(contains(s.caption[1], "t = 20.0 min (heating)")) << s.caption[1];
  EXPECT_TRUE(contains(s.caption[1], "T = 1100 \u00b0C")) << s.caption[1];
  EXPECT_TRUE(contains(s.caption[1], "punch 40.0 MPa")) << s.caption[1];
  EXPECT_TRUE(contains(s.caption[1], "relative density 0.680")) << s.caption[1];
  EXPECT_TRUE(contains(s.particles_note, "into the bore")) << s.particles_note;
  EXPECT_TRUE(s.notes.empty());
}

TEST(SnapshotScene, TheInstantNearestToTheTimeAsked)
{
  const std::string    dir = fake_run("snap_time");
  viz::SnapshotRequest q;
  q.run_dir  = dir;
  q.time_min = 14.0;
  viz::SnapshotScene s = viz::prepare_snapshot(q);
  EXPECT_EQ(s.time_s, 600.0);
  EXPECT_EQ(fs::path(s.output).filename(), "snapshot_t14min.png");
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_TRUE(contains(s.notes[0], "10.00 min")) << s.notes[0];
  q.time_min = 16.0;
  EXPECT_EQ(viz::prepare_snapshot(q).time_s, 1200.0);
  q.time_min = 10.0 + 0.5 / 60.0; // within a second: no note
  s          = viz::prepare_snapshot(q);
  EXPECT_EQ(s.time_s, 600.0);
  EXPECT_TRUE(s.notes.empty());
  q.time_min = 1e6;
  EXPECT_EQ(viz::prepare_snapshot(q).time_s, 1200.0);
  q.time_min = 0.0;
  EXPECT_EQ(viz::prepare_snapshot(q).time_s, 0.0);
}

TEST(SnapshotScene, FieldsAskedForMustBeInTheFiles)
{
  viz::ParticleOutput without_necks;
  without_necks.neck_ratio = false;
  const std::string    dir = fake_run("snap_fields", without_necks);
  viz::SnapshotRequest q;
  q.run_dir = dir;
  // the default falls back to a field the files have, and says so
  viz::SnapshotScene s = viz::prepare_snapshot(q);
  EXPECT_EQ(s.particle_field.name, "coordination");
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_TRUE(contains(s.notes[0], "neck_ratio")) << s.notes[0];
  // one asked for by name must be there
  q.particle_field = "neck_ratio";
  EXPECT_TRUE(contains(refusal(q), "Output/vtk particle fields")) << refusal(q);
  q.particle_field = "mean_stress";
  EXPECT_EQ(viz::prepare_snapshot(q).particle_field.title, "mean stress [MPa], compression +");
  q.tooling_field = "temperature";
  s               = viz::prepare_snapshot(q);
  EXPECT_EQ(s.tooling_field.offset, -273.15);
  EXPECT_TRUE(contains(s.tooling_field.title, "\u00b0C"));
  q.tooling_field = "radial_stress"; // not in the stand-in tooling file
  EXPECT_THROW(viz::prepare_snapshot(q), std::invalid_argument);
  q.tooling_field = "pressure";
  EXPECT_TRUE(contains(refusal(q), "hoop_stress, von_mises_stress")) << refusal(q);
}

TEST(SnapshotScene, ParticlesAloneInTheDemFrame)
{
  const std::string    dir = fake_run("snap_dem", {}, false);
  viz::SnapshotRequest q;
  q.run_dir                  = dir;
  const viz::SnapshotScene s = viz::prepare_snapshot(q);
  EXPECT_FALSE(s.die_frame);
  EXPECT_TRUE(s.tooling_file.empty());
  EXPECT_EQ(fs::path(s.particles_file).filename(), "particles_0002.vtp");
  EXPECT_TRUE(contains(s.particles_note, "true size")) << s.particles_note;
}

TEST(SnapshotScene, RefusesWhatIsNotARunWithVtkOutput)
{
  viz::SnapshotRequest q;
  q.run_dir = "/nonexistent/run";
  EXPECT_THROW(viz::prepare_snapshot(q), std::invalid_argument);
  q.run_dir = viz::testing::scratch_dir("snap_empty");
  EXPECT_TRUE(contains(refusal(q), "Output/vtk = true")) << refusal(q);
  q.run_dir = fake_run("snap_size");
  q.width   = 10;
  EXPECT_THROW(viz::prepare_snapshot(q), std::invalid_argument);
}
