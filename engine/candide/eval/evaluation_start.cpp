#include "candide/eval/evaluation_start.h"

#include <filesystem>

#include "candide/adapt/face_detector.h"
#include "candide/fit/landmark_start.h"
#include "candide/geometry/fit.h"
#include "candide/io/pts_file.h"
#include "candide/track/frame_source.h"
#include "candide/util/input_error.h"

namespace candide {

const char* to_string(StartKind k) {
  switch (k) {
    case StartKind::truth: return "truth";
    case StartKind::landmarks: return "landmarks";
    case StartKind::detect: return "detect";
  }
  return "?";
}

StartKind start_kind_from_string(const std::string& text) {
  for (StartKind k : {StartKind::truth, StartKind::landmarks, StartKind::detect})
    if (text == to_string(k)) return k;
  throw InputError("--start wants truth, landmarks or detect, got '" + text + "'.");
}

EvaluationStart make_evaluation_start(StartKind kind, const GroundTruthSequence& sequence, const Model& model,
                                      const std::string& work_dir) {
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
  const auto face = detect_face(bgr);
  if (!face) throw InputError("No face was found in frame 0 of '" + sequence.frames_dir + "' for --start detect.");
  start.sigma = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.shape_units.size()));
  start.b = fit_to_parameters(initial_fit_from_detection(model, *face), mean_shape);
  start.refine = true;
  return start;
}

}  // namespace candide
