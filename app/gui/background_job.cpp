#include "gui/background_job.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "candide/adapt/detected_start.h"
#include "candide/model/ibug68_mapping.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/record_vertices.h"
#include "candide/texture/gray_image.h"
#include "candide/track/propagation_over_fits.h"
#include "candide/track/review_check.h"
#include "candide/track/tracking_setup.h"

namespace candide::gui {

namespace {
int total_of(const JobRequest& r) {
  if (r.kind == JobKind::adapt || r.kind == JobKind::detect || r.kind == JobKind::review) return 1;
  if (r.kind == JobKind::train) return static_cast<int>(r.key_frames.size());
  return std::abs(r.to - r.from);
}
}  // namespace

BackgroundJob::BackgroundJob(JobRequest request)
    : kind_(request.kind), from_(request.from), to_(request.to), total_(total_of(request)) {
  thread_ = std::thread([this, r = std::move(request)]() mutable { run(std::move(r)); });
}

BackgroundJob::~BackgroundJob() {
  cancel_.request();
  if (thread_.joinable()) thread_.join();
}

std::vector<FrameRecord> BackgroundJob::take_results() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<FrameRecord> out;
  out.swap(results_);
  return out;
}

std::vector<int> BackgroundJob::take_kept_frames() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<int> out;
  out.swap(kept_frames_);
  return out;
}

std::shared_ptr<const TrackingModels> BackgroundJob::take_trained() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::move(trained_);
}

// Every key frame decoded (one at a time, so Esc is heard between them), then trained.
std::string BackgroundJob::run_train(const JobRequest& req, FrameSource& source, TrackingModels& models) {
  std::vector<cv::Mat> grays;
  std::vector<Eigen::VectorXd> fits;
  for (const auto& r : req.key_frames) {
    if (cancel_.requested()) throw std::runtime_error("cancelled");
    cv::Mat bgr;
    if (!source.read(r.frame, bgr)) continue;
    grays.push_back(to_gray(bgr));
    fits.push_back(r.b);
    done_ = static_cast<int>(grays.size());
  }
  if (grays.empty()) throw std::runtime_error("no key frame could be decoded");
  models.train(grays, fits);
  if (cancel_.requested()) throw std::runtime_error("cancelled");
  char text[128];
  std::snprintf(text, sizeof text, "trained on %d key frames: %d texture modes, %.1f%% variance kept", int(grays.size()),
                models.texture.mode_count(), 100.0 * models.texture.variance_kept());
  auto trained = std::make_shared<TrackingModels>(std::move(models));
  std::lock_guard<std::mutex> lock(mutex_);
  trained_ = std::move(trained);
  return text;
}

std::string BackgroundJob::outcome() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return outcome_;
}

void BackgroundJob::run(JobRequest req) {
  std::string outcome;
  try {
    outcome = work(req);
  } catch (const std::exception& e) {
    outcome = cancel_.requested() ? "cancelled" : std::string("failed: ") + e.what();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    outcome_ = outcome;
  }
  finished_ = true;
}

namespace {

// The frame a one-frame job works on, decoded; a frame that cannot be is the job's outcome.
cv::Mat decoded_frame(const JobRequest& req, FrameSource& source) {
  cv::Mat bgr;
  if (!source.read(req.to, bgr) || bgr.empty())
    throw std::runtime_error("frame " + std::to_string(req.to) + " cannot be decoded");
  return bgr;
}

// The request's free units under the session's σ.
ShapeBasis request_basis(const JobRequest& req) {
  ShapeBasis basis(*req.model, req.settings.free_units);
  basis.set_shape_parameters(req.sigma);
  return basis;
}

}  // namespace

