#include "candide/track/propagation_over_fits.h"

#include <algorithm>

#include "candide/texture/gray_image.h"
#include "candide/track/accepted_frames.h"
#include "candide/track/better_fit.h"
#include "candide/track/tracking_setup.h"
#include "candide/util/input_error.h"

namespace candide {

OverFitsOutcome propagate_over_fits(const PropagationOverFits& request, std::vector<FrameRecord>& frames,
                                    const OverFitsCallback& on_frame, const CancelToken* cancel) {
  OverFitsOutcome out;
  FrameSource& source = *request.source;
  TrackingModels models(*request.model, request.tracker);
  models.basis.set_shape_parameters(request.sigma);
  if (request.trained) {
    models.texture = request.trained->texture;
    models.gradient = request.trained->gradient;
  }
  cv::Mat bgr;
  if (!source.read(request.from, bgr)) throw InputError(frame_read_failure(source, request.from));
  const cv::Mat start_gray = to_gray(bgr);
  const Eigen::VectorXd& start_b = frames[static_cast<size_t>(request.from)].b;
  const AcceptedFrames accepted = gather_accepted_frames(source, request.from, start_gray, start_b, request.key_frames);
  train_if_untrained(models, accepted);
  if (cancelled(cancel)) {
    out.cancelled = true;
    out.track.recovery.last.cancelled = true;
    out.track.recovery.last.stop_reason = "cancelled";
    return out;
  }
  TrackingSetup setup(models, accepted);

  // The run works on its own records (it goes on from its own fits); `frames` keeps the
  // earlier fits until the merge decides. Every key frame is in the run's records, so it
  // stops at those in its range.
  std::vector<FrameRecord> run = frames;
  for (const FrameRecord& k : request.key_frames)
    if (k.frame >= 0 && k.frame < static_cast<int>(run.size())) run[static_cast<size_t>(k.frame)] = k;
  out.track = run_checked_track(
      request.checks, models, setup, source, run, request.from, request.to,
      [&](const PropagationProgress& p) {
        const FrameRecord& incoming = run[static_cast<size_t>(p.frame)];
        FrameRecord& existing = frames[static_cast<size_t>(p.frame)];
        const bool keep = keeps_existing_fit(existing, incoming);
        if (keep) ++out.kept_earlier;
        else ++out.replaced, existing = incoming;
        if (on_frame) on_frame(existing, keep, p);
      },
      cancel);
  out.cancelled = out.track.recovery.last.cancelled;
  return out;
}

int frame_before_next_key(const std::vector<FrameRecord>& frames, int from, int step) {
  const int n = static_cast<int>(frames.size());
  for (int g = from + step; g >= 0 && g < n; g += step)
    if (frames[static_cast<size_t>(g)].status == FrameStatus::key && frames[static_cast<size_t>(g)].b.size() > 0)
      return g - step;
  return step > 0 ? n - 1 : 0;
}

}  // namespace candide
