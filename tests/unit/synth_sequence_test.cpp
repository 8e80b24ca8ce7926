// `candide synth` and the sequence writer behind it, on a real photo (a franck still): the
// folder's layout, the truth table reading back and matching its own parameters, frames
// textured where the truth puts the face, and bad input answered with one sentence.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/io/fit_json.h"
#include "candide/io/frame_table.h"
#include "candide/synth/synthetic_sequence.h"
#include "candide/texture/gray_image.h"
#include "test_support.h"
#include "candide/texture/normalized_image.h"
#include "candide/track/frame_source.h"

using namespace candide;

namespace {

std::string still() { return std::string(CANDIDE_ASSETS_DIR) + "/media/franck_02045.jpg"; }

// The fit `candide fit franck_02045.jpg --detect --detector haar` writes: the Haar box's frontal mean shape.
Fit still_fit() {
  Fit f;
  f.pose = Pose{0, 0, 0, 423, 297.871082, 236.852459};
  return f;
}

std::string write_still_fit(const std::string& dir) {
  const std::string path = dir + "/fit.json";
  write_fit_file(path, still_fit());
  return path;
}


}  // namespace

TEST(SynthSequence, TruthReadsBackAndItsVerticesAreItsParametersProjected) {
  const std::string dir = test::temp_dir("synth_truth");
  const Model& model = test::real_model();
  ShapeBasis basis(model, default_animation_units());
  const cv::Mat photo = cv::imread(still(), cv::IMREAD_COLOR);
  ASSERT_FALSE(photo.empty());
  const Eigen::VectorXd start = fit_to_parameters(still_fit(), basis);
  CpuFaceRenderer renderer(model, photo, project_parameters(start, basis));
  SynthSettings s;
  s.image = still();
  s.fit = "fit.json";
  s.frames = 12;
  s.seed = 5;
  // An earlier, longer run's frames must not survive into this one.
  std::filesystem::create_directories(dir + "/frames");
  test::write_text(dir + "/frames/000040.png", "stale");
  write_synthetic_sequence(dir, s, basis, start, blurred_background(photo), renderer, nlohmann::json::object());

  const FrameTable t = read_frame_table(dir + "/truth.csv");
  EXPECT_EQ(t.au_codes, basis.unit_codes());
  ASSERT_EQ(t.rows.size(), 12u);
  const auto expected =
      make_trajectory(MotionKind::smooth, start, motion_ranges(MotionKind::smooth, start, basis, photo.size()), 12, 5);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const FrameRecord& row = t.rows[i];
    SCOPED_TRACE("frame " + std::to_string(row.frame));
    EXPECT_EQ(row.status, FrameStatus::key);
    EXPECT_EQ(row.source, RecordSource::synth);
    ASSERT_EQ(row.b.size(), kPoseParams + basis.free_count());
    for (int j = 0; j < row.b.size(); ++j) EXPECT_EQ(row.b[j], test::printed(expected[row.frame][j]));
    // The vertices written are the parameters projected (to the file's 9 digits).
    const Eigen::Matrix2Xd p = project_parameters(row.b, basis);
    ASSERT_EQ(t.vertices[i].cols(), model.vertex_count());
    EXPECT_LT((t.vertices[i] - p).cwiseAbs().maxCoeff(), 1e-4);
  }
  EXPECT_GT((t.vertices[11] - t.vertices[0]).cwiseAbs().maxCoeff(), 5.0);  // the face moved

  // The frames folder reads as media, frame i being file i, at the photo's size.
  EXPECT_FALSE(std::filesystem::exists(dir + "/frames/000040.png"));
  auto media = open_frame_source(dir + "/frames");
  ASSERT_EQ(media->frame_count(), 12);
  EXPECT_EQ(media->size(), photo.size());
  cv::Mat f7;
  ASSERT_TRUE(media->read(7, f7));
  EXPECT_EQ(cv::norm(f7, cv::imread(dir + "/frames/000007.png"), cv::NORM_INF), 0.0);

  nlohmann::json j;
  std::ifstream(dir + "/synth.json") >> j;
  EXPECT_EQ(j.at("frames"), 12);
  EXPECT_EQ(j.at("seed"), 5);
  EXPECT_EQ(j.at("motion"), "smooth");
  EXPECT_EQ(j.at("image_size"), nlohmann::json({720, 576}));
  EXPECT_EQ(j.at("au_codes").get<std::vector<std::string>>(), basis.unit_codes());
  EXPECT_TRUE(j.at("texture").contains("how"));
}

