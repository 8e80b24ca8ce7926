// The GUI's propagation and `candide track` are one engine path (track/tracking_setup.h):
// the same project, propagated from the same key frame, must give the same fits, the same
// Eq. 4 errors and the same statuses (the lost decisions) frame by frame. The GUI runs for
// real, headless on OSMesa through a script, as a person would click "Propagate".
#include <gtest/gtest.h>

#include <filesystem>

#include "candide/io/project_file.h"
#include "gui_script_run.h"
#include "test_support.h"

namespace candide {
namespace {

namespace fs = std::filesystem;

std::string media(const std::string& name) { return std::string(CANDIDE_ASSETS_DIR) + "/media/" + name; }

TEST(GuiTrackAgreement, SameKeyFramesGiveSameFitsAndLostDecisions) {
  const std::string dir = test::temp_dir("gui_track_agreement");
  const std::string video = media("franck.mp4");
  // Two of a person's fits, 40 frames apart: the start (frame 0) and a key frame the
  // propagation must stop at; both are learnt from (template and lost threshold).
  auto r = test::run_candide("track '" + video + "' --detect --frames 0:41 --project " + dir + "/seed.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project seed = test::key_frames_project(load_project(dir + "/seed.json"), {0, 40}, {0, 40});
  ASSERT_EQ(seed.frames.size(), 2u);
  save_project(dir + "/cli.json", seed);

  r = test::run_candide("track '" + video + "' --frames 0:51 --project " + dir + "/cli.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("reached key frame 40"), std::string::npos) << r.out;

  const Project gui = test::project_after_gui_steps(dir, "gui", seed, "{\"click\":\"Propagate →\"},{\"wait_job\":true}");

  const Project cli = load_project(dir + "/cli.json");
  int compared = 0;
  for (int f = 0; f <= 41; ++f) {
    const ProjectFrame* c = test::project_frame(cli, f);
    const ProjectFrame* g = test::project_frame(gui, f);
    // A frame lost on one side only would stop one run early: presence must agree too.
    ASSERT_EQ(g != nullptr, c != nullptr) << "frame " << f << " is fitted by only one of them";
    if (!c) continue;
    ++compared;
    EXPECT_EQ(to_string(g->status), to_string(c->status)) << "frame " << f;
    EXPECT_EQ(g->source, c->source) << "frame " << f;
    EXPECT_EQ(g->fit.pose.rx, c->fit.pose.rx) << "frame " << f;
    EXPECT_EQ(g->fit.pose.ry, c->fit.pose.ry) << "frame " << f;
    EXPECT_EQ(g->fit.pose.rz, c->fit.pose.rz) << "frame " << f;
    EXPECT_EQ(g->fit.pose.tx, c->fit.pose.tx) << "frame " << f;
    EXPECT_EQ(g->fit.pose.ty, c->fit.pose.ty) << "frame " << f;
    EXPECT_EQ(g->fit.pose.scale, c->fit.pose.scale) << "frame " << f;
    EXPECT_EQ(g->fit.au, c->fit.au) << "frame " << f;
    if (f > 0 && f < 40) {
      EXPECT_EQ(g->error, c->error) << "frame " << f;
      // Both record the threshold the run judged the fit by; a propagated fit is under it.
      EXPECT_EQ(g->lost_threshold, c->lost_threshold) << "frame " << f;
      EXPECT_GT(c->lost_threshold, 0) << "frame " << f << " has no lost threshold";
      if (c->status == FrameStatus::propagated) {
        EXPECT_LT(c->error / c->lost_threshold, 1.0) << "frame " << f;
      }
      EXPECT_EQ(c->lost_threshold, test::project_frame(cli, 1)->lost_threshold) << "one run, one threshold: frame " << f;
    }
  }
  EXPECT_GE(compared, 12) << "too few frames were propagated to compare";
  EXPECT_EQ(test::project_frame(gui, 41), nullptr) << "the propagation went past the key frame";
  EXPECT_EQ(test::project_frame(gui, 40)->status, FrameStatus::key);
}

}  // namespace
}  // namespace candide
