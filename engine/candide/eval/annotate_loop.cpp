#include "candide/eval/annotate_loop.h"

#include <limits>

#include "candide/geometry/pose_edit.h"
#include "candide/geometry/record_vertices.h"
#include "candide/track/propagation_over_fits.h"
#include "candide/track/review_check.h"
#include "candide/track/review_queue.h"
#include "candide/track/video_track.h"
#include "candide/util/cpu_time.h"
#include "candide/util/input_error.h"

namespace candide {

namespace {

std::vector<FrameRecord> key_frames_of(const std::vector<FrameRecord>& frames) {
  std::vector<FrameRecord> keys;
  for (const FrameRecord& r : frames)
    if (r.status == FrameStatus::key && r.b.size() > 0) keys.push_back(r);
  return keys;
}

TrackerSettings truth_units(TrackerSettings tracker, const GroundTruthSequence& sequence) {
  tracker.free_units = sequence.truth.au_codes;
  return tracker;
}

// One run as the GUI's Propagate makes it, from frame `from`'s fit to `to` over `frames`; the
// frames the run visited.
long propagate(const Model& model, FrameSource& source, const CandideAnnotationSettings& settings,
               const GroundTruthSequence& sequence, const ShapeBasis& basis, std::vector<FrameRecord>& frames, int from,
               int to) {
  PropagationFromFit run;
  run.model = &model;
  run.source = &source;
  run.start = frames[static_cast<size_t>(from)];
  run.to = to;
  run.tracker = truth_units(settings.tracker, sequence);
  run.sigma = basis.shape_parameters();
  run.key_frames = key_frames_of(frames);
  const OverFitsOutcome out = propagate_over_fits(run, frames);
  return out.replaced + out.kept_earlier;
}

}  // namespace

FirstTrack first_track(const Model& model, const GroundTruthSequence& sequence, const CandideAnnotationSettings& settings,
                       FrameSource& source) {
  FirstTrack out;
  const double cpu0 = process_cpu_seconds();
  // `candide track --detect` over the whole sequence: the one start call and the one track call.
  TrackRequest q;
  q.model = &model;
  q.source = &source;
  q.start = 0;
  q.stop = sequence.frame_count() - 1;
  q.first.choice = StartChoice::detect_landmarks;
  q.first.shape_frames = settings.shape_frames;
  q.tracker = truth_units(settings.tracker, sequence);
  q.checks.review_every = kReviewEvery;
  TrackResult track;
  try {
    track = track_video(q);
  } catch (const NoFaceFound& e) {
    throw InputError("The start (track --detect) found no face on frame " + std::to_string(e.frame) + " of '" +
                     sequence.dir + "': " + e.why + ".");
  }
  out.frames = std::move(track.frames);
  out.frames.resize(static_cast<size_t>(sequence.frame_count()));
  for (int f = 0; f < sequence.frame_count(); ++f) out.frames[static_cast<size_t>(f)].frame = f;
  out.frames_tracked = track.report.tracked;
  out.sigma = track.sigma;
  out.detector = track.start.source;
  out.cpu_seconds = process_cpu_seconds() - cpu0;
  return out;
}

CandideTool::CandideTool(const Model& model, const GroundTruthSequence& sequence, const AnnotationTruth& truth,
                         const CandideAnnotationSettings& settings, FrameSource& source, const FirstTrack& first)
    : model_(model),
      sequence_(sequence),
      truth_(truth),
      settings_(settings),
      source_(source),
      basis_(model, sequence.truth.au_codes),
      frames_(first.frames) {
  basis_.set_shape_parameters(first.sigma);
}

std::vector<double> CandideTool::errors() const {
  std::vector<double> out(frames_.size(), std::numeric_limits<double>::infinity());
  for (size_t f = 0; f < frames_.size(); ++f)
    if (frames_[f].b.size() > 0) out[f] = truth_.error(static_cast<int>(f), record_vertices(frames_[f], basis_));
  return out;
}

int CandideTool::review_pick(int current, const std::vector<bool>& skip) const {
  // "Next frame to review" (R), pressed again past the frames already looked at.
  std::optional<int> g = next_flagged_frame(frames_, current);
  const std::optional<int> first = g;
  while (g) {
    if (!skip[static_cast<size_t>(*g)]) return *g;
    g = next_flagged_frame(frames_, *g);
    if (g == first) break;
  }
  // The lost frames without a fit, first in the frame list sorted by status.
  for (const FrameRecord& r : frames_)
    if (r.status == FrameStatus::lost && r.b.size() == 0 && !skip[static_cast<size_t>(r.frame)]) return r.frame;
  // "Jump to worst frame", and down the frame list sorted by error.
  return worst_scored_frame(frames_, &skip);
}

void CandideTool::correct(int f) {
  basis_.set_shape_parameters(sequence_.sigma);  // the truth's σ, from the first correction on
  FrameRecord r;
  r.frame = f;
  r.b = sequence_.truth.rows[static_cast<size_t>(f)].b;
  r.status = is_plausible_key_pose(pose_of(r.b)) ? FrameStatus::key : FrameStatus::adapted;
  r.source = RecordSource::person;
  frames_[static_cast<size_t>(f)] = r;
  propagate_to_next_key(f, +1);
  propagate_to_next_key(f, -1);
}

void CandideTool::propagate_to_next_key(int from, int step) {
  const int to = frame_before_next_key(frames_, from, step);
  if (to == from) return;
  tracked_ += propagate(model_, source_, settings_, sequence_, basis_, frames_, from, to);
}

}  // namespace candide
