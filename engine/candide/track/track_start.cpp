#include "candide/track/track_start.h"

#include "candide/adapt/detected_start.h"
#include "candide/adapt/landmark_detector.h"
#include "candide/texture/gray_image.h"
#include "candide/track/refined_start.h"
#include "candide/track/review_check.h"

namespace candide {

const char* to_string(StartChoice c) {
  switch (c) {
    case StartChoice::given_fit: return "given fit";
    case StartChoice::landmark_files: return "landmark files";
    case StartChoice::detect_landmarks: return "landmark detector";
    case StartChoice::detect_haar: return "Haar box";
  }
  return "?";
}

NoFaceFound::NoFaceFound(int f, std::string w)
    : InputError("No face was found on frame " + std::to_string(f) + " (" + w + ")."), frame(f), why(std::move(w)) {}

namespace {

// A detection on the frame: the landmark detector's points fitted, or the Haar box, with σ
// measured from the mean shape (ShapeMode::fit) or the basis' σ kept; then, for the landmark
// detector and shape_frames > 1, σ from the points of the first frames.
void detect_start(const StartRequest& r, const cv::Mat& bgr, int frame, ShapeBasis& basis, FrameSource* source,
                  TrackStart& start) {
  const bool fit_sigma = r.shape == ShapeMode::fit;
  // A detection measures σ afresh from the frame, from the mean shape: a re-run onto a saved
  // project fits its start exactly as a fresh run does.
  if (fit_sigma) basis.set_shape_parameters(Eigen::VectorXd::Zero(basis.shape_parameters().size()));
  const DetectorChoice choice =
      r.choice == StartChoice::detect_haar ? DetectorChoice::haar : resolve_detector(DetectorChoice::landmarks, &start.notice);
  std::string why;
  const auto found = detect_fit(basis, bgr, choice, /*solve_shape=*/fit_sigma, &why);
  if (!found) throw NoFaceFound(frame, why);
  start.source = found->source;
  start.ibug68 = found->ibug68;
  start.box = found->box;
  start.shape_frames = {frame};
  basis.set_shape_parameters(shape_parameters_of(found->fit, basis.model()));
  start.b = fit_to_parameters(found->fit, basis);
  if (!fit_sigma || !source) return;
  if (auto shape = video_shape_start(basis, *source, frame, found->ibug68, r.shape_frames, r.backward)) {
    basis.set_shape_parameters(shape->sigma);
    start.b = shape->start_b;
    start.shape_frames = shape->frames;
  }
}

}  // namespace

TrackStart make_track_start(const StartRequest& r, const cv::Mat& bgr, int frame, TrackingModels& models,
                            const ModelSource& trained, FrameSource* source) {
  TrackStart start;
  ShapeBasis& basis = models.basis;
  switch (r.choice) {
    case StartChoice::given_fit:
      start.source = r.source;
      start.status = FrameStatus::key;
      basis.set_shape_parameters(shape_parameters_of(r.fit, basis.model()));
      start.b = fit_to_parameters(r.fit, basis);
      break;
    case StartChoice::landmark_files: {
      const LandmarkStart fitted = start_from_landmark_files(basis, r.landmark_files, r.shape);
      start.source = RecordSource::landmarks;
      start.warnings = fitted.warnings;
      basis.set_shape_parameters(shape_parameters_of(fitted.fits.front(), basis.model()));
      start.b = fit_to_parameters(fitted.fits.front(), basis);
      break;
    }
    case StartChoice::detect_landmarks:
    case StartChoice::detect_haar: detect_start(r, bgr, frame, basis, source, start); break;
  }
  // The texture model under the start's σ, then a placement refined by it (Eq. 4); a given
  // fit (a person's, the truth) is kept unless asked otherwise.
  start.placed = start.b;
  ready_models(models, trained);
  const cv::Mat gray = to_gray(bgr);
  if (models.trained() && (r.choice != StartChoice::given_fit || r.refine_given)) {
    start.refinement = refine_start(models, gray, start.b);
    start.b = start.refinement.b;
    start.refined = true;
  }
  // The start's review distance, as every later review measures it (the detector on the
  // grey frame against the fit's mesh), so a saved start has it too.
  if (r.review && shape_predictor_available())
    if (auto d = review_frame(gray, project_parameters(start.b, basis))) start.review = *d;
  return start;
}

}  // namespace candide
