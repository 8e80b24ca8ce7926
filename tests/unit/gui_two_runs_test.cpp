// Two runs over the same frames in the GUI (issue: a backward run between two keys silently
// replaced the forward run's frames): key frames 0 and 10 on franck.mp4, "Propagate →" from
// 0 to 10, then "← Propagate" from 10 back to 0. Each frame between them must end with the
// better of its two fits by the error relative to each run's lost threshold
// (track/better_fit.h). The backward run's fits are not saved on their own, so the check is
// against the forward run's: no frame may end worse than the forward run left it.
#include <gtest/gtest.h>

#include <cmath>

#include "candide/io/project_file.h"
#include "gui_script_run.h"
#include "test_support.h"

namespace candide::test {
namespace {

double relative(const ProjectFrame& f) { return f.error / f.lost_threshold; }

TEST(GuiTwoRuns, EachFrameBetweenTwoKeysKeepsTheBetterOfTheTwoRunsFits) {
  const std::string out = temp_dir("gui_two_runs");
  const CommandResult r = play_gui_script(gui_script("two_runs", out), out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project forward = load_project(out + "/forward.json");
  const Project both = load_project(out + "/both.json");
  ASSERT_EQ(forward.frames.size(), both.frames.size());
  int kept = 0, replaced = 0;
  for (size_t i = 0; i < both.frames.size(); ++i) {
    const ProjectFrame& a = forward.frames[i];
    const ProjectFrame& b = both.frames[i];
    ASSERT_EQ(a.frame, b.frame);
    if (a.frame <= 0 || a.frame >= 10) continue;  // the two keys
    ASSERT_EQ(a.status, FrameStatus::propagated) << "frame " << a.frame;
    ASSERT_TRUE(std::isfinite(relative(a)) && std::isfinite(relative(b))) << "frame " << a.frame;
    EXPECT_LE(relative(b), relative(a)) << "frame " << a.frame << " ended worse than the forward run left it";
    const bool same = a.fit.au == b.fit.au && a.fit.pose.tx == b.fit.pose.tx && a.fit.pose.ty == b.fit.pose.ty &&
                      a.fit.pose.ry == b.fit.pose.ry && a.error == b.error;
    (same ? kept : replaced)++;
  }
  std::printf("between the keys: %d frames kept the forward fit, %d took the backward one\n", kept, replaced);
  EXPECT_EQ(kept + replaced, 9);
  // On these frames each run wins somewhere (6 and 3 when this was written), so both sides
  // of the choice are exercised; a backward run replacing everything made 6 frames worse.
  EXPECT_GT(kept, 0);
  EXPECT_GT(replaced, 0);
}

}  // namespace
}  // namespace candide
