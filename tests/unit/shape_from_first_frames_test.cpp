// σ for a video from the landmarks of its first frames (track/video_shape_start.h): which
// frames are sampled, and the two commands that take it (`track --detect --shape-frames K`,
// `eval --start detect --shape-frames K`), run for real on real frames. Whether it makes a
// better start than frame 0 alone is measured, not asserted (README, "Every start path
// measured").
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "candide/io/project_file.h"
#include "candide/track/video_shape_start.h"
#include "test_support.h"

namespace candide {
namespace {

TEST(ShapeSampleFrames, SpreadOverTheFirstSecondsInsideTheMedia) {
  EXPECT_EQ(shape_sample_frames(0, 10, 2.0, 25, 4800, false), (std::vector<int>{0, 6, 11, 17, 22, 28, 33, 39, 44, 50}));
  // A media shorter than the span: every frame once, none past the end.
  EXPECT_EQ(shape_sample_frames(0, 10, 2.0, 25, 5, false), (std::vector<int>{0, 1, 2, 3, 4}));
  // Backward: the frames before the start.
  EXPECT_EQ(shape_sample_frames(100, 3, 2.0, 25, 4800, true), (std::vector<int>{100, 75, 50}));
  // One frame: the start alone; an unknown fps counts as 25.
  EXPECT_EQ(shape_sample_frames(7, 1, 2.0, 0, 4800, false), (std::vector<int>{7}));
  EXPECT_EQ(shape_sample_frames(0, 2, 2.0, 0, 4800, false), (std::vector<int>{0, 50}));
  EXPECT_TRUE(shape_sample_frames(10, 3, 2.0, 25, 5, false).empty());
}

TEST(ShapeFromFirstFrames, TrackDetectFitsSigmaToSeveralFramesWhenAsked) {
  const std::string dir = test::temp_dir("shape_first_frames_track");
  const std::string video = std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4";
  auto r = test::run_candide("track " + video + " --detect --frames 0:3 --project " + dir + "/one.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_candide("track " + video + " --detect --frames 0:3 --shape-frames 10 --project " + dir + "/ten.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project one = load_project(dir + "/one.json"), ten = load_project(dir + "/ten.json");
  ASSERT_FALSE(ten.frames.empty());
  EXPECT_EQ(ten.frames.front().source, RecordSource::dlib68);
  EXPECT_FALSE(ten.sigma.empty());
  // Ten frames' points give another σ than frame 0's alone (the head moves over 2 s).
  EXPECT_NE(one.sigma, ten.sigma);
  r = test::run_candide("track " + video + " --detect --frames 0:3 --shape-frames 0 -o " + dir + "/bad.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--shape-frames"), std::string::npos) << r.err;
}

TEST(ShapeFromFirstFrames, EvalStatesWhichDetectorRanAndOverHowManyFrames) {
  const std::string dir = test::temp_dir("shape_first_frames_eval");
  ASSERT_NO_FATAL_FAILURE(test::make_random_shape_sequence(dir, 6, 4));
  auto r = test::run_candide("eval " + dir + "/seq --methods exhaustive --train-frames 3 --start detect --shape-frames 3 "
                        "--gnuplot /nonexistent -o " + dir + "/detect");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json d = nlohmann::json::parse(test::read_text(dir + "/detect/summary.json"));
  EXPECT_EQ(d["start"], "detect");
  const std::string statement = d["start_statement"];
  EXPECT_NE(statement.find("(dlib68)"), std::string::npos) << statement;
  EXPECT_NE(statement.find("landmarks of 3 frames"), std::string::npos) << statement;
  r = test::run_candide("eval " + dir + "/seq --methods exhaustive --train-frames 3 --start haar --gnuplot /nonexistent -o " +
                        dir + "/haar");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json h = nlohmann::json::parse(test::read_text(dir + "/haar/summary.json"));
  EXPECT_EQ(h["start"], "haar");
  const std::string haar_statement = h["start_statement"];
  EXPECT_NE(haar_statement.find("Haar face box"), std::string::npos) << haar_statement;
}

}  // namespace
}  // namespace candide
