#pragma once
// The automatic start of a frame: which face detector runs (dlib's 68 landmarks, or the Haar
// box of face_detector.h), and the fit it gives. The landmark path fits pose and AUs (and σ,
// asked to) to the 68 points; the Haar path places the upright mean shape in the box. When
// the landmark model file is missing, Haar runs and a notice says which file to install.
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "candide/core/frame_record.h"
#include "candide/geometry/fit.h"
#include "candide/model/shape_basis.h"

namespace candide {

enum class DetectorChoice { automatic, landmarks, haar };
// "landmarks" | "haar" (and "auto"); throws InputError naming --detector for anything else.
DetectorChoice detector_choice_from_string(const std::string& s);

struct DetectedFit {
  Fit fit;
  RecordSource source = RecordSource::none;  // dlib68 or haar: the detector that ran
  Eigen::Matrix2Xd ibug68;       // the detector's 68 points (landmark path), else empty
  cv::Rect box;
};

// Which detector a choice runs here: landmarks for automatic/landmarks when the model file is
// present, else haar, with `notice` (when given) set to the sentence naming the missing file.
DetectorChoice resolve_detector(DetectorChoice choice, std::string* notice = nullptr);

// The start fit of a BGR or grey frame, or nothing with `why` saying why (no face found).
// `solve_shape`: the landmark path also fits σ. `choice` must be resolved (landmarks | haar).
std::optional<DetectedFit> detect_fit(const ShapeBasis& basis, const cv::Mat& frame, DetectorChoice choice,
                                      bool solve_shape, std::string* why = nullptr);

}  // namespace candide
