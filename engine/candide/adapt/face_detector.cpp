#include "candide/adapt/face_detector.h"

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "candide/util/input_error.h"

namespace candide {

struct FaceDetector::Cascades {
  std::vector<cv::CascadeClassifier> classifiers;
  // detectMultiScale is not const and keeps scratch buffers inside the classifier.
  std::mutex mutex;
};

std::vector<std::string> default_cascade_files() {
  return {std::string(kCascadeDir) + "/haarcascade_frontalface_default.xml",
          std::string(kCascadeDir) + "/haarcascade_frontalface_alt2.xml"};
}

FaceDetector::FaceDetector(const std::vector<std::string>& cascade_files) : cascades_(std::make_shared<Cascades>()) {
  for (const auto& file : cascade_files) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
      throw InputError("The face detector's cascade '" + file +
                       "' is missing; install the Debian package opencv-data (apt-get install opencv-data).");
    cv::CascadeClassifier c;
    bool loaded = false;
    try {
      loaded = c.load(file) && !c.empty();
    } catch (const cv::Exception&) {  // a damaged XML file throws from OpenCV's parser
    }
    if (!loaded)
      throw InputError("The face detector's cascade '" + file +
                       "' cannot be read; reinstall the Debian package opencv-data.");
    cascades_->classifiers.push_back(std::move(c));
  }
  if (cascades_->classifiers.empty()) throw InputError("The face detector was given no cascade files.");
}

std::optional<cv::Rect> FaceDetector::detect(const cv::Mat& image) const {
  if (image.empty()) return std::nullopt;
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  else
    grey = image;
  if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U);
  // Equalising makes the cascades' fixed thresholds work in dim or flat lighting.
  cv::equalizeHist(grey, grey);
  // Faces smaller than an eighth of the image are not what a person fits by hand, and
  // skipping them makes detection several times faster.
  const int min_side = std::max(24, std::min(grey.cols, grey.rows) / 8);

  std::lock_guard<std::mutex> lock(cascades_->mutex);
  for (auto& c : cascades_->classifiers) {
    std::vector<cv::Rect> faces;
    c.detectMultiScale(grey, faces, 1.1, 4, 0, cv::Size(min_side, min_side));
    if (faces.empty()) continue;
    return *std::max_element(faces.begin(), faces.end(),
                             [](const cv::Rect& a, const cv::Rect& b) { return a.area() < b.area(); });
  }
  return std::nullopt;
}

std::optional<cv::Rect> detect_face(const cv::Mat& bgr) {
  // Function-local static: loaded once, and its initialisation is thread-safe.
  static const FaceDetector detector(default_cascade_files());
  return detector.detect(bgr);
}

Fit initial_fit_from_detection(const Model& model, const cv::Rect& face) {
  const double w = kDetectionWidthFactor * face.width;
  const double cx = face.x + 0.5 * face.width;
  const double cy = face.y + kDetectionCentreY * face.height;
  // fit_from_box maps the mesh's x extent to the box width and its vertical centre to the
  // box centre; its height does not change the scale.
  return fit_from_box(model, cx - 0.5 * w, cy - 0.5 * face.height, w, face.height);
}

}  // namespace candide
