// The frame list (View → Frame list, Ctrl+L) in the real GUI, headless, on franck.mp4: frame 0
// auto-fitted and accepted, 50 frames propagated from it (each with its error and its run's
// lost threshold), then the list driven as a person would (assets/gui/frame_list.json):
// sorted by error, its first row clicked; frames 5–12 selected by click and Shift+click and
// their fits deleted, then undone; 14–20 accepted; 3–8 deleted and re-propagated from 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "candide/io/project_file.h"
#include "gui_script_run.h"
#include "test_support.h"

namespace candide::test {
namespace {

std::map<int, ProjectFrame> by_frame(const Project& p) {
  std::map<int, ProjectFrame> m;
  for (const ProjectFrame& f : p.frames) m[f.frame] = f;
  return m;
}

// The frame with the largest error relative to its lost threshold (the timeline's scale).
int worst_frame(const Project& p) {
  int worst = -1;
  double largest = -1;
  for (const ProjectFrame& f : p.frames) {
    const double rel = f.error / f.lost_threshold;
    if (std::isfinite(rel) && rel > largest) largest = rel, worst = f.frame;
  }
  return worst;
}

CommandResult run_script(const std::string& script, const std::string& out, const std::string& size) {
  GuiRunOptions o;
  o.size = size;
  return play_gui_script(gui_script(script, out), out, o);
}

TEST(GuiFrameList, SortJumpDeleteUndoAcceptAndRepropagate) {
  const std::string out = temp_dir("gui_frame_list");
  const CommandResult r = run_script("frame_list", out, "1280x800");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // Sorted by error (worst first), the first row is the worst frame, and a click shows it.
  const Project worst = load_project(out + "/worst.json");
  ASSERT_EQ(worst.frames.size(), 51u) << "frame 0 and the 50 frames propagated from it";
  const int w = worst_frame(worst);
  ASSERT_GT(w, 0);
  EXPECT_EQ(worst.view.current_frame, w);
  EXPECT_TRUE(std::filesystem::exists(out + "/frame_list.png"));

  // Delete 5–12: exactly those lose their fits; one Ctrl+Z gives back the same file.
  const Project deleted = load_project(out + "/deleted.json");
  const auto d = by_frame(deleted);
  for (int f = 0; f <= 50; ++f) EXPECT_EQ(d.count(f), (f >= 5 && f <= 12) ? 0u : 1u) << "frame " << f;
  EXPECT_EQ(read_text(out + "/undone.json"), read_text(out + "/before_delete.json"));

  // Accept 14–20: key frames, the rest as they were; one Ctrl+Z takes all seven back.
  const auto a = by_frame(load_project(out + "/accepted.json"));
  const auto before = by_frame(load_project(out + "/before_delete.json"));
  for (int f = 1; f <= 50; ++f) {
    ASSERT_EQ(a.count(f), 1u) << "frame " << f;
    EXPECT_EQ(before.at(f).status, FrameStatus::propagated) << "frame " << f;
    EXPECT_EQ(a.at(f).status, (f >= 14 && f <= 20) ? FrameStatus::key : FrameStatus::propagated) << "frame " << f;
  }
  const auto au = by_frame(load_project(out + "/accept_undone.json"));
  for (int f = 14; f <= 20; ++f) EXPECT_EQ(au.at(f).status, FrameStatus::propagated) << "frame " << f;

  // Re-propagate 2→9 over the hole deleted at 3–8: each of them fitted again, by a run.
  const auto hole = by_frame(load_project(out + "/hole.json"));
  for (int f = 3; f <= 8; ++f) EXPECT_EQ(hole.count(f), 0u) << "frame " << f;
  const auto re = by_frame(load_project(out + "/repropagated.json"));
  for (int f = 3; f <= 8; ++f) {
    ASSERT_EQ(re.count(f), 1u) << "frame " << f << " was not re-propagated";
    EXPECT_EQ(re.at(f).status, FrameStatus::propagated) << "frame " << f;
    EXPECT_TRUE(std::isfinite(re.at(f).error / re.at(f).lost_threshold)) << "frame " << f;
  }
  // The run starts from frame 2's fit and leaves it as it was.
  EXPECT_EQ(re.at(2).error, hole.at(2).error);
  EXPECT_EQ(re.at(2).fit.pose.tx, hole.at(2).fit.pose.tx);
}

TEST(GuiFrameList, ReRunningScatteredFramesIsRefusedAndChangesNothing) {
  // Rows 0–1 while sorted by review distance are frames checked 25 apart: a run from the first
  // to the last would replace the fits of every frame between them, which nobody selected.
  // The script fails unless the status line says why; no fit may change.
  const std::string out = temp_dir("gui_frame_list_scattered");
  const CommandResult r = run_script("frame_list_scattered", out, "1280x800");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto before = by_frame(load_project(out + "/before.json")), after = by_frame(load_project(out + "/after.json"));
  ASSERT_EQ(before.size(), after.size());
  ASSERT_GE(before.size(), 40u);
  for (const auto& [f, pf] : before) {
    ASSERT_EQ(after.count(f), 1u) << "frame " << f << " lost its fit";
    EXPECT_EQ(after.at(f).status, pf.status) << "frame " << f;
    const double e0 = pf.error, e1 = after.at(f).error;  // NaN: a frame no adapter scored
    EXPECT_TRUE(e1 == e0 || (std::isnan(e0) && std::isnan(e1))) << "frame " << f << "'s fit changed";
  }
}

TEST(GuiFrameList, ScrollsToTheCurrentFrameWhenItChangesElsewhere) {
  // All 4800 frames listed ("fitted only" unticked), the list at its top. The current frame
  // moved by the frame field (3000), End (4799), Left (4798) and Home (0): each time the script
  // (frame_list_reveal.json) fails unless that frame's row is in the list's visible rows; and
  // unless the list, scrolled away by the wheel between two moves, stays where the person put it.
  const std::string out = temp_dir("gui_frame_list_reveal");
  const CommandResult r = run_script("frame_list_reveal", out, "1280x800");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(load_project(out + "/end.json").view.current_frame, 0);
}

// The smallest layout the GUI is made for: the list is reached from the View menu, sorted,
// and its first row is still the worst frame.
TEST(GuiFrameList, WorksAt800x500) {
  const std::string out = temp_dir("gui_frame_list_small");
  const CommandResult r = run_script("frame_list_small", out, "800x500");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project worst = load_project(out + "/worst.json");
  const int w = worst_frame(worst);
  ASSERT_GT(w, 0);
  EXPECT_EQ(worst.view.current_frame, w);
  EXPECT_TRUE(std::filesystem::exists(out + "/frame_list_small.png"));
}

}  // namespace
}  // namespace candide::test
