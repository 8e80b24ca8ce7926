#pragma once
// Where an evaluation's track starts (`candide eval --start`): every start path a user has,
// run through the same code the commands run, so the report measures what a user gets.
//   truth      frame 0's true fit and the true σ (the paper's experiment);
//   landmarks  frame 0's true 113 vertices written as a .pts and read back through the
//              --init-landmarks path (fit/landmark_start.h), which fits σ with the pose and AUs;
//   detect     the automatic start of `candide track --detect --model-dir`: dlib's 68 landmarks
//              (adapt/detected_start.h; the Haar box when its model file is missing) fit the
//              pose, AUs and σ — σ from frame 0 alone, or with shape_frames > 1 from the points
//              of that many frames over the first seconds (track/video_shape_start.h) — then
//              the exhaustive search with Eq. 4 against the trained texture model refines it;
//   haar       the start before the landmarks: OpenCV's Haar box places the mean shape (σ = 0),
//              refined the same way (`track --detect --detector haar --model-dir`).
#include <Eigen/Core>
#include <string>

#include "candide/core/frame_record.h"
#include "candide/eval/ground_truth_sequence.h"
#include "candide/model/model.h"

namespace candide {

enum class StartKind { truth, landmarks, detect, haar };
const char* to_string(StartKind k);
// The source word of frame 0's record under each start (the same words: truth, landmarks, …).
RecordSource record_source_of(StartKind k);
StartKind start_kind_from_string(const std::string& text);  // throws InputError naming --start

struct EvaluationStart {
  StartKind kind = StartKind::truth;
  Eigen::VectorXd b;         // frame 0's start over the truth's AUs; empty: the true fit
  Eigen::VectorXd sigma;     // the σ the track runs with; empty: the true σ
  bool refine = false;       // refine b by the exhaustive search (Eq. 4) once the models are trained
  std::string landmark_file; // landmarks: the .pts written and read back
  RecordSource detector = RecordSource::none;  // detect, haar: the detector that ran (dlib68 | haar)
  int shape_frames = 1;      // detect: the frames σ was fitted to
};

// Makes the start. `work_dir` (created) receives the landmarks start's .pts. Throws
// InputError when the detector finds no face in frame 0.
EvaluationStart make_evaluation_start(StartKind kind, const GroundTruthSequence& sequence, const Model& model,
                                      const std::string& work_dir, int shape_frames = 1);

}  // namespace candide
