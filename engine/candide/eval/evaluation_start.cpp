#include "candide/eval/evaluation_start.h"

#include <filesystem>

#include "candide/adapt/detected_start.h"
#include "candide/adapt/face_detector.h"
#include "candide/fit/landmark_start.h"
#include "candide/geometry/fit.h"
#include "candide/io/pts_file.h"
#include "candide/track/frame_source.h"
#include "candide/track/video_shape_start.h"
#include "candide/util/input_error.h"

namespace candide {

const char* to_string(StartKind k) {
  switch (k) {
    case StartKind::truth: return "truth";
    case StartKind::landmarks: return "landmarks";
    case StartKind::detect: return "detect";
    case StartKind::haar: return "haar";
  }
  return "?";
}

RecordSource record_source_of(StartKind k) {
  switch (k) {
    case StartKind::truth: return RecordSource::truth;
    case StartKind::landmarks: return RecordSource::landmarks;
    case StartKind::detect: return RecordSource::detect;
    case StartKind::haar: return RecordSource::haar;
  }
  return RecordSource::none;
}

StartKind start_kind_from_string(const std::string& text) {
  for (StartKind k : {StartKind::truth, StartKind::landmarks, StartKind::detect, StartKind::haar})
    if (text == to_string(k)) return k;
  throw InputError("--start wants truth, landmarks, detect or haar, got '" + text + "'.");
}

EvaluationStart make_evaluation_start(StartKind kind, const GroundTruthSequence& sequence, const Model& model,
                                      const std::string& work_dir, int shape_frames) {
  EvaluationStart start;
  start.kind = kind;
  if (kind == StartKind::truth) return start;
  const ShapeBasis mean_shape(model, sequence.truth.au_codes);  // σ = 0: what a new user starts from
  if (kind == StartKind::landmarks) {
    std::filesystem::create_directories(work_dir);
    start.landmark_file = (std::filesystem::path(work_dir) / "frame0_true_vertices.pts").string();
    write_pts(start.landmark_file, sequence.truth.vertices[0]);
    const LandmarkStart fitted = start_from_landmark_files(mean_shape, {start.landmark_file}, ShapeMode::fit);
    start.sigma = fitted.sigma;
    ShapeBasis person = mean_shape;
    person.set_shape_parameters(start.sigma);
    start.b = fit_to_parameters(fitted.fits.front(), person);
    return start;
  }
  auto source = open_frame_source(sequence.frames_dir);
  cv::Mat bgr;
  if (!source->read(0, bgr)) throw InputError("Frame 0 of '" + sequence.frames_dir + "' cannot be decoded.");
  if (kind == StartKind::detect) {
    const DetectorChoice choice = resolve_detector(DetectorChoice::automatic);
    std::string why;
    const auto found = detect_fit(mean_shape, bgr, choice, /*solve_shape=*/true, &why);
    if (!found)
      throw InputError("No face was found in frame 0 of '" + sequence.frames_dir + "' for --start detect (" + why + ").");
    start.detector = found->source;
    start.sigma = shape_parameters_of(found->fit, model);
    ShapeBasis person = mean_shape;
    person.set_shape_parameters(start.sigma);
    start.b = fit_to_parameters(found->fit, person);
    if (auto shape = video_shape_start(mean_shape, *source, 0, found->ibug68, shape_frames, false)) {
      start.sigma = shape->sigma;
      start.b = shape->start_b;
      start.shape_frames = static_cast<int>(shape->frames.size());
    }
    start.refine = true;
    return start;
  }
  const auto face = detect_face(bgr);
  if (!face) throw InputError("No face was found in frame 0 of '" + sequence.frames_dir + "' for --start haar.");
  start.detector = RecordSource::haar;
  start.sigma = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.shape_units.size()));
  start.b = fit_to_parameters(initial_fit_from_detection(model, *face), mean_shape);
  start.refine = true;
  return start;
}

}  // namespace candide