// The start of `candide track --detect` (adapt/detected_start.h): dlib's 68 landmarks fitted
// when its model file is there, else the mean shape in the Haar box; σ stays the project's.
// Off the UI thread, as a detector over a whole frame takes long enough to be seen.
std::string BackgroundJob::detect_one(const JobRequest& req, FrameSource& source) {
  const cv::Mat bgr = decoded_frame(req, source);
  const ShapeBasis basis = request_basis(req);
  std::string why;
  const auto found = detect_fit(basis, bgr, resolve_detector(DetectorChoice::automatic), false, &why);
  if (!found) return "found no face (" + why + ")";
  FrameRecord rec;
  rec.frame = req.to;
  rec.b = fit_to_parameters(found->fit, basis);
  rec.status = FrameStatus::adapted;
  rec.source = found->source;
  rec.error = std::numeric_limits<double>::quiet_NaN();
  // The start frame's review distance, as `candide track` records it: the fit against the
  // 68 points it was made from (the detector gives the same points on the same frame).
  std::string review;
  if (found->ibug68.cols() == kIbug68Count) {
    rec.review = review_distance(record_vertices(rec, basis), found->ibug68);
    char text[120];
    std::snprintf(text, sizeof text, "; %.3f outer-eye-corner distances from the landmark detector's points%s", rec.review,
                  flagged_for_review(rec) ? ", flagged for review" : "");
    review = text;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  results_.push_back(std::move(rec));
  done_ = 1;
  return "found the face at " + std::to_string(found->box.x) + "," + std::to_string(found->box.y) + " (" +
         std::to_string(found->box.width) + " px wide, " + to_string(found->source) + review + ")";
}

// The review check of `candide track` (track/review_check.h) on one frame, on demand: the
// detector's 68 points against the fit's mesh at the same iBUG points, in outer-eye-corner
// distances. Off the UI thread, as the detector takes a good fraction of a second.
std::string BackgroundJob::review_one(const JobRequest& req, FrameSource& source) {
  if (req.start.b.size() == 0) throw std::runtime_error("frame " + std::to_string(req.to) + " has no fit to check");
  const cv::Mat bgr = decoded_frame(req, source);
  const ShapeBasis basis = request_basis(req);
  std::string why;
  const auto d = review_frame(to_gray(bgr), record_vertices(req.start, basis), &why);
  if (cancel_.requested()) throw std::runtime_error("cancelled");
  if (!d) return "found no face (" + why + ")";
  FrameRecord rec;
  rec.frame = req.to;
  rec.b = req.start.b;  // the fit the distance is of: the UI keeps it only for that fit
  rec.review = *d;
  std::lock_guard<std::mutex> lock(mutex_);
  results_.push_back(std::move(rec));
  done_ = 1;
  return "checked";
}

// "Adapt this frame", through the engine calls `candide track` makes: the accepted frames
// gathered around the start, the models trained on them unless trained models were given,
// one TrackingSetup, then the one-frame form of the propagation's adaptation.
std::string BackgroundJob::adapt_one(const JobRequest& req, FrameSource& source, TrackingModels& models) {
  cv::Mat bgr;
  if (!source.read(req.from, bgr)) throw std::runtime_error("frame " + std::to_string(req.from) + " cannot be decoded");
  const cv::Mat start_gray = to_gray(bgr);
  const AcceptedFrames accepted = gather_accepted_frames(source, req.from, start_gray, req.start.b, req.key_frames);
  if (req.trained) {
    models.texture = req.trained->texture;
    models.gradient = req.trained->gradient;
  }
  train_if_untrained(models, accepted);
  if (cancel_.requested()) throw std::runtime_error("cancelled");
  TrackingSetup setup(models, accepted);
  if (!source.read(req.to, bgr)) throw std::runtime_error("frame " + std::to_string(req.to) + " cannot be decoded");
  std::optional<FrameRecord> rec = setup.adapt_one(req.to, to_gray(bgr), start_gray, req.start.b, &cancel_);
  if (!rec) throw std::runtime_error("cancelled");
  const std::string outcome = std::to_string(rec->evaluations) + " evaluations";
  std::lock_guard<std::mutex> lock(mutex_);
  results_.push_back(std::move(*rec));
  done_ = 1;
  return outcome;
}

// A propagation is the engine's run over the fits already there (track/propagation_over_fits.h),
// the one `candide eval --annotate` measures: the checked track of `candide track` from the
// start's fit, each frame then keeping the better of its earlier fit and the run's. Each
// frame is handed to the UI as it comes: a replaced one as its record, a kept one by number.
std::string BackgroundJob::run_propagation(const JobRequest& req, FrameSource& source) {
  PropagationOverFits run;
  run.model = req.model;
  run.source = &source;
  run.from = req.from;
  run.to = req.to;
  run.tracker = req.settings;
  run.sigma = req.sigma;
  run.trained = req.trained;
  run.checks.review_every = kReviewEvery;
  run.checks.stop_on_lost = req.stop_on_lost;
  run.key_frames = req.key_frames;
  // The records the run is weighed against: the range's as the session holds them, the start's.
  std::vector<FrameRecord> frames(std::max(req.from, req.to) + 1);
  for (int f = 0; f < static_cast<int>(frames.size()); ++f) frames[f].frame = f;
  for (const FrameRecord& r : req.range_frames)
    if (r.frame >= 0 && r.frame < static_cast<int>(frames.size())) frames[r.frame] = r;
  frames[req.from] = req.start;
  const OverFitsOutcome merged = propagate_over_fits(
      run, frames,
      [&](const FrameRecord& r, bool kept, const PropagationProgress& p) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (kept) kept_frames_.push_back(r.frame);
        else results_.push_back(r);
        done_ = p.done;
        if (p.frames_per_second > 0) fps_ = p.frames_per_second;
      },
      &cancel_);
  const RecoverySummary& r = merged.track.recovery;
  std::string outcome = r.last.stop_reason;
  if (r.lost > 0 || r.redetected > 0)
    outcome += " (lost " + std::to_string(r.lost) + ", redetected " + std::to_string(r.redetected) + ")";
  // What the review check cost this run, as `candide track` reports it.
  const FrameCheckCounts& counts = merged.track.counts;
  if (counts.reviewed > 0) {
    char text[80];
    std::snprintf(text, sizeof text, "; review checks: %d, %.1f ms each", counts.reviewed, counts.review_ms / counts.reviewed);
    outcome += text;
  }
  return outcome;
}

std::string BackgroundJob::work(JobRequest& req) {
  auto source = open_frame_source(req.media_path);
  if (req.kind == JobKind::detect) return detect_one(req, *source);
  if (req.kind == JobKind::review) return review_one(req, *source);
  if (req.kind == JobKind::propagate) return run_propagation(req, *source);
  TrackingModels models(*req.model, req.settings);
  models.basis.set_shape_parameters(req.sigma);
  if (req.kind == JobKind::train) return run_train(req, *source, models);
  return adapt_one(req, *source, models);
}

}  // namespace candide::gui
