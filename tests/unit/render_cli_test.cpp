// `candide render` and `candide compare` as a user's CI runs them: headless (no DISPLAY),
// identical output on repeated runs, exit codes, and one-sentence errors.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/io/frame_table.h"
#include "candide/model/shape_basis.h"
#include "candide/render/image_compare.h"
#include "candide/render/reference_scene.h"
#include "test_support.h"

namespace candide {
namespace {

namespace fs = std::filesystem;
using test::run_candide;

std::string quote(const std::string& s) { return "'" + s + "'"; }

// A table of `frames` rows: the reference shape moving a little each frame, statuses cycling.
std::string write_fits(const std::string& dir, int frames, cv::Size size, int points = -1) {
  const Model& model = test::real_model();
  FrameTable table;
  table.au_codes = {"AUV11", "AUV2"};
  ShapeBasis basis(model, table.au_codes);
  const FrameStatus cycle[] = {FrameStatus::key, FrameStatus::adapted, FrameStatus::propagated, FrameStatus::lost};
  for (int f = 0; f < frames; ++f) {
    FrameRecord r;
    r.frame = f;
    r.status = cycle[f % 4];
    r.source = RecordSource::person;
    r.error = 0.5;
    Pose pose = reference_pose(size);
    pose.ry += 0.3 * f, pose.tx += 0.4 * f;
    r.b.resize(8);
    r.b << pose.rx, pose.ry, pose.rz, pose.tx, pose.ty, pose.scale, 0.2, 0.1;
    Eigen::Matrix2Xd vertices = project_parameters(r.b, basis);
    if (points > 0) vertices.conservativeResize(2, points);  // a table from another tool
    table.rows.push_back(r);
    table.vertices.push_back(vertices);
  }
  const std::string path = dir + "/fits.csv";
  write_frame_table(path, table);
  return path;
}

std::string write_frames(const std::string& dir, int frames, cv::Size size) {
  const std::string media = dir + "/frames";
  fs::create_directories(media);
  for (int f = 0; f < frames; ++f) {
    cv::Mat img = reference_background(size);
    img.col(f).setTo(cv::Scalar(255, 255, 255));  // each frame different
    char name[32];
    std::snprintf(name, sizeof name, "/img_%03d.png", f);
    cv::imwrite(media + name, img);
  }
  return media;
}

TEST(RenderCli, PngFolderWithoutDisplayIsIdenticalTwice) {
  const std::string dir = test::temp_dir("render_png");
  const cv::Size size(160, 120);
  const std::string media = write_frames(dir, 4, size), fits = write_fits(dir, 4, size);
  const std::string args = "render " + quote(media) + " --fits " + quote(fits) + " --style both --onion -o ";
  // No display at all: the child inherits this environment.
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  unsetenv("DISPLAY");
  for (const char* out : {"/a/", "/b/"}) {
    const auto r = run_candide(args + quote(dir + out) + " --frames 0:4 </dev/null");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("rendered 4 frames"), std::string::npos) << r.out;
  }
  if (display) setenv("DISPLAY", saved.c_str(), 1);
  for (int f = 0; f < 4; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d.png", f);
    const cv::Mat a = cv::imread(dir + "/a/" + name), b = cv::imread(dir + "/b/" + name);
    ASSERT_EQ(a.size(), size) << name;
    EXPECT_EQ(compare_images(a, b).max, 0) << name;
    // The overlay is there: the picture is not the plain frame.
    cv::Mat frame = reference_background(size);
    frame.col(f).setTo(cv::Scalar(255, 255, 255));
    EXPECT_GT(compare_images(a, frame).differing_pixels, 1000) << name;
  }
}

// The headless render of the README's typical run ("Commands"): `env -u DISPLAY candide render
// franck.mp4 --fits F.csv --frames 0:100 -o out.mp4` works, twice in a row with identical frames.
TEST(RenderCli, SampleVideoHundredFramesTwiceIdentical) {
  const std::string video = std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4";
  ASSERT_TRUE(fs::exists(video)) << "run `bash .ci/setup test` to fetch the sample media";
  const std::string dir = test::temp_dir("render_mp4");
  const std::string fits = write_fits(dir, 100, cv::Size(360, 288));
  std::vector<std::vector<cv::Mat>> runs(2);
  for (int run = 0; run < 2; ++run) {
    const std::string out = dir + "/out" + std::to_string(run) + ".mp4";
    const auto r = run_candide("render " + quote(video) + " --fits " + quote(fits) + " --frames 0:100 -o " + quote(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    cv::VideoCapture cap(out, cv::CAP_FFMPEG);
    ASSERT_TRUE(cap.isOpened()) << out;
    for (cv::Mat f; cap.read(f);) runs[run].push_back(f.clone());
  }
  ASSERT_EQ(runs[0].size(), 100u);
  ASSERT_EQ(runs[1].size(), 100u);
  EXPECT_EQ(runs[0][0].size(), cv::Size(360, 288));
  for (size_t i = 0; i < 100; ++i) ASSERT_EQ(compare_images(runs[0][i], runs[1][i]).max, 0) << "frame " << i;
  EXPECT_EQ(test::read_text(dir + "/out0.mp4"), test::read_text(dir + "/out1.mp4"));
}

TEST(RenderCli, RenderBadInputIsOneSentence) {
  const std::string dir = test::temp_dir("render_bad");
  const cv::Size size(80, 60);
  const std::string media = write_frames(dir, 2, size);
  const std::string fits = write_fits(dir, 2, size);
  auto expect_error = [&](const std::string& args, const std::string& words) {
    const auto r = run_candide("render " + args + " -o " + quote(dir + "/o/"));
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_NE(r.err.find(words), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  expect_error(quote(media) + " --fits " + quote(fits) + " --size 12by4", "is not a size like 640x480");
  expect_error(quote(media) + " --fits " + quote(dir + "/missing.csv"), "missing.csv");
  expect_error(quote(dir + "/no_media") + " --fits " + quote(fits), "no_media");
  const std::string short_fits = dir + "/short";
  fs::create_directories(short_fits);
  expect_error(quote(media) + " --fits " + quote(write_fits(short_fits, 2, size, 68)),
               "has 68 landmarks per frame, but the model has 113 vertices");
}

TEST(RenderCli, RenderScalesToSize) {
  const std::string dir = test::temp_dir("render_size");
  const std::string media = write_frames(dir, 1, {160, 120}), fits = write_fits(dir, 1, {160, 120});
  const auto r = run_candide("render " + quote(media) + " --fits " + quote(fits) + " --size 320x240 -o " + quote(dir + "/o/"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(cv::imread(dir + "/o/000000.png").size(), cv::Size(320, 240));
}

class CompareCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::temp_dir("compare");
    a = dir + "/a.png", b = dir + "/b.png", c = dir + "/c.png";
    cv::Mat img = reference_background({64, 48});
    cv::imwrite(a, img);
    img.at<cv::Vec3b>(10, 20)[1] += 30;
    cv::imwrite(b, img);
    cv::imwrite(c, reference_background({32, 48}));
  }
  std::string dir, a, b, c;
};

TEST_F(CompareCli, IdenticalPasses) {
  const auto r = run_candide("compare " + quote(a) + " " + quote(a));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("max 0  mean 0  psnr inf dB"), std::string::npos) << r.out;
}

TEST_F(CompareCli, DifferenceFailsPastToleranceAndWritesDiff) {
  auto r = run_candide("compare " + quote(a) + " " + quote(b) + " --diff " + quote(dir + "/d.png"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("max 30 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("differing pixels 1 of 3072"), std::string::npos) << r.out;
  const cv::Mat d = cv::imread(dir + "/d.png", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(d.at<uchar>(10, 20), 255);
  EXPECT_EQ(cv::countNonZero(d), 1);
  r = run_candide("compare " + quote(a) + " " + quote(b) + " --tolerance 30");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  r = run_candide("compare " + quote(a) + " " + quote(b) + " --tolerance 29.5");
  EXPECT_EQ(r.exit_code, 1) << r.out;
}

TEST_F(CompareCli, BadInputIsOneSentence) {
  test::write_text(dir + "/broken.png", "not a png");
  const std::pair<std::string, std::string> cases[] = {
      {quote(a) + " " + quote(dir + "/none.png"), "There is no image at"},
      {quote(dir + "/broken.png") + " " + quote(a), "is not an image OpenCV can read"},
      {quote(a) + " " + quote(c), "is 64×48 but"},
  };
  for (const auto& [args, words] : cases) {
    const auto r = run_candide("compare " + args);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace candide
