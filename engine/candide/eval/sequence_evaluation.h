#pragma once
// An evaluation run on a synthetic sequence (the paper's Figure 6 experiment): train what the
// adapters need from the first K frames at their true fits, then track the whole sequence with each
// method from the start (by default the true fit of frame 0) by the engine's one track call, as
// `candide track --model-dir` runs it (track/video_track.h: the lost rule from the start frame,
// every frame scored with Eq. 4, the frame checks, re-detection after a lost frame), and measure
// every frame against the truth. What differs from a user's track is in the request: the models
// (trained on the truth) and the start (made once, then given to every method's track).
#include <memory>
#include <string>
#include <vector>

#include "candide/eval/evaluation_start.h"
#include "candide/eval/face_relative_errors.h"
#include "candide/eval/ground_truth_sequence.h"
#include "candide/eval/tracking_errors.h"
#include "candide/track/propagation.h"
#include "candide/track/tracking_models.h"

namespace candide {

struct EvaluationSettings {
  std::vector<Method> methods = all_methods();
  // The adapters' settings, as `candide track` builds them; `tracker.error` is what the
  // exhaustive search minimises (track's --error). Its free units are replaced by the
  // truth's, and its method by each of `methods` in turn.
  TrackerSettings tracker;
  // K: the texture model and the AAM gradient are trained on frames 0 … K−1 at their true
  // fits. 20 frames of a smooth 250-frame profile cover a few degrees of each rotation and
  // a little of each AU: the kind of key-frame set a person would fit by hand before
  // training, and well below the sequence, so most tracked frames were never trained on.
  int train_frames = 20;
  // Where every method's track starts (--start): by default frame 0's true fit and σ.
  EvaluationStart start;
};

// What the models were trained on, stated in the report.
struct TrainingStatement {
  int frame_count = 0;               // frames 0 … frame_count−1, at their true fits
  int texture_modes = 0;             // PCA modes kept
  double variance_fraction = 0;      // the share of variance asked for
  double variance_kept = 0;          // the share the kept modes hold
  std::vector<int> gradient_frames;  // the frames the AAM gradient was estimated on
  std::vector<std::string> shape_unit_names;  // σ: the person's shape units that are not 0
  std::vector<double> shape_unit_values;
  // One paragraph for summary.md; the same facts go to summary.json field by field.
  std::string text() const;
};

struct MethodRun {
  Method method = Method::exhaustive;
  std::vector<FrameRecord> frames;   // one per frame; frame 0 is the given start
  std::vector<FrameErrors> errors;   // one per frame, against the truth
  MethodSummary summary;
  RelativeErrors relative;           // the vertex errors as fractions of the eye-centre distance, frame 0's apart
  std::vector<std::string> stops;    // why each propagation stopped (more than one after a loss)
};

class SequenceEvaluation {
 public:
  // Trains at once. Throws InputError when K is not within 1 … the sequence's length.
  SequenceEvaluation(const Model& model, const GroundTruthSequence& sequence, EvaluationSettings settings);

  const TrainingStatement& training() const { return training_; }
  const EvaluationSettings& settings() const { return settings_; }

  // The fit every run starts from (the start's, refined when it asks to be) and its σ.
  const Eigen::VectorXd& start_b() const { return start_b_; }
  const Eigen::VectorXd& start_sigma() const { return models_->basis.shape_parameters(); }

  // Tracks frames 1 … n−1 with `method` from the start (by default the true fit of frame 0),
  // as `candide track` does: a lost frame keeps its status and fit, the track re-detects on
  // the following frames and resumes from the first accepted detection; the frames between are
  // lost with no fit, counted lost and not measured. `progress` receives frames done of n−1.
  MethodRun run(Method method, const ProgressCallback& progress = {});

 private:
  const GroundTruthSequence& sequence_;
  EvaluationSettings settings_;
  std::shared_ptr<TrackingModels> models_;  // trained once, shared by every method's track
  std::unique_ptr<FrameSource> source_;
  Eigen::VectorXd start_b_;
  TrainingStatement training_;
};

}  // namespace candide
