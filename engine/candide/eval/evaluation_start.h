#pragma once
// Where an evaluation's track starts (`candide eval --start`): every start path a user has, made
// by the start call the commands make (track/track_start.h), so the report measures what a
// user gets. The models are the evaluation's (trained on the sequence's first frames at their
// true fits, under the start's σ), and a placement is refined by them as `track --model-dir`
// refines it.
//   truth      frame 0's true fit and the true σ (the paper's experiment), as a given fit;
//   landmarks  frame 0's true 113 vertices written as a .pts and read back through the
//              --init-landmarks path (fit/landmark_start.h), which fits σ with the pose and AUs;
//   detect     the automatic start of `candide track --detect`: dlib's 68 landmarks fit the
//              pose, AUs and σ (σ from frame 0 alone, or with shape_frames > 1 from the points
//              of that many frames over the first seconds; the Haar box when dlib's model file
//              is missing);
//   haar       the start before the landmarks: OpenCV's Haar box places the mean shape (σ = 0).
#include <Eigen/Core>
#include <string>

#include "candide/core/frame_record.h"
#include "candide/eval/ground_truth_sequence.h"
#include "candide/model/model.h"
#include "candide/track/track_start.h"

namespace candide {

enum class StartKind { truth, landmarks, detect, haar };
const char* to_string(StartKind k);
// The source word of frame 0's record under each start (the same words: truth, landmarks, …).
RecordSource record_source_of(StartKind k);
StartKind start_kind_from_string(const std::string& text);  // throws InputError naming --start

struct EvaluationStart {
  StartKind kind = StartKind::truth;
  StartRequest request;      // what the start call is asked (truth: made by SequenceEvaluation from the sequence)
  std::string landmark_file; // landmarks: the .pts written and read back
  // Known once the start is made (SequenceEvaluation):
  Eigen::VectorXd b;         // the start as its path made it, before any refinement (eval's "as made")
  bool refined = false;      // whether the tracks start from it refined by the texture model
  Eigen::VectorXd sigma;     // the σ the start fitted, the track runs with (truth: empty, the true σ)
  RecordSource detector = RecordSource::none;  // detect, haar: the detector that ran (dlib68 | haar)
  int shape_frames = 1;      // detect: the frames σ was fitted to
};

// The request for `kind` on `sequence`. `work_dir` (created) receives the landmarks start's .pts.
EvaluationStart make_evaluation_start(StartKind kind, const GroundTruthSequence& sequence, const Model& model,
                                      const std::string& work_dir, int shape_frames = 1);

}  // namespace candide
