#pragma once
// What `candide eval --annotate` holds an annotation to (issue 27): on every frame, the mean
// distance of its 113 points to the true vertices over the frame's true eye-centre distance d
// (eval/face_relative_errors.h), as eval measures a track. A black frame (synth --black-frames)
// shows no face, so it has nothing to annotate and is not counted (synth/span_degradation.h);
// an occluded frame is counted, its hidden vertices where the head puts them.
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "candide/eval/ground_truth_sequence.h"

namespace candide {

struct AnnotationTruth {
  std::vector<Eigen::Matrix2Xd> vertices;  // per frame, the true projected vertices
  std::vector<double> eye_distance;        // per frame, d in pixels
  std::vector<bool> counted;               // false: a black frame
  int frame_count() const { return static_cast<int>(vertices.size()); }
  int counted_frames() const;
  // The error of `points` (2×113) on frame f, in d; infinite for no points (2×0).
  double error(int f, const Eigen::Matrix2Xd& points) const;
};

AnnotationTruth annotation_truth(const GroundTruthSequence& sequence);

// The state of an annotation over the counted frames.
struct ErrorSummary {
  double worst = 0, mean = 0;  // in d; the mean of the finite errors (an unannotated frame is in worst only)
  int worst_frame = -1;
  int above = 0;               // frames above the target
  int unannotated = 0;         // counted frames without points
};
ErrorSummary summarize_errors(const std::vector<double>& errors, const AnnotationTruth& truth, double target);

}  // namespace candide
