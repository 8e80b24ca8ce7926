// A track that meets lost frames: franck.mp4 frames with a black span in the middle, as an
// image folder, tracked through the real command line with the real landmark detector.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "candide/io/frame_table.h"
#include "candide/io/project_file.h"
#include "black_span_folder.h"
#include "test_support.h"

using namespace candide;

namespace {

std::string media(const std::string& name) { return std::string(CANDIDE_ASSETS_DIR) + "/media/" + name; }


}  // namespace

TEST(TrackRecovery, BlackSpanIsLostThenRedetectedAndResumed) {
  const std::string dir = test::temp_dir("track_recovery");
  const std::string frames = test::folder_with_black_span(dir);
  auto r = test::run_candide("track " + frames + " --detect -o " + dir + "/fits.csv --project " + dir + "/p.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 36: the start, 14 propagated, lost frame 15 (it has the adapter's fit), the restart and 19.
  EXPECT_NE(r.out.find("tracked 36 of 40"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lost 5, redetected 1"), std::string::npos) << r.out;
  const FrameTable t = read_frame_table(dir + "/fits.csv");
  ASSERT_EQ(t.rows.size(), 40u);
  EXPECT_EQ(t.rows[0].source, RecordSource::dlib68);
  for (int f = 1; f < 15; ++f) EXPECT_EQ(t.rows[f].status, FrameStatus::propagated) << f;
  // 15: the propagation's fit on a black frame, lost (no texture); 16–19: no face found,
  // lost with no fit at all; 20: the restart; then propagated to the end.
  EXPECT_EQ(t.rows[15].status, FrameStatus::lost);
  for (int f = 16; f < 20; ++f) {
    EXPECT_EQ(t.rows[f].status, FrameStatus::lost) << f;
    EXPECT_EQ(t.rows[f].b.size(), 0) << f;
  }
  EXPECT_EQ(t.rows[20].status, FrameStatus::redetected);
  EXPECT_EQ(t.rows[20].source, RecordSource::dlib68);
  for (int f = 21; f < 40; ++f) EXPECT_EQ(t.rows[f].status, FrameStatus::propagated) << f;
  // The restart is on the face: close to the fit before the span (the head barely moves).
  EXPECT_LT((t.vertices[20] - t.vertices[14]).colwise().norm().mean(), 8.0);
  // The review check ran on frames 0 and 25 (every 25) and found the fit on the face.
  EXPECT_LT(t.rows[25].review, 0.08);
  EXPECT_TRUE(std::isnan(t.rows[24].review));
  const Project p = load_project(dir + "/p.json");
  bool redetected_in_project = false;
  for (const auto& pf : p.frames) redetected_in_project |= pf.frame == 20 && pf.status == FrameStatus::redetected;
  EXPECT_TRUE(redetected_in_project);
}

TEST(TrackRecovery, StopOnLostKeepsTheOldBehaviour) {
  const std::string dir = test::temp_dir("track_stop_on_lost");
  const std::string frames = test::folder_with_black_span(dir);
  auto r = test::run_candide("track " + frames + " --detect --stop-on-lost --frames 0:25 -o " + dir + "/fits.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frame 15 is lost"), std::string::npos) << r.out;
  const FrameTable t = read_frame_table(dir + "/fits.csv");
  EXPECT_EQ(t.rows[15].status, FrameStatus::lost);
  for (int f = 16; f < 25; ++f) EXPECT_EQ(t.rows[f].status, FrameStatus::none) << f;
}

TEST(TrackRecovery, NoFaceAtTheStartIsOneSentence) {
  const std::string dir = test::temp_dir("track_no_face");
  cv::imwrite(dir + "/black.png", cv::Mat(288, 360, CV_8UC3, cv::Scalar::all(0)));
  auto r = test::run_candide("fit " + dir + "/black.png --detect -o " + dir + "/fit.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("No face was found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("HOG face detector found no face"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/fit.json"));
}

TEST(TrackRecovery, MissingLandmarkModelFallsBackToHaarAndSaysSo) {
  const std::string dir = test::temp_dir("track_no_predictor");
  const std::string missing = dir + "/missing.dat";
  ::setenv("CANDIDE_SHAPE_PREDICTOR", missing.c_str(), 1);  // inherited by the candide run
  auto r = test::run_candide("track '" + media("franck.mp4") + "' --detect --frames 0:3 -o " + dir + "/fits.csv");
  ::unsetenv("CANDIDE_SHAPE_PREDICTOR");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("libdlib-data"), std::string::npos) << r.err;
  EXPECT_EQ(read_frame_table(dir + "/fits.csv").rows[0].source, RecordSource::haar);
}
