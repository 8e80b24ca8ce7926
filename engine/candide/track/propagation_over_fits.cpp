#include "candide/track/propagation_over_fits.h"

#include "candide/geometry/fit.h"
#include "candide/track/better_fit.h"

namespace candide {

TrackRequest propagation_request(const PropagationFromFit& p) {
  TrackRequest q;
  q.model = p.model;
  q.source = p.source;
  q.start = p.start.frame;
  q.stop = p.to;
  q.sigma = p.sigma;
  ShapeBasis basis(*p.model, p.tracker.free_units);
  basis.set_shape_parameters(p.sigma);
  q.first.choice = StartChoice::given_fit;
  q.first.fit = parameters_to_fit(p.start.b, basis);
  q.first.source = p.start.source;
  q.first.review = false;  // the start frame's record stays the session's
  q.key_frames = p.key_frames;
  q.tracker = p.tracker;
  q.models = ModelSource::from_trained(p.trained);
  q.checks.review_every = kReviewEvery;
  q.checks.stop_on_lost = p.stop_on_lost;
  return q;
}

OverFitsOutcome propagate_over_fits(const PropagationFromFit& p, std::vector<FrameRecord>& frames,
                                    const CancelToken* cancel) {
  OverFitsOutcome out;
  TrackCallbacks callbacks;
  callbacks.on_frame = [&](const FrameRecord& incoming, const ShapeBasis&, const PropagationProgress&) {
    FrameRecord& existing = frames[static_cast<size_t>(incoming.frame)];
    if (keeps_existing_fit(existing, incoming)) ++out.kept_earlier;
    else ++out.replaced, existing = incoming;
  };
  out.report = track_video(propagation_request(p), callbacks, cancel).report;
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
