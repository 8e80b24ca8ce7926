#include "candide/eval/annotate_loop.h"

#include <limits>

#include "candide/adapt/landmark_detector.h"
#include "candide/eval/evaluation_start.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/pose_edit.h"
#include "candide/geometry/record_vertices.h"
#include "candide/texture/gray_image.h"
#include "candide/track/propagation_over_fits.h"
#include "candide/track/review_check.h"
#include "candide/track/review_queue.h"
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

// One run as the GUI's Propagate makes it, from frame `from` to `to` over `frames`.
long propagate(const Model& model, FrameSource& source, const CandideAnnotationSettings& settings,
               const GroundTruthSequence& sequence, const ShapeBasis& basis, std::vector<FrameRecord>& frames, int from,
               int to) {
  PropagationOverFits run;
  run.model = &model;
  run.source = &source;
  run.from = from;
  run.to = to;
  run.tracker = truth_units(settings.tracker, sequence);
  run.sigma = basis.shape_parameters();
  run.checks = settings.checks;
  run.key_frames = key_frames_of(frames);
  long visited = 0;
  propagate_over_fits(run, frames, [&](const FrameRecord&, bool, const PropagationProgress&) { ++visited; });
  return visited;
}

}  // namespace

FirstTrack first_track(const Model& model, const GroundTruthSequence& sequence, const CandideAnnotationSettings& settings,
                       FrameSource& source) {
  FirstTrack out;
  const double cpu0 = process_cpu_seconds();
  const EvaluationStart start =
      make_evaluation_start(StartKind::detect, sequence, model, settings.work_dir, settings.shape_frames);
  ShapeBasis basis(model, sequence.truth.au_codes);
  basis.set_shape_parameters(start.sigma);
  const int n = sequence.frame_count();
  out.frames.resize(static_cast<size_t>(n));
  for (int f = 0; f < n; ++f) out.frames[static_cast<size_t>(f)].frame = f;
  FrameRecord& first = out.frames[0];
  first.b = start.b;
  first.status = FrameStatus::adapted;
  first.source = start.detector;
  // The start frame's review distance, as `candide track` records it.
  cv::Mat bgr;
  if (!source.read(0, bgr)) throw InputError(frame_read_failure(source, 0));
  if (shape_predictor_available())
    if (auto d = review_frame(to_gray(bgr), record_vertices(first, basis))) first.review = *d;
  out.frames_tracked = propagate(model, source, settings, sequence, basis, out.frames, 0, n - 1);
  out.sigma = start.sigma;
  out.detector = start.detector;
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
