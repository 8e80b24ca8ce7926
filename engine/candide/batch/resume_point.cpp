#include "candide/batch/resume_point.h"

#include <unordered_map>

namespace candide {

ResumePoint resume_point(const std::vector<ProjectFrame>& frames, int start, int stop, bool lost_ends_track) {
  std::unordered_map<int, FrameStatus> saved;
  saved.reserve(frames.size());
  for (const ProjectFrame& f : frames)
    if (f.status != FrameStatus::none) saved[f.frame] = f.status;
  const int step = stop >= start ? 1 : -1;
  ResumePoint p;
  if (saved.find(start) == saved.end()) return p;  // not even the start frame: fresh
  for (int f = start;; f += step) {
    const auto it = saved.find(f);
    if (it == saved.end()) {
      p.kind = ResumePoint::resume;
      p.frame = f - step;
      return p;
    }
    const bool stopped_here =
        (lost_ends_track && it->second == FrameStatus::lost) || (f != start && it->second == FrameStatus::key);
    if (stopped_here || f == stop) {
      p.kind = ResumePoint::complete;
      p.frame = f;
      return p;
    }
  }
}

}  // namespace candide
