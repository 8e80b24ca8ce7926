#include "gui/propagation_job.h"

#include <cstdlib>

#include "track/frame_source.h"
#include "track/propagation.h"

namespace candide::gui {

PropagationJob::PropagationJob(PropagationRequest request)
    : from_(request.from), to_(request.to), total_(std::abs(request.to - request.from)) {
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

std::string PropagationJob::outcome() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return outcome_;
}

void PropagationJob::run(PropagationRequest req) {
  std::string outcome;
  try {
    auto source = open_frame_source(req.media_path);
    TrackingModels models(*req.model, req.settings);
    models.basis.set_shape_parameters(req.sigma);
    // The template: the person's accepted (key) frames nearest the start, plus the start
    // frame itself, as `candide track` does for a new sequence (the paper's starting point).
    std::vector<cv::Mat> grays;
    std::vector<Eigen::VectorXd> fits;
    auto add = [&](int f) {
      cv::Mat bgr;
      if (source->read(f, bgr)) grays.push_back(to_gray(bgr)), fits.push_back(req.frames[f].b);
    };
    add(req.from);
    for (int d = 1; d < int(req.frames.size()) && grays.size() < 8; ++d)
      for (int f : {req.from - d, req.from + d})
        if (f >= 0 && f < int(req.frames.size()) && req.frames[f].status == FrameStatus::key && req.frames[f].b.size())
          add(f);
    models.train(grays, fits, 8);
    if (cancel_.requested()) throw std::runtime_error("cancelled");
    TextureError scorer(models.basis, models.image, models.texture);
    TextureError adapter_error(models.basis, models.image, models.texture);
    auto adapter = models.make_adapter(adapter_error);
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
    outcome = s.stop_reason;
  } catch (const std::exception& e) {
    outcome = cancel_.requested() ? "cancelled" : std::string("failed: ") + e.what();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    outcome_ = outcome;
  }
  finished_ = true;
}

}  // namespace candide::gui
