#pragma once
// The baseline annotation tools offer (CVAT's interpolation): a person places the points on key
// frames and every other frame gets them linearly interpolated between the keys around it, held
// at the nearest key before the first and after the last; no key, no points. Its "review" pick:
// an interpolated track has no signal of its own about a frame's error (no texture error, no
// detector), only how far the frame is from a key, so it offers the frame farthest from its
// nearest key frame (the middle of the longest gap, or the far end of a stretch before the first
// or after the last key; the earliest on a tie; frame 0 while there is no key).
#include <map>

#include "candide/eval/annotation_run.h"

namespace candide {

class InterpolationTool final : public AnnotationTool {
 public:
  explicit InterpolationTool(const AnnotationTruth& truth) : truth_(truth) {}
  std::vector<double> errors() const override;
  int review_pick(int current, const std::vector<bool>& skip) const override;
  void correct(int f) override;  // the true vertices become a key
  // Frame f's points: 2×113, or 2×0 while there is no key.
  Eigen::Matrix2Xd points(int f) const;
  const std::map<int, Eigen::Matrix2Xd>& keys() const { return keys_; }

 private:
  const AnnotationTruth& truth_;
  std::map<int, Eigen::Matrix2Xd> keys_;
};

}  // namespace candide
