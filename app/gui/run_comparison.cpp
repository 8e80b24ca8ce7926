#include "gui/run_comparison.h"

#include <cmath>
#include <cstdio>

#include "candide/geometry/fit.h"
#include "candide/util/text.h"
#include "gui/session.h"

namespace candide::gui {

const FitChange* RunComparison::of(const Session& session, int f) const {
  const auto it = frames.find(f);
  if (it == frames.end() || !session.has_fit(f) || session.record(f).b != it->second.fit) return nullptr;
  return &it->second;
}

std::string RunComparison::summary() const {
  if (frames.empty()) return {};
  int better = 0, worse = 0, moved = 0, kept = 0, farthest = -1;
  double sum = 0, most = 0;
  for (const auto& [f, c] : frames) {
    if (c.kept_earlier) ++kept;
    if (c.moved_px > 0) ++moved, sum += c.moved_px;
    if (c.moved_px > most) most = c.moved_px, farthest = f;
    if (std::isfinite(c.before) && std::isfinite(c.after) && c.moved_px > 0) (c.better() ? better : worse)++;
  }
  char text[300];
  std::snprintf(text, sizeof text,
                "; of the %s fitted before, %d moved (%.1f px on average, %.1f px at most, on frame %d), %d got "
                "better and %d worse on this run's scale, %d kept %s earlier fit",
                counted(long(frames.size()), "frame").c_str(), moved, moved ? sum / moved : 0.0, most, farthest, better, worse, kept, kept == 1 ? "its" : "their");
  return text;
}

RunComparison compare_run(const Session& session, const UndoStep& step, const std::vector<int>& kept_earlier,
                          const std::vector<PreviousFitScore>& scores) {
  RunComparison out;
  out.run = step.label;
  std::map<int, double> before;  // Eq. 4 of each earlier fit, on the run's scale
  for (const PreviousFitScore& s : scores) before[s.frame] = s.error;
  for (const FrameChange& c : step.changes)
    if (std::isfinite(c.after.lost_threshold)) out.lost_threshold = c.after.lost_threshold;
  const auto on_scale = [&](double error) { return error / out.lost_threshold; };
  for (const FrameChange& c : step.changes) {
    if (c.before.b.size() == 0 || c.after.b.size() == 0) continue;  // newly fitted, or lost
    FitChange fc;
    fc.fit = c.after.b;
    const Eigen::Matrix2Xd a = project_parameters(c.before.b, session.basis()),
                           b = project_parameters(c.after.b, session.basis());
    fc.moved_px = (b - a).colwise().norm().mean();
    if (const auto it = before.find(c.before.frame); it != before.end()) fc.before = on_scale(it->second);
    fc.after = relative_error(c.after);
    out.frames[c.before.frame] = fc;
  }
  for (int f : kept_earlier) {
    FitChange fc;
    fc.fit = session.record(f).b;
    fc.kept_earlier = true;
    if (const auto it = before.find(f); it != before.end()) fc.before = fc.after = on_scale(it->second);
    out.frames[f] = fc;
  }
  return out;
}

}  // namespace candide::gui
