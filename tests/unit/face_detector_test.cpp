// The Haar face detector and its calibration to the Candide mesh, on the sample media.
#include <gtest/gtest.h>

#include <filesystem>
#include <future>
#include <opencv2/imgcodecs.hpp>

#include "candide/adapt/face_detector.h"
#include "candide/geometry/projection.h"
#include "test_support.h"
#include "candide/track/frame_source.h"
#include "candide/util/input_error.h"

using namespace candide;

namespace {

std::string media(const std::string& name) { return std::string(CANDIDE_ASSETS_DIR) + "/media/" + name; }

cv::Mat franck_frame0() {
  cv::Mat f;
  open_frame_source(media("franck.mp4"))->read(0, f);
  return f;
}

Eigen::Vector2d midpoint(const Eigen::Matrix2Xd& p, int a, int b) { return 0.5 * (p.col(a) + p.col(b)); }

}  // namespace

TEST(FaceDetector, FindsTheFaceOnFranckFrame0) {
  const cv::Mat frame = franck_frame0();
  ASSERT_FALSE(frame.empty());
  auto face = detect_face(frame);
  ASSERT_TRUE(face.has_value());
  // The face fills the middle of the 360×288 frame: about 165 px wide, centred near (198, 140).
  EXPECT_GT(face->width, 120);
  EXPECT_LT(face->width, 220);
  EXPECT_NEAR(face->x + 0.5 * face->width, 198, 25);
  EXPECT_NEAR(face->y + 0.5 * face->height, 140, 30);
  EXPECT_TRUE((cv::Rect(0, 0, frame.cols, frame.rows) & *face) == *face);
}

// The calibration: the mean mesh's eyes, mouth and chin land where they are in frame 0
// (positions read off the image by eye; tolerances about 5% of the face width).
TEST(FaceDetector, CalibratedMeshLandsOnTheFace) {
  const Model& model = test::real_model();
  auto face = detect_face(franck_frame0());
  ASSERT_TRUE(face.has_value());
  const Fit fit = initial_fit_from_detection(model, *face);
  EXPECT_EQ(fit.pose.rx, 0);
  EXPECT_TRUE(fit.au.empty());
  const Eigen::Matrix2Xd p = project(fit.pose, model.mean);
  // Vertices 21/22 and 54/55 bracket the eyes (model +x is the face's left, image right).
  const Eigen::Vector2d left_eye = midpoint(p, 21, 22), right_eye = midpoint(p, 54, 55);
  EXPECT_NEAR(left_eye.x(), 234, 8);
  EXPECT_NEAR(left_eye.y(), 121, 8);
  EXPECT_NEAR(right_eye.x(), 161, 8);
  EXPECT_NEAR(right_eye.y(), 121, 8);
  const Eigen::Vector2d mouth = midpoint(p, 7, 8), chin = p.col(10);
  EXPECT_NEAR(mouth.x(), 198, 8);
  EXPECT_NEAR(mouth.y(), 190, 9);
  EXPECT_NEAR(chin.y(), 236, 10);
  // The uncalibrated box fit (mesh width = box width, centred) puts the chin far too low.
  const Fit raw = fit_from_box(model, face->x, face->y, face->width, face->height);
  EXPECT_GT(project(raw.pose, model.mean)(1, 10) - 236, 20);
}

TEST(FaceDetector, FindsAFaceInEveryStill) {
  int stills = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(CANDIDE_ASSETS_DIR) + "/media")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("franck_", 0) != 0 || entry.path().extension() != ".jpg") continue;
    SCOPED_TRACE(name);
    ++stills;
    const cv::Mat image = cv::imread(entry.path().string());
    ASSERT_FALSE(image.empty());
    auto face = detect_face(image);
    ASSERT_TRUE(face.has_value());
    // 720×576 stills: the head is about 330 px wide, in the middle.
    EXPECT_GT(face->width, 250);
    EXPECT_LT(face->width, 450);
    EXPECT_NEAR(face->x + 0.5 * face->width, 360, 120);
  }
  EXPECT_GE(stills, 10);
}

TEST(FaceDetector, NoFaceInAnEmptyOrFlatImage) {
  EXPECT_FALSE(detect_face(cv::Mat()).has_value());
  EXPECT_FALSE(detect_face(cv::Mat(240, 320, CV_8UC3, cv::Scalar(200, 120, 40))).has_value());
  cv::Mat noise(240, 320, CV_8UC1);
  cv::randu(noise, 0, 256);
  EXPECT_FALSE(detect_face(noise).has_value());
}

TEST(FaceDetector, ConcurrentCallsAgree) {
  const cv::Mat frame = franck_frame0();
  const auto expected = detect_face(frame);
  ASSERT_TRUE(expected.has_value());
  auto job = [&] { return detect_face(frame); };
  auto a = std::async(std::launch::async, job), b = std::async(std::launch::async, job);
  EXPECT_EQ(a.get(), expected);
  EXPECT_EQ(b.get(), expected);
}

TEST(FaceDetector, MissingCascadeNamesThePackage) {
  try {
    FaceDetector detector({"/nonexistent/haarcascade_frontalface_default.xml"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("opencv-data"), std::string::npos) << msg;
    EXPECT_NE(msg.find("/nonexistent/haarcascade_frontalface_default.xml"), std::string::npos) << msg;
  }
  const std::string bad = test::temp_dir("face_detector_bad") + "/cascade.xml";
  test::write_text(bad, "<opencv_storage></opencv_storage>\n");
  EXPECT_THROW(FaceDetector({bad}), InputError);
}
