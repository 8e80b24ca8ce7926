#include "candide/adapt/detected_start.h"

#include "candide/adapt/face_detector.h"
#include "candide/adapt/ibug68_start.h"
#include "candide/adapt/landmark_detector.h"
#include "candide/util/input_error.h"

namespace candide {

DetectorChoice detector_choice_from_string(const std::string& s) {
  if (s == "landmarks") return DetectorChoice::landmarks;
  if (s == "haar") return DetectorChoice::haar;
  if (s == "auto") return DetectorChoice::automatic;
  throw InputError("--detector takes landmarks or haar, not '" + s + "'.");
}

DetectorChoice resolve_detector(DetectorChoice choice, std::string* notice) {
  if (choice == DetectorChoice::haar) return choice;
  if (shape_predictor_available()) return DetectorChoice::landmarks;
  if (notice)
    *notice = "The landmark detector's model '" + shape_predictor_path() +
              "' is missing (install the Debian package libdlib-data); the Haar face box is used instead.";
  return DetectorChoice::haar;
}

std::optional<DetectedFit> detect_fit(const ShapeBasis& basis, const cv::Mat& frame, DetectorChoice choice,
                                      bool solve_shape, std::string* why) {
  DetectedFit d;
  if (choice == DetectorChoice::haar) {
    const auto face = detect_face(frame);
    if (!face) {
      if (why) *why = "the Haar face detector found no face";
      return std::nullopt;
    }
    d.box = *face;
    d.source = RecordSource::haar;
    d.fit = initial_fit_from_detection(basis.model(), *face);
    for (int j = 0; j < int(basis.model().shape_units.size()); ++j)
      d.fit.su[basis.model().shape_units[j].name] = basis.shape_parameters()[j];
    return d;
  }
  const auto found = shared_landmark_detector().detect(frame, why);
  if (!found) return std::nullopt;
  d.box = found->box;
  d.ibug68 = found->points;
  d.source = RecordSource::dlib68;
  d.fit = fit_from_ibug68(basis, found->points, solve_shape);
  return d;
}

}  // namespace candide
