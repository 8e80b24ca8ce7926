// Recovery inside the GUI's propagation: across a stretch where the face is gone (franck.mp4
// frames 0–39 as an image folder, frames 15–19 black), "Propagate →" re-detects and resumes by
// default, as `candide track` does, through the same engine path (track/checked_track.h):
// the same statuses frame by frame as the command line. A key frame in the way is never
// written over: the run stops at it, whether it meets it while propagating or while
// re-detecting. "Stop at a lost frame" ends the run at the first lost frame instead. The GUI
// runs for real, headless on OSMesa through a script.
#include <gtest/gtest.h>

#include "candide/io/project_file.h"
#include "black_span_folder.h"
#include "gui_script_run.h"
#include "test_support.h"

namespace candide {
namespace {

// The seed project opened in the GUI, its propagation run from frame 0 (re-detecting after a
// lost frame, or with "Stop at a lost frame" ticked), and the project it saved.
Project propagate_in_gui(const std::string& dir, const std::string& name, const Project& seed, bool stop_on_lost) {
  return test::project_after_gui_steps(
      dir, name, seed,
      // The adapter settings are below the fit's sections: those are folded first.
      std::string(stop_on_lost ? "{\"click\":\"Texture\"},{\"frames\":2},{\"click\":\"Pose\"},{\"frames\":2},"
                                 "{\"click\":\"Animation units\"},{\"frames\":2},"
                                 "{\"click\":\"Stop at a lost frame\"},{\"frames\":2},"
                               : "") +
          "{\"click\":\"Propagate →\"},{\"wait_job\":true}");
}

void expect_same_fit(const ProjectFrame& a, const ProjectFrame& b, int f) {
  EXPECT_EQ(to_string(a.status), to_string(b.status)) << "frame " << f;
  EXPECT_EQ(a.source, b.source) << "frame " << f;
  EXPECT_EQ(a.fit.pose.rx, b.fit.pose.rx) << "frame " << f;
  EXPECT_EQ(a.fit.pose.ry, b.fit.pose.ry) << "frame " << f;
  EXPECT_EQ(a.fit.pose.rz, b.fit.pose.rz) << "frame " << f;
  EXPECT_EQ(a.fit.pose.tx, b.fit.pose.tx) << "frame " << f;
  EXPECT_EQ(a.fit.pose.ty, b.fit.pose.ty) << "frame " << f;
  EXPECT_EQ(a.fit.pose.scale, b.fit.pose.scale) << "frame " << f;
  EXPECT_EQ(a.fit.au, b.fit.au) << "frame " << f;
}

class GuiTrackRecovery : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::temp_dir("gui_track_recovery");
    frames_ = test::folder_with_black_span(dir_);
    auto r = test::run_candide("track " + frames_ + " --detect --project " + dir_ + "/tracked.json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static std::string dir_, frames_;
};
std::string GuiTrackRecovery::dir_, GuiTrackRecovery::frames_;

TEST_F(GuiTrackRecovery, ResumesAfterTheLostSpanAndStopsAtTheKeyFrameBeyond) {
  const Project tracked = load_project(dir_ + "/tracked.json");
  const Project seed = test::key_frames_project(tracked, {0, 30}, {0, 30});
  const Project gui = propagate_in_gui(dir_, "resume", seed, false);
  // The command line from the same key frames, for the agreement frame by frame.
  save_project(dir_ + "/cli.json", seed);
  auto r = test::run_candide("track " + frames_ + " --project " + dir_ + "/cli.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("reached key frame 30"), std::string::npos) << r.out;
  const Project cli = load_project(dir_ + "/cli.json");

  for (int f = 1; f < 15; ++f) {
    ASSERT_NE(test::project_frame(gui, f), nullptr) << "frame " << f;
    EXPECT_EQ(test::project_frame(gui, f)->status, FrameStatus::propagated) << "frame " << f;
  }
  // 15: the propagation's fit on the first black frame, lost; 16–19: no face, lost with no fit
  // (kept in the project as such); 20: the restart; on to the key frame.
  ASSERT_NE(test::project_frame(gui, 15), nullptr);
  EXPECT_EQ(test::project_frame(gui, 15)->status, FrameStatus::lost);
  for (int f = 16; f < 20; ++f) {
    ASSERT_NE(test::project_frame(gui, f), nullptr) << "frame " << f;
    EXPECT_EQ(test::project_frame(gui, f)->status, FrameStatus::lost) << "frame " << f;
    EXPECT_FALSE(test::project_frame(gui, f)->has_fit) << "frame " << f << " should have no fit";
  }
  ASSERT_NE(test::project_frame(gui, 20), nullptr) << "the run did not resume after the black frames";
  EXPECT_EQ(test::project_frame(gui, 20)->status, FrameStatus::redetected);
  EXPECT_EQ(test::project_frame(gui, 20)->source, RecordSource::dlib68);
  for (int f = 21; f < 30; ++f) {
    ASSERT_NE(test::project_frame(gui, f), nullptr) << "frame " << f;
    EXPECT_EQ(test::project_frame(gui, f)->status, FrameStatus::propagated) << "frame " << f;
  }
  // The key frame is the person's, exactly as it was; nothing past it is touched.
  ASSERT_NE(test::project_frame(gui, 30), nullptr);
  expect_same_fit(*test::project_frame(gui, 30), *test::project_frame(seed, 30), 30);
  for (int f = 31; f < 40; ++f) EXPECT_EQ(test::project_frame(gui, f), nullptr) << "the run went past key frame 30 to " << f;
  // The review check ran where `track` runs it (every 25 frames from the start).
  EXPECT_TRUE(test::project_frame(gui, 25)->review == test::project_frame(gui, 25)->review) << "frame 25 has no review distance";
  // One engine path: the command line gives the same frames, statuses and fits.
  for (int f = 0; f < 40; ++f) {
    const ProjectFrame* g = test::project_frame(gui, f);
    const ProjectFrame* c = test::project_frame(cli, f);
    ASSERT_EQ(g != nullptr, c != nullptr) << "frame " << f << " is decided by only one of them";
    if (!g) continue;
    EXPECT_EQ(g->has_fit, c->has_fit) << "frame " << f;
    expect_same_fit(*g, *c, f);
  }
}

TEST_F(GuiTrackRecovery, KeyFrameInsideTheLostSpanStopsTheReDetectionUntouched) {
  // A person's fit on black frame 18 (frame 14's): re-detection after lost frame 15 finds no
  // face on 16 and 17, then meets the key frame and stops there, leaving it as it was.
  const Project tracked = load_project(dir_ + "/tracked.json");
  const Project seed = test::key_frames_project(tracked, {0, 18}, {0, 14});
  const Project gui = propagate_in_gui(dir_, "key_inside", seed, false);
  ASSERT_NE(test::project_frame(gui, 15), nullptr);
  EXPECT_EQ(test::project_frame(gui, 15)->status, FrameStatus::lost);
  ASSERT_NE(test::project_frame(gui, 18), nullptr);
  expect_same_fit(*test::project_frame(gui, 18), *test::project_frame(seed, 18), 18);
  for (int f = 19; f < 40; ++f) EXPECT_EQ(test::project_frame(gui, f), nullptr) << "the run went past key frame 18 to " << f;
}

TEST_F(GuiTrackRecovery, StopAtALostFrameEndsTheRunThere) {
  const Project tracked = load_project(dir_ + "/tracked.json");
  const Project seed = test::key_frames_project(tracked, {0}, {0});
  const Project gui = propagate_in_gui(dir_, "stop", seed, true);
  for (int f = 1; f < 15; ++f) {
    ASSERT_NE(test::project_frame(gui, f), nullptr) << "frame " << f;
    EXPECT_EQ(test::project_frame(gui, f)->status, FrameStatus::propagated) << "frame " << f;
  }
  ASSERT_NE(test::project_frame(gui, 15), nullptr);
  EXPECT_EQ(test::project_frame(gui, 15)->status, FrameStatus::lost);
  for (int f = 16; f < 40; ++f) EXPECT_EQ(test::project_frame(gui, f), nullptr) << "the run went on past lost frame 15 to " << f;
  // The choice is saved with the project …
  ASSERT_TRUE(gui.view.present);
  EXPECT_TRUE(gui.view.stop_on_lost);
}

TEST_F(GuiTrackRecovery, AProjectSavedWithStopAtALostFrameReopensWithIt) {
  // … and comes back: a project saved with the box ticked stops at the lost frame without
  // anyone ticking it again, and saves it ticked.
  const Project tracked = load_project(dir_ + "/tracked.json");
  Project seed = test::key_frames_project(tracked, {0}, {0});
  seed.view.present = true;
  seed.view.stop_on_lost = true;
  const Project gui = propagate_in_gui(dir_, "stop_reopened", seed, false);
  ASSERT_NE(test::project_frame(gui, 15), nullptr);
  EXPECT_EQ(test::project_frame(gui, 15)->status, FrameStatus::lost);
  for (int f = 16; f < 40; ++f) EXPECT_EQ(test::project_frame(gui, f), nullptr) << "the run went on past lost frame 15 to " << f;
  EXPECT_TRUE(gui.view.stop_on_lost);
}

}  // namespace
}  // namespace candide
