#include "candide/track/propagation.h"

#include <chrono>
#include <deque>
#include <opencv2/imgproc.hpp>

#include "candide/geometry/fit.h"
#include "candide/texture/gray_image.h"
#include "candide/util/input_error.h"

namespace candide {

namespace {

// Supplies grey frames in the order propagation visits them. Forward is plain sequential
// decoding; backward decodes blocks forward and hands them out in reverse, because seeking
// a compressed video one frame back at a time decodes from the last key frame every time.
class OrderedFrames {
 public:
  OrderedFrames(FrameSource& s, int step, int limit) : source_(s), step_(step), limit_(limit) {}
  // False at the media's end, or for a frame that cannot be read; problem() and reason()
  // then say why (empty at the end).
  bool get(int f, cv::Mat& gray) {
    problem_.clear();
    reason_ = RecordSource::none;
    if (step_ > 0) {
      cv::Mat bgr;
      if (!source_.read(f, bgr)) {
        problem_ = source_.read_problem();
        reason_ = source_.read_problem_reason();
        return false;
      }
      gray = to_gray(bgr);
      return true;
    }
    if (block_.empty() || f < block_start_ || f >= block_start_ + int(block_.size())) {
      block_.clear();
      problems_.clear();
      block_start_ = std::max(limit_, f - kBlock + 1);
      for (int k = block_start_; k <= f; ++k) {
        cv::Mat bgr;
        const bool ok = source_.read(k, bgr);
        // A bad frame inside the block belongs to that frame alone (kept empty, with its
        // problem); only the media's end ends the block.
        if (!ok && source_.read_problem().empty()) {
          block_.clear();
          return false;
        }
        block_.push_back(ok ? to_gray(bgr) : cv::Mat());
        problems_.push_back(ok ? std::pair<std::string, RecordSource>(std::string(), RecordSource::none)
                               : std::make_pair(source_.read_problem(), source_.read_problem_reason()));
      }
    }
    const int k = f - block_start_;
    if (block_[k].empty()) {
      problem_ = problems_[k].first;
      reason_ = problems_[k].second;
      return false;
    }
    gray = block_[k];
    return true;
  }
  const std::string& problem() const { return problem_; }
  RecordSource reason() const { return reason_; }

