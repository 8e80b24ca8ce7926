#include "candide/eval/interpolation_baseline.h"

#include <algorithm>
#include <iterator>
#include <limits>

namespace candide {

Eigen::Matrix2Xd InterpolationTool::points(int f) const {
  if (keys_.empty()) return Eigen::Matrix2Xd(2, 0);
  const auto after = keys_.lower_bound(f);  // the first key at or after f
  if (after != keys_.end() && after->first == f) return after->second;
  if (after == keys_.begin()) return after->second;
  const auto before = std::prev(after);
  if (after == keys_.end()) return before->second;
  const double w = double(f - before->first) / double(after->first - before->first);
  return (1 - w) * before->second + w * after->second;
}

std::vector<double> InterpolationTool::errors() const {
  std::vector<double> out(static_cast<size_t>(truth_.frame_count()));
  for (int f = 0; f < truth_.frame_count(); ++f) out[static_cast<size_t>(f)] = truth_.error(f, points(f));
  return out;
}

int InterpolationTool::review_pick(int, const std::vector<bool>& skip) const {
  int best = -1, farthest = -1;
  for (int f = 0; f < truth_.frame_count(); ++f) {
    if (skip[static_cast<size_t>(f)] || keys_.count(f) || !truth_.counted[static_cast<size_t>(f)]) continue;
    int distance = std::numeric_limits<int>::max();  // no key: every frame equally far
    const auto after = keys_.lower_bound(f);
    if (after != keys_.end()) distance = after->first - f;
    if (after != keys_.begin()) distance = std::min(distance, f - std::prev(after)->first);
    if (distance > farthest) farthest = distance, best = f;
  }
  return best;
}

void InterpolationTool::correct(int f) { keys_[f] = truth_.vertices[static_cast<size_t>(f)]; }

}  // namespace candide
