#include "candide/track/video_track.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "candide/texture/gray_image.h"
#include "candide/track/accepted_frames.h"
#include "candide/track/tracking_setup.h"

namespace candide {

namespace {

// A resumed run starts where the run it resumes started: from its saved start frame's fit,
// under the request's σ (the saved one), kept as given.
StartRequest saved_start(const TrackRequest& q, const ShapeBasis& basis) {
  for (const FrameRecord& r : q.resume.records)
    if (r.frame == q.start && r.b.size() > 0) {
      StartRequest first;
      first.choice = StartChoice::given_fit;
      first.fit = parameters_to_fit(r.b, basis);
      first.source = r.source;
      first.review = false;  // the saved record has its review distance
      return first;
    }
  throw InputError("The saved track has no fit for its start frame " + std::to_string(q.start) + " to go on from.");
}

// The counts of the report that the records hold, over [lo, hi].
void count_records(const std::vector<FrameRecord>& frames, int lo, int hi, int start, double review_flag,
                   TrackReport& report) {
  for (int f = lo; f <= hi; ++f) {
    const FrameRecord& r = frames[f];
    if (r.b.size() > 0 && (f == start || r.status != FrameStatus::key)) ++report.tracked;
    report.lost += r.status == FrameStatus::lost;
    report.redetected += r.status == FrameStatus::redetected;
    report.unreadable += r.status == FrameStatus::lost && r.b.size() == 0 &&
                         (r.source == RecordSource::unreadable || r.source == RecordSource::other_size);
    report.flagged += flagged_for_review(r, review_flag);
  }
}

}  // namespace

TrackResult track_video(const TrackRequest& q, const TrackCallbacks& callbacks, const CancelToken* cancel) {
  if (!q.model || !q.source) throw std::invalid_argument("track_video: the request has no model or no media");
  FrameSource& source = *q.source;
  const int lo = std::min(q.start, q.stop), hi = std::max(q.start, q.stop);
  if (lo < 0) throw InputError("The track's frames " + std::to_string(lo) + "–" + std::to_string(hi) + " start before frame 0.");
  auto held = std::make_shared<TrackingModels>(*q.model, q.tracker);
  TrackingModels& models = *held;
  if (q.sigma.size() > 0) models.basis.set_shape_parameters(q.sigma);
  const bool resuming = q.resume.frame >= 0;
  cv::Mat bgr;
  if (!source.read(q.start, bgr)) throw InputError(frame_read_failure(source, q.start));  // no fit to go on from

  TrackResult out;
  out.start = make_track_start(resuming ? saved_start(q, models.basis) : q.first, bgr, q.start, models, q.models, &source);
  const cv::Mat gray = to_gray(bgr);

  std::vector<FrameRecord>& frames = out.frames;
  frames.resize(hi + 1);
  for (int f = lo; f <= hi; ++f) frames[f].frame = f;
  std::vector<FrameRecord> keys;
  for (const FrameRecord& k : q.key_frames)
    if (k.status == FrameStatus::key && k.b.size() > 0) {
      if (k.frame >= 0 && k.frame <= hi) frames[k.frame] = k;
      keys.push_back(k);
    }
  // The accepted frames — the start and the person's key frames nearest it — give the
  // template (unless the models were given) and the lost rule, fresh or resumed alike.
  const AcceptedFrames accepted = gather_accepted_frames(source, q.start, gray, out.start.b, keys);
  train_if_untrained(models, accepted);
  TrackingSetup setup(models, accepted);
  FrameRecord& first = frames[q.start];
  setup.record_start(first);
  first.frame = q.start;
  first.status = out.start.status;
  first.source = out.start.source;
  first.evaluations = out.start.refined ? out.start.refinement.evaluations : 0;
  if (!std::isnan(out.start.review)) first.review = out.start.review;

  CheckedTrackSettings checks = q.checks;
  int from = q.start;
  if (resuming) {
    for (const FrameRecord& r : q.resume.records)
      if (r.frame >= lo && r.frame <= hi) frames[r.frame] = r;
    from = q.resume.frame;
    checks.redetect_first = frames[from].status == FrameStatus::lost;
  } else if (callbacks.on_start) {
    callbacks.on_start(first, out.start, models.basis);
  }

  CheckedTrack track;
  if (!(resuming && q.resume.complete)) {
    track = run_checked_track(
        checks, models, setup, source, frames, from, q.stop,
        [&](const PropagationProgress& p) {
          if (callbacks.on_frame) callbacks.on_frame(frames[p.frame], models.basis, p);
        },
        cancel);
  } else {
    track.recovery.last.stop_reason = "the saved track was complete";
  }

  TrackReport& report = out.report;
  count_records(frames, lo, hi, q.start, q.review_flag, report);
  report.mean_ms = track.recovery.mean_ms;
  report.mean_evaluations = track.recovery.mean_evaluations;
  report.reviewed = track.counts.reviewed;
  report.review_ms = track.counts.reviewed ? track.counts.review_ms / track.counts.reviewed : 0;
  report.adapter = setup.adapter->name();
  report.stop_reason = track.recovery.last.stop_reason;
  report.cancelled = track.recovery.last.cancelled;
  resolve_detector(q.checks.detector, &report.detector_notice);
  out.sigma = models.basis.shape_parameters();
  out.models = std::move(held);
  return out;
}

}  // namespace candide
