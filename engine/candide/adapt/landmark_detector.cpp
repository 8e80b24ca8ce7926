#include "candide/adapt/landmark_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv/cv_image.h>
#include <filesystem>
#include <future>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "candide/adapt/hog_face_detector_data.h"
#include "candide/adapt/landmark_cascade_cache.h"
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
  explicit Impl(LandmarkCascade c) : predictor(std::move(c)) {}
  LandmarkCascade predictor;  // read-only once read
  // The HOG detector, read on the first detection (the review check and the fits in a given
  // box never need it) from the copy the build decompressed. It keeps scratch images inside
  // itself, hence the mutex.
  std::once_flag hog_read;
  dlib::frontal_face_detector hog;
  std::mutex hog_mutex;

  dlib::frontal_face_detector& face_detector() {
    std::call_once(hog_read, [this] {
      std::istringstream in(std::string(reinterpret_cast<const char*>(kHogFaceDetector), kHogFaceDetectorSize));
      dlib::deserialize(hog, in);
    });
    return hog;
  }
};

std::string shape_predictor_path() {
  const char* env = std::getenv("CANDIDE_SHAPE_PREDICTOR");
  return env && *env ? std::string(env) : std::string(kShapePredictorFile);
}

bool shape_predictor_available() {
  std::error_code ec;
  return std::filesystem::is_regular_file(shape_predictor_path(), ec);
}

LandmarkDetector::LandmarkDetector(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError("The landmark detector's model '" + file + "' is missing; " + install_hint() + ".");
  std::string why;
  std::optional<LandmarkCascade> cascade = cached_landmark_cascade(file, &why);
  if (!cascade)
    throw InputError("The landmark detector's model '" + file + "' cannot be read (" + why + "); " + install_hint() + ".");
  if (cascade->parts() != 68)
    throw InputError("The landmark detector's model '" + file + "' has " + std::to_string(cascade->parts()) +
                     " points, not the 68 iBUG points; " + install_hint() + ".");
  impl_ = std::make_shared<Impl>(std::move(*cascade));
}

Eigen::Matrix2Xd LandmarkDetector::landmarks_in(const cv::Mat& frame, const cv::Rect& box) const {
  return impl_->predictor.predict(grey_of(frame), box);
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
    faces = impl_->face_detector()(img);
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

namespace {

// The shared detector, read by the first call on the caller's thread; its failure is kept
// and thrown again by every later call.
std::shared_future<std::shared_ptr<const LandmarkDetector>> shared_detector() {
  static std::mutex mutex;
  static std::shared_future<std::shared_ptr<const LandmarkDetector>> detector;
  std::lock_guard<std::mutex> lock(mutex);
  if (!detector.valid())
    detector = std::async(std::launch::deferred, [] { return std::make_shared<const LandmarkDetector>(shape_predictor_path()); })
                   .share();
  return detector;
}

}  // namespace

const LandmarkDetector& shared_landmark_detector() { return *shared_detector().get(); }

cv::Rect face_box_around(const Eigen::Matrix2Xd& ibug68) {
  const Eigen::Matrix2Xd inner = ibug68.rightCols(68 - 17);  // without the jaw line, 0–16
  const Eigen::Vector2d centre = inner.rowwise().mean();
  const double spread = std::sqrt((inner.colwise() - centre).colwise().squaredNorm().mean());
  const double side = kBoxPerSpread * spread, x = centre.x(), y = centre.y() + kBoxCentreDown * spread;
  return cv::Rect(int(std::lround(x - 0.5 * (side - 1))), int(std::lround(y - 0.5 * (side - 1))), int(std::lround(side)),
                  int(std::lround(side)));
}

double outer_eye_corner_distance(const Eigen::Matrix2Xd& p) { return (p.col(36) - p.col(45)).norm(); }

}  // namespace candide
