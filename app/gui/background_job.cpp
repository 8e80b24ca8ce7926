#include "gui/background_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "candide/geometry/fit.h"
#include "candide/geometry/record_vertices.h"
#include "candide/texture/gray_image.h"
#include "candide/track/propagation_over_fits.h"
#include "candide/track/review_check.h"
#include "candide/track/tracking_setup.h"
#include "candide/track/video_track.h"
#include "candide/util/text.h"

namespace candide::gui {

namespace {
// How a job's work stops once cancelled: caught in run(), the outcome's kind is cancelled.
struct JobCancelled {};

int total_of(const JobRequest& r) {
  if (r.kind == JobKind::adapt || r.kind == JobKind::detect || r.kind == JobKind::review) return 1;
  if (r.kind == JobKind::train) return static_cast<int>(r.key_frames.size());
  return std::abs(r.to - r.from);
}
}  // namespace

BackgroundJob::BackgroundJob(JobRequest request)
    : kind_(request.kind),
      from_(request.from),
      to_(request.to),
      total_(total_of(request)),
      previous_count_(static_cast<int>(request.previous.size())) {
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

std::vector<PreviousFitScore> BackgroundJob::take_previous_scores() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::move(previous_scores_);
}

std::shared_ptr<const TrackingModels> BackgroundJob::take_trained() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::move(trained_);
}

Eigen::VectorXd BackgroundJob::take_sigma() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::move(sigma_);
}

void BackgroundJob::stop_if_cancelled() const {
  if (cancel_.requested()) throw JobCancelled{};
}

// Every key frame decoded (one at a time, so Esc is heard between them), then trained.
JobOutcome BackgroundJob::run_train(const JobRequest& req, FrameSource& source, TrackingModels& models) {
  std::vector<cv::Mat> grays;
  std::vector<Eigen::VectorXd> fits;
  for (const auto& r : req.key_frames) {
    stop_if_cancelled();
    cv::Mat bgr;
    if (!source.read(r.frame, bgr)) continue;
    grays.push_back(to_gray(bgr));
    fits.push_back(r.b);
    done_ = static_cast<int>(grays.size());
  }
  if (grays.empty()) throw std::runtime_error("no key frame could be decoded");
  models.train(grays, fits);
  stop_if_cancelled();
  char variance[32];
  std::snprintf(variance, sizeof variance, "%.1f%%", 100.0 * models.texture.variance_kept());
  const std::string text = "trained on " + counted(long(grays.size()), "key frame") + ": " +
                           counted(models.texture.mode_count(), "texture mode") + ", " + variance + " variance kept";
  auto trained = std::make_shared<TrackingModels>(std::move(models));
  std::lock_guard<std::mutex> lock(mutex_);
  trained_ = std::move(trained);
  return JobOutcome::done(text);
}

JobOutcome BackgroundJob::outcome() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return outcome_;
}

