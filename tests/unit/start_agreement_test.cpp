// One start for every path (issue 23 item 4; engine/README.md, "The start"): the GUI's Auto-fit,
// `candide track --detect` and `candide fit --detect` on the same frame give the same fit, σ
// included, because all three call the engine's one start. The GUI runs for real, headless on
// OSMesa through a script, as a person would press Auto-fit on frame 100 of franck.mp4.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "candide/io/fit_json.h"
#include "candide/io/project_file.h"
#include "candide/track/frame_source.h"
#include "test_support.h"

namespace candide {
namespace {

std::string media(const std::string& name) { return std::string(CANDIDE_ASSETS_DIR) + "/media/" + name; }

void expect_same_fit(const Fit& a, const Fit& b) {
  EXPECT_EQ(a.pose.rx, b.pose.rx);
  EXPECT_EQ(a.pose.ry, b.pose.ry);
  EXPECT_EQ(a.pose.rz, b.pose.rz);
  EXPECT_EQ(a.pose.tx, b.pose.tx);
  EXPECT_EQ(a.pose.ty, b.pose.ty);
  EXPECT_EQ(a.pose.scale, b.pose.scale);
  EXPECT_EQ(a.au, b.au);
}

TEST(StartAgreement, AutoFitTrackDetectAndFitDetectGiveOneFit) {
  const std::string dir = test::temp_dir("start_agreement");
  const std::string video = media("franck.mp4");
  constexpr int kFrame = 100;
  auto r = test::run_candide("track '" + video + "' --detect --frames 100:101 --project " + dir + "/track.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project track = load_project(dir + "/track.json");
  const ProjectFrame* t = test::project_frame(track, kFrame);
  ASSERT_NE(t, nullptr);
  ASSERT_FALSE(track.sigma.empty()) << "the detection fits the person's shape units";

  // The GUI on the same media, opened at frame 100 with nothing fitted yet.
  Project fresh = track;
  fresh.frames.clear();
  fresh.sigma.clear();
  fresh.view.present = true;
  fresh.view.current_frame = kFrame;
  const Project gui = test::project_after_gui_steps(dir, "gui", fresh, "{\"click\":\"Auto-fit\"},{\"wait_job\":true}");
  const ProjectFrame* g = test::project_frame(gui, kFrame);
  ASSERT_NE(g, nullptr) << "Auto-fit gave frame " << kFrame << " no fit";
  EXPECT_EQ(to_string(g->source), to_string(t->source));
  EXPECT_EQ(to_string(g->status), to_string(t->status));
  expect_same_fit(g->fit, t->fit);
  EXPECT_EQ(gui.sigma, track.sigma) << "Auto-fit and track --detect fit the same σ";
  EXPECT_EQ(g->review, t->review);

  // `candide fit --detect` on the same frame, written out losslessly.
  auto source = open_frame_source(video);
  cv::Mat bgr;
  ASSERT_TRUE(source->read(kFrame, bgr));
  cv::imwrite(dir + "/frame.png", bgr);
  r = test::run_candide("fit " + dir + "/frame.png --detect -o " + dir + "/fit.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Fit fit = read_fit_file(dir + "/fit.json");
  expect_same_fit(fit, t->fit);
  EXPECT_EQ(fit.su, track.sigma) << "fit --detect and track --detect fit the same σ";
}

TEST(StartAgreement, AutoFitKeepsTheShapeOnceOtherFramesHaveFits) {
  // σ is the person's once frames are fitted under it: an Auto-fit then keeps it (as a
  // re-detection does), so no other frame's mesh moves.
  const std::string dir = test::temp_dir("start_agreement_keep");
  auto r = test::run_candide("track '" + media("franck.mp4") + "' --detect --frames 100:101 --project " + dir + "/track.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Project p = test::key_frames_project(load_project(dir + "/track.json"), {0}, {100});
  ASSERT_EQ(p.frames.size(), 1u);
  p.sigma["Head height"] += 0.1;  // the person's σ, not the one frame 100's detection fits
  p.view.present = true;
  p.view.current_frame = 100;
  const Project gui = test::project_after_gui_steps(dir, "gui", p, "{\"click\":\"Auto-fit\"},{\"wait_job\":true}");
  const ProjectFrame* g = test::project_frame(gui, 100);
  ASSERT_NE(g, nullptr) << "Auto-fit gave frame 100 no fit";
  EXPECT_EQ(g->source, RecordSource::dlib68);
  EXPECT_EQ(gui.sigma, p.sigma);
}

}  // namespace
}  // namespace candide
