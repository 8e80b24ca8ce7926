#include "candide/track/review_queue.h"

#include <cmath>

#include "candide/track/review_check.h"

namespace candide {

std::optional<int> next_flagged_frame(const std::vector<FrameRecord>& frames, int current) {
  const int n = static_cast<int>(frames.size());
  for (int d = 1; d <= n; ++d) {
    const int g = ((current + d) % n + n) % n;
    if (flagged_for_review(frames[static_cast<size_t>(g)])) return g;
  }
  return std::nullopt;
}

int worst_scored_frame(const std::vector<FrameRecord>& frames, const std::vector<bool>* skip) {
  // Frames scored without a lost threshold (older projects) rank by their raw error only
  // when no frame has one.
  int best = -1, best_raw = -1;
  double worst = -1, worst_raw = -1;
  for (const FrameRecord& r : frames) {
    if (r.status == FrameStatus::key || (skip && (*skip)[static_cast<size_t>(r.frame)])) continue;
    const double rel = relative_error(r);
    if (std::isfinite(rel) && rel > worst) worst = rel, best = r.frame;
    if (std::isfinite(r.error) && r.error > worst_raw) worst_raw = r.error, best_raw = r.frame;
  }
  return best >= 0 ? best : best_raw;
}

}  // namespace candide