void BackgroundJob::run(JobRequest req) {
  JobOutcome outcome;
  try {
    outcome = work(req);
  } catch (const JobCancelled&) {
    outcome = JobOutcome::cancelled();
  } catch (const std::exception& e) {
    // An engine call stopped by the cancel token may end in an exception of its own.
    outcome = cancel_.requested() ? JobOutcome::cancelled() : JobOutcome::failed(e.what());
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

// "Auto-fit": the start `candide track --detect` makes on a frame (track/track_start.h), the
// same call, so the same frame gives the same fit and σ (the landmark detector's 68 points
// fitted, the Haar box when its model file is missing; refined by the trained models, when
// there are, as `track --model-dir` refines it). σ is fitted as a track's start fits it, unless
// the request keeps the session's. Off the UI thread, as a detector over a whole frame takes
// long enough to be seen.
JobOutcome BackgroundJob::detect_one(const JobRequest& req, FrameSource& source) {
  const cv::Mat bgr = decoded_frame(req, source);
  TrackingModels models(*req.model, req.settings);
  models.basis.set_shape_parameters(req.sigma);
  StartRequest request;
  request.shape = req.keep_sigma ? ShapeMode::fixed : ShapeMode::fit;
  TrackStart start;
  try {
    start = make_track_start(request, bgr, req.to, models, ModelSource::from_trained(req.trained), &source);
  } catch (const NoFaceFound& e) {
    return JobOutcome::no_face(e.why);
  }
  FrameRecord rec;
  rec.frame = req.to;
  rec.b = start.b;
  rec.status = start.status;
  rec.source = start.source;
  rec.evaluations = start.refined ? start.refinement.evaluations : 0;
  rec.error = std::numeric_limits<double>::quiet_NaN();
  rec.review = start.review;
  std::string review;
  if (!std::isnan(rec.review)) {
    char text[120];
    std::snprintf(text, sizeof text, "; %.3f outer-eye-corner distances from the landmark detector's points%s", rec.review,
                  flagged_for_review(rec) ? ", flagged for review" : "");
    review = text;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  results_.push_back(std::move(rec));
  if (!req.keep_sigma) sigma_ = models.basis.shape_parameters();
  done_ = 1;
  return JobOutcome::done("found the face at " + std::to_string(start.box.x) + "," + std::to_string(start.box.y) + " (" +
                           std::to_string(start.box.width) + " px wide, " + to_string(start.source) + review + ")");
}

// The review check of `candide track` (track/review_check.h) on one frame, on demand: the
// detector's 68 points against the fit's mesh at the same iBUG points, in outer-eye-corner
// distances. Off the UI thread, as the detector takes a good fraction of a second.
JobOutcome BackgroundJob::review_one(const JobRequest& req, FrameSource& source) {
  if (req.start.b.size() == 0) throw std::runtime_error("frame " + std::to_string(req.to) + " has no fit to check");
  const cv::Mat bgr = decoded_frame(req, source);
  const ShapeBasis basis = request_basis(req);
  std::string why;
  const auto d = review_frame(to_gray(bgr), record_vertices(req.start, basis), &why);
  stop_if_cancelled();
  if (!d) return JobOutcome::no_face(why);
  FrameRecord rec;
  rec.frame = req.to;
  rec.b = req.start.b;  // the fit the distance is of: the UI keeps it only for that fit
  rec.review = *d;
  std::lock_guard<std::mutex> lock(mutex_);
  results_.push_back(std::move(rec));
  done_ = 1;
  return JobOutcome::done("checked");
}

// "Adapt this frame": the models readied and set up as the track call readies them (the
// accepted frames gathered around the fit adapted from, the template trained on them unless
// trained models were given), then the one-frame form of the propagation's adaptation.
JobOutcome BackgroundJob::adapt_one(const JobRequest& req, FrameSource& source, TrackingModels& models) {
  cv::Mat bgr;
  if (!source.read(req.from, bgr)) throw std::runtime_error("frame " + std::to_string(req.from) + " cannot be decoded");
  const cv::Mat start_gray = to_gray(bgr);
  const AcceptedFrames accepted = gather_accepted_frames(source, req.from, start_gray, req.start.b, req.key_frames);
  ready_models(models, ModelSource::from_trained(req.trained));
  train_if_untrained(models, accepted);
  stop_if_cancelled();
  TrackingSetup setup(models, accepted);
  if (!source.read(req.to, bgr)) throw std::runtime_error("frame " + std::to_string(req.to) + " cannot be decoded");
  std::optional<FrameRecord> rec = setup.adapt_one(req.to, to_gray(bgr), start_gray, req.start.b, &cancel_);
  if (!rec) throw JobCancelled{};
  const std::string outcome = std::to_string(rec->evaluations) + " evaluations";
  std::lock_guard<std::mutex> lock(mutex_);
  results_.push_back(std::move(*rec));
  done_ = 1;
  return JobOutcome::done(outcome);
}

// A propagation is the engine's track call (track/video_track.h) from the frame's fit, as
// given, with the person's key frames and the models trained from them, if any: the same
// accepted frames, checks, lost decisions and restarts as `candide track`. Each frame's record
// is handed to the UI as it comes.
JobOutcome BackgroundJob::run_propagation(const JobRequest& req, FrameSource& source) {
  // The request `candide eval --annotate` sends too (track/propagation_over_fits.h).
  PropagationFromFit run;
  run.model = req.model;
  run.source = &source;
  run.start = req.start;
  run.start.frame = req.from;
  run.to = req.to;
  run.tracker = req.settings;
  run.sigma = req.sigma;
  run.key_frames = req.key_frames;
  run.trained = req.trained;
  run.stop_on_lost = req.stop_on_lost;
  const TrackRequest q = propagation_request(run);
  TrackCallbacks callbacks;
  callbacks.on_frame = [&](const FrameRecord& r, const ShapeBasis&, const PropagationProgress& p) {
    std::lock_guard<std::mutex> lock(mutex_);
    results_.push_back(r);
    done_ = p.done;
    if (p.frames_per_second > 0) fps_ = p.frames_per_second;
  };
  const TrackResult track = track_video(q, callbacks, &cancel_);
  const TrackReport& r = track.report;
  std::string outcome = r.stop_reason;
  if (r.lost > 0 || r.redetected > 0)
    outcome += " (lost " + std::to_string(r.lost) + ", redetected " + std::to_string(r.redetected) + ")";
  // What the review check cost this run, as `candide track` reports it.
  if (r.reviewed > 0) {
    char text[80];
    std::snprintf(text, sizeof text, "; review checks: %d, %.1f ms each", r.reviewed, r.review_ms);
    outcome += text;
  }
  if (!req.previous.empty() && track.models && !cancel_.requested()) {
    // The fits the range had before, on this run's scale: the models the track ran with.
    done_ = 0;
    scoring_previous_ = true;
    std::vector<PreviousFitScore> scores =
        score_previous_fits(*track.models, source, req.previous, cancel_, [&](int n) { done_ = n; });
    std::lock_guard<std::mutex> lock(mutex_);
    previous_scores_ = std::move(scores);
  }
  // A cancelled run hands back what it fitted, and the counts above with it.
  return {cancel_.requested() ? JobOutcome::Kind::cancelled : JobOutcome::Kind::done, outcome};
}

JobOutcome BackgroundJob::work(JobRequest& req) {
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
