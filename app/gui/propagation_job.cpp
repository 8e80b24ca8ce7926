#include "gui/propagation_job.h"

#include <cstdio>
#include <cstdlib>
#include <limits>

#include "adapt/detected_start.h"
#include "geometry/fit.h"
#include "texture/gray_image.h"
#include "track/propagation.h"

namespace candide::gui {

namespace {
int total_of(const PropagationRequest& r) {
  if (r.kind == JobKind::adapt || r.kind == JobKind::detect) return 1;
  if (r.kind == JobKind::train) {
    int keys = 0;
    for (const auto& f : r.frames) keys += f.status == FrameStatus::key && f.b.size() > 0;
    return keys;
  }
  return std::abs(r.to - r.from);
}
}  // namespace

PropagationJob::PropagationJob(PropagationRequest request)
    : kind_(request.kind), from_(request.from), to_(request.to), total_(total_of(request)) {
  thread_ = std::thread([this, r = std::move(request)]() mutable { run(std::move(r)); });
}

PropagationJob::~PropagationJob() {
  cancel_.request();
  if (thread_.joinable()) thread_.join();
}

std::vector<FrameRecord> PropagationJob::take_results() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<FrameRecord> out;
  out.swap(results_);
  return out;
}

std::shared_ptr<const TrackingModels> PropagationJob::take_trained() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::move(trained_);
}

// Every key frame decoded (one at a time, so Esc is heard between them), then trained.
std::string PropagationJob::run_train(const PropagationRequest& req, FrameSource& source, TrackingModels& models) {
  std::vector<cv::Mat> grays;
  std::vector<Eigen::VectorXd> fits;
  for (const auto& r : req.frames) {
    if (r.status != FrameStatus::key || r.b.size() == 0) continue;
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

std::string PropagationJob::outcome() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return outcome_;
}

void PropagationJob::run(PropagationRequest req) {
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

// One frame, as propagate() adapts each: from the neighbour's fit, Eq. 7's reference the
// reconstruction there, scored with Eq. 4 whatever the adapter minimised.
std::string PropagationJob::adapt_one(const PropagationRequest& req, FrameSource& source, TrackingModels& models,
                                      TextureError& scorer, Adapter& adapter, const cv::Mat& start_gray) {
  cv::Mat bgr;
  if (!source.read(req.to, bgr)) throw std::runtime_error("frame " + std::to_string(req.to) + " cannot be decoded");
  const cv::Mat gray = to_gray(bgr);
  const Eigen::VectorXd& start = req.frames[req.from].b;
  Eigen::VectorXf x, xhat;
  scorer.set_frame(start_gray);
  scorer.texture(start, x);
  models.texture.reconstruct(x, xhat);
  AdaptInput in;
  in.gray = &gray;
  in.previous_gray = &start_gray;
  in.start = start;
  in.previous_reconstruction = &xhat;
  const AdaptResult r = adapter.adapt(in, &cancel_);
  if (r.status == AdaptStatus::cancelled) throw std::runtime_error("cancelled");
  FrameRecord rec = req.frames[req.to];
  rec.frame = req.to;
  rec.b = r.b;
  rec.status = FrameStatus::adapted;
  rec.source = adapter.name();
  rec.evaluations = r.evaluations;
  rec.ms = r.ms;
  scorer.set_frame(gray);
  scorer.texture(r.b, x);
  models.texture.reconstruct(x, xhat);
  rec.error = (x - xhat).squaredNorm();
  rec.landmarks = project_parameters(r.b, models.basis);
  std::lock_guard<std::mutex> lock(mutex_);
  results_.push_back(std::move(rec));
  done_ = 1;
  return std::to_string(r.evaluations) + " evaluations";
}

// The start of `candide track --detect` (adapt/detected_start.h): dlib's 68 landmarks fitted
// when its model file is there, else the mean shape in the Haar box; σ stays the project's.
// Off the UI thread, as a detector over a whole frame takes long enough to be seen.
std::string PropagationJob::detect_one(const PropagationRequest& req, FrameSource& source) {
  cv::Mat bgr;
  if (!source.read(req.to, bgr) || bgr.empty())
    throw std::runtime_error("frame " + std::to_string(req.to) + " cannot be decoded");
  ShapeBasis basis(*req.model, req.settings.free_units);
  basis.set_shape_parameters(req.sigma);
  std::string why;
  const auto found = detect_fit(basis, bgr, resolve_detector(DetectorChoice::automatic), false, &why);
  if (!found) return "found no face (" + why + ")";
  FrameRecord rec;
  rec.frame = req.to;
  rec.b = fit_to_parameters(found->fit, basis);
  rec.status = FrameStatus::adapted;
  rec.source = found->source;
  rec.error = std::numeric_limits<double>::quiet_NaN();
  rec.landmarks = project_parameters(rec.b, basis);
  std::lock_guard<std::mutex> lock(mutex_);
  results_.push_back(std::move(rec));
  done_ = 1;
  return "found the face at " + std::to_string(found->box.x) + "," + std::to_string(found->box.y) + " (" +
         std::to_string(found->box.width) + " px wide, " + found->source + ")";
}

std::string PropagationJob::work(PropagationRequest& req) {
  auto source = open_frame_source(req.media_path);
  if (req.kind == JobKind::detect) return detect_one(req, *source);
  TrackingModels models(*req.model, req.settings);
  models.basis.set_shape_parameters(req.sigma);
  if (req.kind == JobKind::train) return run_train(req, *source, models);
  // The template: the person's accepted (key) frames nearest the start, plus the start
  // frame itself, as `candide track` does for a new sequence (the paper's starting point).
  std::vector<cv::Mat> grays;
  std::vector<Eigen::VectorXd> fits;
  auto add = [&](int f) {
    cv::Mat bgr;
    if (source->read(f, bgr)) grays.push_back(to_gray(bgr)), fits.push_back(req.frames[f].b);
  };
  add(req.from);
  if (grays.empty()) throw std::runtime_error("frame " + std::to_string(req.from) + " cannot be decoded");
  for (int d = 1; d < int(req.frames.size()) && grays.size() < 8; ++d)
    for (int f : {req.from - d, req.from + d})
      if (f >= 0 && f < int(req.frames.size()) && req.frames[f].status == FrameStatus::key && req.frames[f].b.size())
        add(f);
  if (req.trained) {
    models.texture = req.trained->texture;
    models.gradient = req.trained->gradient;
  } else {
    models.train(grays, fits, 8);
  }
  if (cancel_.requested()) throw std::runtime_error("cancelled");
  TextureError scorer(models.basis, models.image, models.texture);
  TextureError adapter_error(models.basis, models.image, models.texture);
  auto adapter = models.make_adapter(adapter_error);
  if (req.kind == JobKind::adapt) return adapt_one(req, *source, models, scorer, *adapter, grays.front());
  const LostRule lost = LostRule::from_accepted(scorer, grays, fits);
  PropagationContext ctx{*source, *adapter, scorer, lost};
  auto& frames = req.frames;
  const PropagationSummary s = propagate(
      ctx, frames, req.from, req.to,
      [&](const PropagationProgress& p) {
        std::lock_guard<std::mutex> lock(mutex_);
        results_.push_back(frames[p.frame]);
        done_ = p.done;
        fps_ = p.frames_per_second;
      },
      &cancel_);
  // A lost frame ends the run without a progress call: hand it over too.
  if (s.lost_frame >= 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    results_.push_back(frames[s.lost_frame]);
    done_ = s.adapted;
  }
  return s.stop_reason;
}

}  // namespace candide::gui
