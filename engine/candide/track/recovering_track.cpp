#include "candide/track/recovering_track.h"

#include <cstdlib>

#include "candide/util/input_error.h"

namespace candide {

RecoverySummary track_with_recovery(PropagationContext& ctx, Redetector* redetector, bool stop_on_lost,
                                    std::vector<FrameRecord>& frames, int from, int to,
                                    const ProgressCallback& progress, const CancelToken* cancel, bool redetect_first) {
  const int step = to >= from ? 1 : -1;
  const int total = std::abs(to - from);
  RecoverySummary out;
  double ms_sum = 0, eval_sum = 0;
  int propagated = 0;
  auto report = [&](int f) {
    if (progress) progress({std::abs(f - from), total, f, 0});
  };
  int start = from;
  // Where the re-detection goes on from (-1: propagate first), and the frame that was lost.
  int searched = -1, lost_frame = -1;
  if (redetect_first && redetector && !stop_on_lost && frames[from].status == FrameStatus::lost) {
    searched = lost_frame = from;
    // Back over the re-detection's frames (lost, no fit) to the loss itself, which it names.
    for (int g = from - step; g >= 0 && g < int(frames.size()) && frames[lost_frame].b.size() == 0 &&
                              frames[g].status == FrameStatus::lost;
         g -= step)
      lost_frame = g;
    out.last.last_frame = from;
  }
  while (true) {
    if (searched < 0) {
      PropagationSummary s = propagate(ctx, frames, start, to, progress, cancel);
      out.adapted += s.adapted;
      ms_sum += s.mean_ms * s.adapted;
      eval_sum += s.mean_evaluations * s.adapted;
      propagated += s.adapted;
      out.last = s;
      out.skipped += s.skipped;
      out.lost += s.skipped;
      // propagate() makes no progress call for the lost frame that ends it: it is handed over
      // here like the others (the GUI shows it, a project keeps it), once, whether the track
      // stops there or goes on past it.
      if (s.lost_frame >= 0) report(s.lost_frame);
      if (s.lost_frame < 0 || s.cancelled || stop_on_lost || !redetector) break;
      ++out.lost;
      searched = lost_frame = s.lost_frame;
    }
    // Search the following frames for a detection the lost rule accepts.
    int restart = -1;
    std::string why;
    int f = searched + step;
    for (; step > 0 ? f <= to : f >= to; f += step) {
      if (cancelled(cancel)) {
        out.last.cancelled = true;
        out.last.stop_reason = "cancelled";
        break;
      }
      if (frames[f].status == FrameStatus::key) {
        out.last.stop_reason = "reached key frame " + std::to_string(f) + " while re-detecting";
        break;
      }
      cv::Mat bgr;
      if (!ctx.source.read(f, bgr)) {
        const std::string problem = ctx.source.read_problem();
        if (problem.empty()) {
          out.last.stop_reason = "reached the end of the media at frame " + std::to_string(f) + " while re-detecting";
          break;
        }
        // A bad frame inside the media is an error naming it, as in propagation, or lost.
        if (!ctx.skip_unreadable) throw InputError(problem);
        const RecordSource reason = ctx.source.read_problem_reason();
        mark_lost_without_fit(frames[f], f, reason == RecordSource::none ? RecordSource::unreadable : reason);
        ++out.lost;
        ++out.skipped;
        report(f);
        continue;
      }
      if (auto rec = redetector->attempt(bgr, f, &why)) {
        frames[f] = std::move(*rec);
        restart = f;
        break;
      }
      FrameRecord& gap = frames[f];
      gap.frame = f;
      gap.status = FrameStatus::lost;
      gap.source = RecordSource::redetect;
      gap.b.resize(0);
      ++out.lost;
      report(f);
    }
    if (restart < 0) {
      if (!out.last.cancelled && (step > 0 ? f > to : f < to)) {
        ++out.restarts_failed;
        out.last.stop_reason = "lost at frame " + std::to_string(lost_frame) +
                               " and no detection was accepted to the end of the range (" + why + ")";
      }
      break;
    }
    ++out.redetected;
    ++out.adapted;
    out.last.last_frame = restart;
    report(restart);
    if (restart == to) break;
    start = restart;
    searched = -1;
  }
  if (propagated > 0) {
    out.mean_ms = ms_sum / propagated;
    out.mean_evaluations = eval_sum / propagated;
  }
  return out;
}

}  // namespace candide
