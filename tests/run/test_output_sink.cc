// Unit tests of the trial outputs (run/output_sink.h) and of the run state's
// checkpoint io (run/run_state.h through run/checkpoint.h): a trial keeps
// its rows and writes no VTK and no checkpoint; the state round-trips
// through a checkpoint payload.

#include "run/checkpoint.h"
#include "run/output_sink.h"
#include "run/run_state.h"

#include <gtest/gtest.h>

namespace hotpress::run
{
  TEST(OutputSink, TrialKeepsRowsAndDropsSnapshotsAndCheckpoints)
  {
    TrialSink trial(7);
    EXPECT_EQ(trial.history_rows(), 7u);
    trial.history_row({"1", "a"});
    trial.history_row({"2", "b"});
    EXPECT_EQ(trial.history_rows(), 9u); // the committed rows and the kept ones
    trial.vtk(true);
    EXPECT_FALSE(trial.checkpoint()); // never a stop, never a file
    ASSERT_EQ(trial.rows().size(), 2u);
    EXPECT_EQ(trial.rows()[1][1], "b");
    trial.clear(); // the next iterate starts afresh
    EXPECT_TRUE(trial.rows().empty());
    EXPECT_EQ(trial.history_rows(), 7u);
  }

  TEST(RunState, RoundTripsThroughACheckpointPayload)
  {
    RunState a;
    a.loop.t                        = 12.5;
    a.loop.steps                    = 99;
    a.loop.current.relative_density = 0.71;
    a.interface.bore                = {1.0, 2e-4, 31.0, 3e-4};
    a.interface.loads.radial        = 5.0;
    a.interface.exchanges           = 3;
    a.stats.max_rate                = 1e-4;
    a.stats.stages                  = {"{}", "{\"a\": 1}"};
    a.stats.warnings                = {"w"};
    CheckpointWriter w;
    io(w, a);
    RunState         b;
    CheckpointReader r(w.data());
    io(r, b);
    EXPECT_TRUE(r.at_end());
    EXPECT_EQ(b.loop.t, 12.5);
    EXPECT_EQ(b.loop.steps, 99u);
    EXPECT_EQ(b.loop.current.relative_density, 0.71);
    EXPECT_EQ(b.interface.bore.e1, 3e-4);
    EXPECT_EQ(b.interface.loads.radial, 5.0);
    EXPECT_EQ(b.interface.exchanges, 3u);
    EXPECT_EQ(b.stats.max_rate, 1e-4);
    EXPECT_EQ(b.stats.stages, a.stats.stages);
    EXPECT_EQ(b.stats.warnings, a.stats.warnings);
  }
} // namespace hotpress::run
