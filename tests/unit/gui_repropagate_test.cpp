// After a re-propagation, what the run did to each frame's earlier fit (issue: nothing showed
// whether a frame got better; each run's error was relative to its own lost threshold, from a
// new template). Real GUI, headless, franck.mp4: a key frame, a run of 50 frames, the key
// corrected by a drag, the same run again. The GUI's figures are checked against the vertices
// the two runs' exported tables hold, and Jump to worst and Train against the saved project.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "candide/io/frame_table.h"
#include "candide/io/project_file.h"
#include "gui_script_run.h"
#include "test_support.h"

namespace candide::test {
namespace {

const char* kSteps = R"({"steps":[
  {"click":"Auto-fit"}, {"wait_job":true}, {"frames":2}, {"key":"K"}, {"frames":1},
  {"click":"Propagate →"}, {"wait_job":true}, {"frames":2}, {"export":"first.csv"},
  {"key":"Home"}, {"frames":2}, {"drag_vertex":{"vertex":65,"by":[3,2]}}, {"frames":2},
  {"click":"Propagate →"}, {"wait_job":true}, {"frames":2}, {"save_status":"second.txt"}, {"export":"second.csv"},
  {"save":"second.json"},
  {"key":"Home"}, {"frames":1}, {"key":"Right"}, {"frames":2}, {"expect_shown":"last run change"},
  {"click":"Jump to worst frame"}, {"frames":2}, {"save_status":"worst.txt"}, {"save":"worst.json"},
  {"key":"K"}, {"frames":1}, {"click":"Train"}, {"wait_job":true}, {"frames":2},
  {"expect_status":"Too few key frames to be useful: 1 texture mode from 2 frames"}
]})";

TEST(GuiRepropagate, SaysPerFrameHowFarEachEarlierFitMovedOnOneScaleAndNamesTheWorstFrame) {
  const std::string dir = temp_dir("gui_repropagate");
  write_text(dir + "/s.json", kSteps);
  const CommandResult r = play_gui_script(dir + "/s.json", dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string out = dir + "/out";

  // The truth: each frame's vertices after the first run and after the second.
  const FrameTable first = read_frame_table(out + "/first.csv"), second = read_frame_table(out + "/second.csv");
  int moved = 0, farthest = -1, fitted_before = 0;
  double sum = 0, most = 0;
  for (int f = 1; f <= 50; ++f) {
    ASSERT_EQ(first.vertices[f].cols(), 113) << "frame " << f;
    ++fitted_before;
    const double d = (second.vertices[f] - first.vertices[f]).colwise().norm().mean();
    if (d > 1e-6) ++moved, sum += d;
    if (d > most) most = d, farthest = f;
  }
  ASSERT_GT(moved, 0);
  const std::string said = read_text(out + "/second.txt");
  const size_t at = said.find("; of the ");
  ASSERT_NE(at, std::string::npos) << said;
  int n = 0, n_moved = 0, at_frame = 0, better = 0, worse = 0, kept = 0;
  double mean = 0, max = 0;
  ASSERT_EQ(std::sscanf(said.c_str() + at,
                        "; of the %d frames fitted before, %d moved (%lf px on average, %lf px at most, on frame %d), %d got "
                        "better and %d worse on this run's scale, %d kept",
                        &n, &n_moved, &mean, &max, &at_frame, &better, &worse, &kept),
            8)
      << said;
  EXPECT_EQ(n, fitted_before);
  EXPECT_EQ(n_moved, moved);
  EXPECT_NEAR(mean, sum / moved, 0.051);
  EXPECT_NEAR(max, most, 0.051);
  EXPECT_EQ(at_frame, farthest);
  EXPECT_EQ(better + worse, moved);
  EXPECT_EQ(kept + moved, n);

  // One scale: every frame the second run went over is scored against its lost threshold,
  // the frames that kept the first run's fit included.
  const Project p = load_project(out + "/second.json");
  double threshold = NAN;
  for (const ProjectFrame& pf : p.frames) {
    if (pf.frame < 1 || pf.frame > 50) continue;
    if (std::isnan(threshold)) threshold = pf.lost_threshold;
    EXPECT_EQ(pf.lost_threshold, threshold) << "frame " << pf.frame << " is on another run's scale";
  }

  // Jump to worst frame names the frame it went to (the saved current frame) and its error.
  const Project w = load_project(out + "/worst.json");
  int worst = -1;
  double worst_error = -1;
  for (const ProjectFrame& pf : w.frames)
    if (pf.status != FrameStatus::key && pf.error / pf.lost_threshold > worst_error)
      worst_error = pf.error / pf.lost_threshold, worst = pf.frame;
  EXPECT_EQ(w.view.current_frame, worst);
  char expected[96];
  std::snprintf(expected, sizeof expected, "Frame %d has the worst error of the tracked frames: %.3f of lost", worst, worst_error);
  EXPECT_NE(read_text(out + "/worst.txt").find(expected), std::string::npos) << read_text(out + "/worst.txt");
}

}  // namespace
}  // namespace candide::test
