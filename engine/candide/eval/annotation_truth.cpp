#include "candide/eval/annotation_truth.h"

#include <cmath>

#include "candide/eval/face_relative_errors.h"
#include "candide/synth/span_degradation.h"

namespace candide {

int AnnotationTruth::counted_frames() const {
  int n = 0;
  for (bool c : counted) n += c;
  return n;
}

double AnnotationTruth::error(int f, const Eigen::Matrix2Xd& points) const {
  const Eigen::Matrix2Xd& t = vertices[static_cast<size_t>(f)];
  if (points.cols() != t.cols()) return std::numeric_limits<double>::infinity();
  return (points - t).colwise().norm().mean() / eye_distance[static_cast<size_t>(f)];
}

AnnotationTruth annotation_truth(const GroundTruthSequence& sequence) {
  AnnotationTruth t;
  t.vertices = sequence.truth.vertices;
  const SpanDegradation spans = spans_from_settings(sequence.settings);
  for (int f = 0; f < sequence.frame_count(); ++f) {
    t.eye_distance.push_back(eye_centre_distance(t.vertices[static_cast<size_t>(f)]));
    t.counted.push_back(!spans.is_black(f));
  }
  return t;
}

ErrorSummary summarize_errors(const std::vector<double>& errors, const AnnotationTruth& truth, double target) {
  ErrorSummary s;
  double sum = 0;
  int finite = 0;
  for (int f = 0; f < truth.frame_count(); ++f) {
    if (!truth.counted[static_cast<size_t>(f)]) continue;
    const double e = errors[static_cast<size_t>(f)];
    if (s.worst_frame < 0 || e > s.worst) s.worst = e, s.worst_frame = f;
    s.above += e > target;
    if (std::isfinite(e)) sum += e, ++finite;
    else ++s.unannotated;
  }
  s.mean = finite ? sum / finite : std::numeric_limits<double>::infinity();
  return s;
}

}  // namespace candide
