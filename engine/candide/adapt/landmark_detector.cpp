#include "candide/adapt/landmark_detector.h"

#include <algorithm>
#include <cstdlib>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/image_processing/shape_predictor.h>
#include <dlib/opencv/cv_image.h>
#include <filesystem>
#include <mutex>
#include <opencv2/imgproc.hpp>

#include "candide/util/input_error.h"

namespace candide {

namespace {

cv::Mat grey_of(const cv::Mat& frame) {
  cv::Mat grey;
  if (frame.channels() == 3)
    cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  else if (frame.channels() == 4)
    cv::cvtColor(frame, grey, cv::COLOR_BGRA2GRAY);
  else
    grey = frame;
  if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U);
  // cv_image reads rows by step, but dlib's pyramid wants a continuous buffer it owns.
  return grey.isContinuous() ? grey : grey.clone();
}

std::string install_hint() {
  return "install the Debian package libdlib-data (apt-get install libdlib-data) or point CANDIDE_SHAPE_PREDICTOR at "
         "shape_predictor_68_face_landmarks.dat";
}

}  // namespace

struct LandmarkDetector::Impl {
  dlib::frontal_face_detector hog = dlib::get_frontal_face_detector();
  dlib::shape_predictor predictor;
  // The HOG detector keeps scratch images inside itself; the predictor is read-only.
  std::mutex hog_mutex;
};

std::string shape_predictor_path() {
  const char* env = std::getenv("CANDIDE_SHAPE_PREDICTOR");
  return env && *env ? std::string(env) : std::string(kShapePredictorFile);
}

bool shape_predictor_available() {
  std::error_code ec;
  return std::filesystem::is_regular_file(shape_predictor_path(), ec);
}

LandmarkDetector::LandmarkDetector(const std::string& file) : impl_(std::make_shared<Impl>()) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError("The landmark detector's model '" + file + "' is missing; " + install_hint() + ".");
  try {
    dlib::deserialize(file) >> impl_->predictor;
  } catch (const std::exception&) {  // dlib::serialization_error on a damaged or foreign file
    throw InputError("The landmark detector's model '" + file + "' cannot be read; " + install_hint() + ".");
  }
  if (impl_->predictor.num_parts() != 68)
    throw InputError("The landmark detector's model '" + file + "' has " + std::to_string(impl_->predictor.num_parts()) +
                     " points, not the 68 iBUG points; " + install_hint() + ".");
}

Eigen::Matrix2Xd LandmarkDetector::landmarks_in(const cv::Mat& frame, const cv::Rect& box) const {
  const cv::Mat grey = grey_of(frame);
  dlib::cv_image<unsigned char> img(grey);
  const dlib::rectangle r(box.x, box.y, box.x + box.width - 1, box.y + box.height - 1);
  const dlib::full_object_detection shape = impl_->predictor(img, r);
  Eigen::Matrix2Xd points(2, 68);
  for (int k = 0; k < 68; ++k) {
    points(0, k) = shape.part(k).x();
    points(1, k) = shape.part(k).y();
  }
  return points;
}

std::optional<LandmarkDetection> LandmarkDetector::detect(const cv::Mat& frame, std::string* why) const {
  if (frame.empty()) {
    if (why) *why = "the frame is empty";
    return std::nullopt;
  }
  const cv::Mat grey = grey_of(frame);
  // HOG detection costs about the frame's area (10–35 ms on full frames here, 8 ms at
  // 400×300), and its 80×80 window still finds a face a fifth of the frame wide at that size,
  // which is the smallest face a person fits by hand. The shape predictor then runs on the
  // full-resolution frame in the scaled-back box, so the points lose nothing.
  const double scale = std::min(1.0, double(kDetectionSide) / std::max(grey.cols, grey.rows));
  cv::Mat small;
  if (scale < 1.0)
    cv::resize(grey, small, cv::Size(), scale, scale, cv::INTER_AREA);
  else
    small = grey;
  std::vector<dlib::rectangle> faces;
  {
    dlib::cv_image<unsigned char> img(small);
    std::lock_guard<std::mutex> lock(impl_->hog_mutex);
    faces = impl_->hog(img);
  }
  if (faces.empty()) {
    if (why) *why = "the HOG face detector found no face";
    return std::nullopt;
  }
  const auto& best = *std::max_element(faces.begin(), faces.end(),
                                       [](const dlib::rectangle& a, const dlib::rectangle& b) { return a.area() < b.area(); });
  LandmarkDetection d;
  d.box = cv::Rect(int(std::lround(best.left() / scale)), int(std::lround(best.top() / scale)),
                   int(std::lround(best.width() / scale)), int(std::lround(best.height() / scale)));
  d.points = landmarks_in(grey, d.box);
  return d;
}

const LandmarkDetector& shared_landmark_detector() {
  static const LandmarkDetector detector(shape_predictor_path());
  return detector;
}

double outer_eye_corner_distance(const Eigen::Matrix2Xd& p) { return (p.col(36) - p.col(45)).norm(); }

}  // namespace candide