 private:
  static constexpr int kBlock = 48;  // ~5 MB of 360×288 grey frames
  FrameSource& source_;
  int step_, limit_;
  std::deque<cv::Mat> block_;
  std::deque<std::pair<std::string, RecordSource>> problems_;  // per block frame: problem, reason
  int block_start_ = 0;
  std::string problem_;
  RecordSource reason_ = RecordSource::none;
};

}  // namespace

void mark_lost_without_fit(FrameRecord& rec, int f, RecordSource source) {
  rec = FrameRecord();
  rec.frame = f;
  rec.status = FrameStatus::lost;
  rec.source = source;
}

FrameAdaptation adapt_frame(Adapter& adapter, TextureError& scorer, int frame, const cv::Mat& gray,
                            const cv::Mat& previous_gray, const Eigen::VectorXd& start, Eigen::VectorXf& reconstruction,
                            FrameRecord& rec, const CancelToken* cancel) {
  AdaptInput in;
  in.gray = &gray;
  in.previous_gray = &previous_gray;
  in.start = start;
  in.previous_reconstruction = &reconstruction;
  const AdaptResult r = adapter.adapt(in, cancel);
  FrameAdaptation out;
  if (r.status == AdaptStatus::cancelled) {
    out.cancelled = true;
    return out;
  }
  rec.frame = frame;
  rec.b = r.b;
  rec.source = record_source_of(adapter.method());
  rec.evaluations = r.evaluations;
  rec.ms = r.ms;
  // Every frame is scored with Eq. 4, whatever the adapter minimised, so errors compare
  // across adapters and the lost rule has one scale.
  Eigen::VectorXf x;
  scorer.set_frame(gray);
  out.texture_ok = scorer.texture(r.b, x);
  scorer.model().reconstruct(x, reconstruction);
  rec.error = (x - reconstruction).squaredNorm();
  out.vertices = project_parameters(r.b, scorer.basis());
  return out;
}

PropagationSummary propagate(PropagationContext& ctx, std::vector<FrameRecord>& frames, int from, int to,
                             const ProgressCallback& progress, const CancelToken* cancel) {
  const int step = to >= from ? 1 : -1;
  if (from < 0 || to < 0 || std::max(from, to) >= int(frames.size()))
    throw InputError("The propagation range is outside the sequence.");
  if (frames[from].b.size() == 0) throw InputError("Frame " + std::to_string(from) + " has no fit to propagate from.");
  PropagationSummary summary;
  summary.last_frame = from;
  OrderedFrames reader(ctx.source, step, std::min(from, to));
  cv::Mat prev_gray, gray;
  if (!reader.get(from, prev_gray))
    throw InputError(!reader.problem().empty() ? reader.problem() : "Frame " + std::to_string(from) + " cannot be decoded.");
  // x̂ at the start frame: the reference of Eq. 7 for the first adapted frame.
  Eigen::VectorXf x, xhat;
  ctx.scorer.set_frame(prev_gray);
  ctx.scorer.texture(frames[from].b, x);
  ctx.scorer.model().reconstruct(x, xhat);

  const auto t0 = std::chrono::steady_clock::now();
  const int total = std::abs(to - from);
  double ms_sum = 0, eval_sum = 0;
  summary.stop_reason = "reached the end of the range";
  int last = from;  // the last fitted frame: the next one starts from it (a skipped frame has none)
  for (int f = from + step; step > 0 ? f <= to : f >= to; f += step) {
    if (cancelled(cancel)) {
      summary.cancelled = true;
      summary.stop_reason = "cancelled";
      break;
    }
    if (frames[f].status == FrameStatus::key) {
      summary.stop_reason = "reached key frame " + std::to_string(f);
      break;
    }
    if (!reader.get(f, gray)) {
      if (reader.problem().empty()) {
        summary.stop_reason = "reached the end of the media at frame " + std::to_string(f);
        break;
      }
      // A bad frame inside the media, not its end: an error naming the file, or lost.
      if (!ctx.skip_unreadable) throw InputError(reader.problem());
      mark_lost_without_fit(frames[f], f, reader.reason() == RecordSource::none ? RecordSource::unreadable : reader.reason());
      ++summary.skipped;
      if (progress) progress({summary.adapted, total, f, 0});
      continue;
    }
    FrameRecord& rec = frames[f];
    const FrameAdaptation a = adapt_frame(ctx.adapter, ctx.scorer, f, gray, prev_gray, frames[last].b, xhat, rec, cancel);
    if (a.cancelled) {
      summary.cancelled = true;
      summary.stop_reason = "cancelled";
      break;
    }
    ms_sum += rec.ms;
    eval_sum += double(rec.evaluations);
    ++summary.adapted;
    summary.last_frame = f;
    ctx.lost.stamp(rec);
    std::optional<std::string> why = ctx.lost.why_lost(rec.b, a.vertices, rec.error, a.texture_ok, gray.size());
    if (!why && ctx.check && *ctx.check) why = (*ctx.check)(gray, rec, a.vertices, frames[last]);
    if (why) {
      rec.status = FrameStatus::lost;
      summary.lost_frame = f;
      summary.stop_reason = "frame " + std::to_string(f) + " is lost: " + *why;
      break;
    }
    rec.status = FrameStatus::propagated;
    if (progress) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      progress({summary.adapted, total, f, s > 0 ? summary.adapted / s : 0});
    }
    std::swap(prev_gray, gray);
    last = f;
  }
  if (summary.adapted > 0) {
    summary.mean_ms = ms_sum / summary.adapted;
    summary.mean_evaluations = eval_sum / summary.adapted;
  }
  return summary;
}

}  // namespace candide
