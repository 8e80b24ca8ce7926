// σ for a video from the landmarks of its first frames (track/video_shape_start.h): which
// frames are sampled, and the two commands that take it (`track --detect --shape-frames K`,
// `eval --start detect --shape-frames K`), run for real on real frames. Whether it makes a
// better start than frame 0 alone is measured, not asserted (tests/bench/RESULTS.md, "Every start path
// on the sequences made again").
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "candide/adapt/landmark_detector.h"
#include "candide/eval/ground_truth_sequence.h"
#include "candide/model/ibug68_mapping.h"
#include "candide/geometry/fit.h"
#include "candide/io/project_file.h"
#include "candide/track/frame_source.h"
#include "candide/track/video_shape_start.h"
#include "test_support.h"

namespace candide {
namespace {

// The 68 iBUG points of the 113 vertices that pose and AUs `b` give under σ `sigma`.
Eigen::Matrix2Xd ibug_points(const ShapeBasis& basis, const Eigen::VectorXd& b, const Eigen::VectorXd& sigma) {
  ShapeBasis person = basis;
  person.set_shape_parameters(sigma);
  return project_parameters(b, person) * ibug68_blend_matrix(basis.vertex_count()).transpose();
}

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

// On a rendered person of known σ: the start frame's points are the ones the caller gives
// (not detected again), and the other frames' detected points are fitted with them. The
// wrong start is frame 0's pose and AUs drawn with −σ, another person's proportions; the
// video's own σ is the one its frames give from frame 0's detected points, as `track` runs it
// (how near the truth that comes is measured, not asserted: tests/bench/RESULTS.md, "The landmark
// start's error budget" and "σ from many views").
TEST(ShapeFromFirstFrames, TheGivenStartPointsAndTheOtherFramesAreFitted) {
  const std::string dir = test::temp_dir("shape_first_frames_truth");
  constexpr int kFrames = 6;
  ASSERT_NO_FATAL_FAILURE(test::make_random_shape_sequence(dir, kFrames, 5));
  const Model& model = test::real_model();
  const GroundTruthSequence seq = read_ground_truth_sequence(dir + "/seq", model);
  const ShapeBasis basis(model, seq.truth.au_codes);
  auto source = open_frame_source(seq.frames_dir);
  cv::Mat frame0;
  ASSERT_TRUE(source->read(0, frame0));
  const auto detected = shared_landmark_detector().detect(frame0);
  ASSERT_TRUE(detected);
  const Eigen::VectorXd& b0 = seq.truth.rows[0].b;
  const Eigen::Matrix2Xd right = ibug_points(basis, b0, seq.sigma), wrong = ibug_points(basis, b0, -seq.sigma);
  std::vector<int> all(kFrames);
  for (int f = 0; f < kFrames; ++f) all[f] = f;
  const Eigen::VectorXd one_right = shape_from_first_frames(basis, *source, {0}, right).sigma;
  const Eigen::VectorXd one_wrong = shape_from_first_frames(basis, *source, {0}, wrong).sigma;
  const VideoShape all_wrong = shape_from_first_frames(basis, *source, all, wrong);
  const Eigen::VectorXd video = shape_from_first_frames(basis, *source, all, detected->points).sigma;
  std::printf("|σ − truth|: mean shape %.3f, from frame 0's true points %.3f, from its wrong points %.3f, "
              "the video's %.3f; |σ − the video's σ|: from the wrong points %.3f, from those and %d detected frames %.3f\n",
              seq.sigma.norm(), (one_right - seq.sigma).norm(), (one_wrong - seq.sigma).norm(), (video - seq.sigma).norm(),
              (one_wrong - video).norm(), kFrames - 1, (all_wrong.sigma - video).norm());
  EXPECT_LT((one_right - seq.sigma).norm(), seq.sigma.norm());                   // exact points measure a shape
  EXPECT_LT((one_right - seq.sigma).norm(), (one_wrong - seq.sigma).norm());    // the given points are fitted
  EXPECT_EQ(all_wrong.frames, all);                                             // a face in every other frame
  EXPECT_LT((all_wrong.sigma - video).norm(), (one_wrong - video).norm() / 2);  // and their points fitted too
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
