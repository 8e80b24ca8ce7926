#include "gui/frame_time_stats.h"

#include <algorithm>
#include <cstdio>

namespace candide::gui {

void FrameTimeStats::note(std::chrono::steady_clock::time_point start) {
  const auto now = std::chrono::steady_clock::now();
  const auto push = [](std::vector<double>& v, double ms) {
    if (v.size() >= kWindow) v.erase(v.begin());
    v.push_back(ms);
  };
  push(build_ms_, std::chrono::duration<double, std::milli>(now - start).count());
  if (last_start_.time_since_epoch().count())
    push(interval_ms_, std::chrono::duration<double, std::milli>(start - last_start_).count());
  last_start_ = start;
}

std::string FrameTimeStats::text() const {
  const auto median_max = [](std::vector<double> v, double& median, double& max) {
    if (v.empty()) return void(median = max = 0);
    std::sort(v.begin(), v.end());
    median = v[v.size() / 2];
    max = v.back();
  };
  double bm, bx, im, ix;
  median_max(build_ms_, bm, bx);
  median_max(interval_ms_, im, ix);
  char text[160];
  std::snprintf(text, sizeof text, "UI frame: build %.1f ms (max %.1f), interval %.1f ms (max %.1f), last %d frames", bm, bx,
                im, ix, int(build_ms_.size()));
  return text;
}

}  // namespace candide::gui
