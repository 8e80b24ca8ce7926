#include "candide/eval/evaluation_start.h"

#include <filesystem>

#include "candide/geometry/fit.h"
#include "candide/io/pts_file.h"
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
  StartRequest& r = start.request;
  r.review = false;  // the report measures the start against the truth, not the detector
  switch (kind) {
    case StartKind::truth: {
      ShapeBasis truth(model, sequence.truth.au_codes);
      truth.set_shape_parameters(sequence.sigma);
      r.choice = StartChoice::given_fit;
      r.fit = parameters_to_fit(sequence.truth.rows[0].b, truth);
      r.source = RecordSource::truth;
      break;
    }
    case StartKind::landmarks:
      std::filesystem::create_directories(work_dir);
      start.landmark_file = (std::filesystem::path(work_dir) / "frame0_true_vertices.pts").string();
      write_pts(start.landmark_file, sequence.truth.vertices[0]);
      r.choice = StartChoice::landmark_files;
      r.landmark_files = {start.landmark_file};
      break;
    case StartKind::detect:
      r.choice = StartChoice::detect_landmarks;
      r.shape_frames = shape_frames;
      break;
    case StartKind::haar: r.choice = StartChoice::detect_haar; break;
  }
  return start;
}

}  // namespace candide
