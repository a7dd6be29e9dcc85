// Long runs that survive (hotpress run with checkpoints, --resume, signals):
// a run killed with SIGKILL at an arbitrary instant and resumed writes the
// same history as an uninterrupted run, bitwise (DEM-only, same thread
// count), with no lost or repeated rows; SIGINT stops cleanly with a final
// checkpoint; a corrupt, foreign or other-version checkpoint is refused with
// a message and changes nothing.

#include "cli_test_utils.h"
#include "common/csv.h"
#include "tests/history_compare.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace hotpress::testing;

namespace
{
  const std::string scene = HOTPRESS_SOURCE_DIR "/inputs/studies/short_process.prm";

  void expect_same_history(const std::string &a_dir, const std::string &b_dir)
  {
    hotpress::testing::expect_same_history(hotpress::read_csv(a_dir + "/history.csv"),
                                           hotpress::read_csv(b_dir + "/history.csv"));
  }

  /// The uninterrupted reference run (once per test binary).
  const std::string &reference_run()
  {
    static const std::string dir = [] {
      const std::string d = temp_path("ckpt_reference");
      const Result      r = run_hotpress({"run", scene, "--output", d, "--quiet"});
      EXPECT_EQ(r.code, 0) << r.output;
      return d;
    }();
    return dir;
  }
} // namespace

TEST(Checkpoint, KilledAnywhereAndResumedEqualsTheUninterruptedRun)
{
  const std::string ref = reference_run();
  const std::string dir = temp_path("ckpt_killed");
  const pid_t       pid = spawn_hotpress(
    {"run", scene, "--output", dir, "--quiet", "--set", "Output/checkpoint interval [min]=2"});
  // kill it some rows after its second checkpoint: the rows after the checkpoint
  // must be dropped and written again by the resumed run
  ASSERT_TRUE(wait_for([&] { return fs::exists(dir + "/checkpoint.bin") && count_lines(dir + "/history.csv") > 25; }));
  kill(pid, SIGKILL);
  EXPECT_EQ(wait_exit(pid), -SIGKILL);
  const std::size_t rows_at_kill = count_lines(dir + "/history.csv");
  EXPECT_LT(rows_at_kill, count_lines(ref + "/history.csv")) << "killed before the end";
  const Result r = run_hotpress({"run", scene, "--resume", dir, "--quiet", "--set",
                                 "Output/checkpoint interval [min]=2"});
  ASSERT_EQ(r.code, 0) << r.output;
  expect_same_history(ref, dir);
  fs::remove_all(dir);
}

TEST(Checkpoint, SigintStopsCleanlyWithACheckpointAndTheRunResumes)
{
  const std::string ref = reference_run();
  const std::string dir = temp_path("ckpt_sigint");
  const pid_t       pid = spawn_hotpress({"run", scene, "--output", dir, "--quiet"});
  ASSERT_TRUE(wait_for([&] { return count_lines(dir + "/history.csv") > 20; }));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  EXPECT_TRUE(fs::exists(dir + "/checkpoint.bin")) << "a final checkpoint without a checkpoint interval";
  EXPECT_TRUE(contains(read_file(dir + "/summary.json"), "\"interrupted\": true"));
  // resumed from the run directory alone (its scene.prm)
  const Result r = run_hotpress({"run", "--resume", dir, "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output;
  expect_same_history(ref, dir);
  EXPECT_TRUE(contains(read_file(dir + "/summary.json"), "\"interrupted\": false"));
  fs::remove_all(dir);
}

TEST(Checkpoint, BadCheckpointsAreRefusedAndChangeNothing)
{
  const std::string dir = temp_path("ckpt_bad");
  const pid_t       pid = spawn_hotpress({"run", scene, "--output", dir, "--quiet"});
  ASSERT_TRUE(wait_for([&] { return count_lines(dir + "/history.csv") > 10; }));
  kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 130);
  const std::string good    = read_file(dir + "/checkpoint.bin");
  const std::string history = read_file(dir + "/history.csv");
  auto refused = [&](const std::string &bytes, const std::string &message,
                     std::vector<std::string> extra = {}) {
    std::ofstream(dir + "/checkpoint.bin", std::ios::binary) << bytes;
    std::vector<std::string> args = {"run"};
    args.insert(args.end(), extra.begin(), extra.end());
    for (const char *a : {"--resume", dir.c_str(), "--quiet"})
      args.push_back(a);
    const Result r = run_hotpress(args);
    EXPECT_NE(r.code, 0) << message;
    EXPECT_TRUE(contains(r.output, message)) << r.output;
    EXPECT_EQ(read_file(dir + "/history.csv"), history) << "nothing written for: " << message;
  };
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 1;
  refused(flipped, "corrupt");
  std::string version = good;
  version[20]         = 99; // the format version follows the 20-byte magic (a version no build wrote)
  refused(version, "format version 99");
  refused(good.substr(0, good.size() - 100), "truncated");
  refused("a text file\n", "not a hotpress checkpoint");
  refused(good, "another scene", {HOTPRESS_SOURCE_DIR "/inputs/process_I.prm"});
  fs::remove(dir + "/checkpoint.bin");
  refused("", "not a hotpress checkpoint");
  fs::remove(dir + "/checkpoint.bin");
  const Result none = run_hotpress({"run", "--resume", dir, "--quiet"});
  EXPECT_NE(none.code, 0);
  EXPECT_TRUE(contains(none.output, "no checkpoint")) << none.output;
  // and the good checkpoint still resumes
  std::ofstream(dir + "/checkpoint.bin", std::ios::binary) << good;
  EXPECT_EQ(run_hotpress({"run", "--resume", dir, "--quiet"}).code, 0);
  fs::remove_all(dir);
}

TEST(Checkpoint, CoupledRunResumesWithinRoundOff)
{
  // staggered coupling with the deal.II tooling, first 10 min of process I
  const std::vector<std::string> set = {"--set", "Run/stop time [min]=10", "--set", "Run/threads=1",
                                        "--set", "Output/plots=false"};
  const std::string coupled = HOTPRESS_SOURCE_DIR "/inputs/process_I_coupled.prm";
  const std::string ref     = temp_path("ckpt_coupled_ref");
  std::vector<std::string> a = {"run", coupled, "--output", ref, "--quiet"};
  a.insert(a.end(), set.begin(), set.end());
  ASSERT_EQ(run_hotpress(a).code, 0);
  const std::string        dir = temp_path("ckpt_coupled");
  std::vector<std::string> b   = {"run", coupled, "--output", dir, "--quiet"};
  b.insert(b.end(), set.begin(), set.end());
  const pid_t pid = spawn_hotpress(b);
  ASSERT_TRUE(wait_for([&] { return count_lines(dir + "/history.csv") > 8; }));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  std::vector<std::string> c = {"run", coupled, "--resume", dir, "--quiet"};
  c.insert(c.end(), set.begin(), set.end());
  const Result r = run_hotpress(c);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto x = hotpress::read_csv(ref + "/history.csv"), y = hotpress::read_csv(dir + "/history.csv");
  ASSERT_EQ(x.rows.size(), y.rows.size());
  const auto rx = x.numeric_column("relative_density"), ry = y.numeric_column("relative_density");
  const auto bx = x.numeric_column("bore_radial_strain"), by = y.numeric_column("bore_radial_strain");
  for (std::size_t k = 0; k < rx.size(); ++k)
    {
      EXPECT_NEAR(rx[k], ry[k], 1e-9) << "row " << k;
      EXPECT_NEAR(bx[k], by[k], 1e-12) << "row " << k;
    }
  fs::remove_all(ref);
  fs::remove_all(dir);
}