TEST(SynthCli, FramesAreTexturedWhereTheTruthPutsTheFace) {
  const std::string dir = test::temp_dir("synth_cli");
  const std::string fit = write_still_fit(dir);
  auto r = test::run_candide("synth --image '" + still() + "' --fit " + fit + " --frames 40 --seed 3 -o " + dir + "/seq");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote 40 frames"), std::string::npos) << r.out;
  const FrameTable t = read_frame_table(dir + "/seq/truth.csv");
  ASSERT_EQ(t.rows.size(), 40u);

  const Model& model = test::real_model();
  ShapeBasis basis(model, t.au_codes);
  const NormalizedImage ni(model);
  const cv::Mat photo = to_gray(cv::imread(still(), cv::IMREAD_COLOR));
  const Eigen::Matrix2Xd photo_points = project_parameters(fit_to_parameters(still_fit(), basis), basis);
  // The frame whose head is turned furthest from the photo's pose: the hardest for the texture.
  int far = 1;
  for (const auto& row : t.rows)
    if (row.b.head<3>().norm() > t.rows[far].b.head<3>().norm()) far = row.frame;
  ASSERT_GT(t.rows[far].b.head<3>().norm(), 15.0);
  const cv::Mat frame = to_gray(cv::imread(dir + "/seq/frames/" + synthetic_frame_name(far)));
  const Eigen::Matrix2Xd truth = t.vertices[far];
  // Warped at its truth, the frame gives back the photo's face texture...
  const double at_truth = test::shape_free_correlation(ni, frame, truth, photo, photo_points);
  EXPECT_GT(at_truth, 0.9) << "frame " << far;
  // ...and not when the fit is off by a fifth of the face's width, nor at another frame's truth.
  Eigen::Matrix2Xd shifted = truth;
  shifted.row(0).array() += 0.2 * (truth.row(0).maxCoeff() - truth.row(0).minCoeff());
  EXPECT_LT(test::shape_free_correlation(ni, frame, shifted, photo, photo_points), at_truth - 0.3);
  const int other = far > 20 ? far - 20 : far + 20;
  EXPECT_LT(test::shape_free_correlation(ni, frame, t.vertices[other], photo, photo_points), at_truth - 0.2);
}

TEST(SynthCli, NoiseBlurAndLightingChangeTheFramesNotTheTruth) {
  const std::string dir = test::temp_dir("synth_degraded");
  const std::string fit = write_still_fit(dir);
  const std::string base = "synth --image '" + still() + "' --fit " + fit + " --frames 31 --seed 4 --motion fast ";
  auto r = test::run_candide(base + "-o " + dir + "/clean");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_candide(base + "--noise 6 --blur 1.5 --lighting 0.3 -o " + dir + "/worse");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::read_text(dir + "/clean/truth.csv"), test::read_text(dir + "/worse/truth.csv"));
  const cv::Mat clean = cv::imread(dir + "/clean/frames/000030.png"), worse = cv::imread(dir + "/worse/frames/000030.png");
  // Frame 30 is a quarter lighting period in: gain 1.3, so the degraded frame is brighter.
  EXPECT_GT(cv::mean(worse)[0], cv::mean(clean)[0] * 1.1);
  nlohmann::json j;
  std::ifstream(dir + "/worse/synth.json") >> j;
  EXPECT_EQ(j.at("noise"), 6.0);
  EXPECT_EQ(j.at("blur"), 1.5);
  EXPECT_EQ(j.at("lighting"), 0.3);
  EXPECT_EQ(j.at("motion"), "fast");
}

TEST(SynthDegradation, EachEffectDoesWhatItSays) {
  const cv::Mat photo = cv::imread(still(), cv::IMREAD_COLOR);
  ASSERT_FALSE(photo.empty());
  auto degraded = [&](const Degradation& d, int frame, uint64_t seed) {
    cv::Mat m = photo.clone();
    degrade_frame(d, frame, seed, m);
    return m;
  };
  Degradation light;
  light.lighting_amplitude = 0.3;
  EXPECT_EQ(cv::norm(degraded(light, 0, 1), photo, cv::NORM_INF), 0.0);  // gain 1 at frame 0
  cv::Mat brighter;
  photo.convertTo(brighter, CV_8U, 1.3);  // frame 30 of a 120-frame period: gain 1.3
  EXPECT_LE(cv::norm(degraded(light, 30, 1), brighter, cv::NORM_INF), 1.0);

  Degradation blur;
  blur.blur_sigma = 2;
  auto detail = [](const cv::Mat& bgr) {
    cv::Mat lap;
    cv::Laplacian(to_gray(bgr), lap, CV_32F);
    cv::Scalar mean, sd;
    cv::meanStdDev(lap, mean, sd);
    return sd[0];
  };
  EXPECT_LT(detail(degraded(blur, 5, 1)), 0.5 * detail(photo));

  Degradation noise;
  noise.noise_sigma = 5;
  const cv::Mat n1 = degraded(noise, 5, 1);
  cv::Mat diff;
  cv::subtract(n1, photo, diff, cv::noArray(), CV_32F);
  cv::Scalar mean, sd;
  cv::meanStdDev(diff.reshape(1), mean, sd);
  EXPECT_NEAR(sd[0], 5.0, 0.5);  // a little under 5 where pixels clip at 0 or 255
  EXPECT_NEAR(mean[0], 0.0, 0.2);
  EXPECT_EQ(cv::norm(n1, degraded(noise, 5, 1), cv::NORM_INF), 0.0);  // (seed, frame) fixes it
  EXPECT_GT(cv::norm(n1, degraded(noise, 6, 1), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(n1, degraded(noise, 5, 2), cv::NORM_INF), 0.0);
}

TEST(SynthCli, SameSeedSameFramesOtherSeedOtherTruth) {
  const std::string dir = test::temp_dir("synth_seed");
  const std::string fit = write_still_fit(dir);
  const std::string base = "synth --image '" + still() + "' --fit " + fit + " --frames 8 --noise 3 ";
  ASSERT_EQ(test::run_candide(base + "--seed 9 -o " + dir + "/a").exit_code, 0);
  ASSERT_EQ(test::run_candide(base + "--seed 9 -o " + dir + "/b").exit_code, 0);
  ASSERT_EQ(test::run_candide(base + "--seed 10 -o " + dir + "/c").exit_code, 0);
  EXPECT_EQ(test::read_text(dir + "/a/truth.csv"), test::read_text(dir + "/b/truth.csv"));
  EXPECT_EQ(test::read_text(dir + "/a/frames/000007.png"), test::read_text(dir + "/b/frames/000007.png"));
  EXPECT_NE(test::read_text(dir + "/a/truth.csv"), test::read_text(dir + "/c/truth.csv"));
}

TEST(SynthCli, BadInputIsOneSentenceAndExitOne) {
  const std::string dir = test::temp_dir("synth_bad");
  const std::string fit = write_still_fit(dir);
  test::write_text(dir + "/broken.json", "{\"rotation_deg\": [0, 0");
  test::write_text(dir + "/not_image.png", "no pixels here");
  const std::string img = "--image '" + still() + "' ";
  struct Case { std::string args, expect; };
  const Case cases[] = {
      {"synth --image /no/such/face.jpg --fit " + fit + " -o " + dir + "/o", "/no/such/face.jpg"},
      {"synth --image " + dir + "/not_image.png --fit " + fit + " -o " + dir + "/o", "not_image.png"},
      {"synth " + img + "--fit " + dir + "/broken.json -o " + dir + "/o", "broken.json"},
      {"synth " + img + "--fit /no/fit.json -o " + dir + "/o", "/no/fit.json"},
      {"synth " + img + "--fit " + fit + " --frames 0 -o " + dir + "/o", "--frames 0"},
      {"synth " + img + "--fit " + fit + " --motion wobbly -o " + dir + "/o", "wobbly"},
      {"synth " + img + "--fit " + fit + " --background /no/bg.png -o " + dir + "/o", "/no/bg.png"},
      {"synth " + img + "--fit " + fit + " --noise -2 -o " + dir + "/o", "--noise"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    auto r = test::run_candide(c.args);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_EQ(r.err[r.err.size() - 2], '.') << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/o/synth.json"));
}
