#include "candide/track/checked_track.h"

#include "candide/adapt/landmark_detector.h"

namespace candide {

CheckedTrack run_checked_track(const CheckedTrackSettings& settings, TrackingModels& models, TrackingSetup& setup,
                               FrameSource& source, std::vector<FrameRecord>& frames, int from, int to,
                               const ProgressCallback& progress, const CancelToken* cancel) {
  CheckedTrack out;
  // The landmark detector gives the review check and the restarts when its model is there;
  // otherwise restarts use the Haar box and only the pose-change bound checks for runaways.
  const DetectorChoice detector = resolve_detector(settings.detector);
  FrameCheckSettings check_settings;
  check_settings.review_every = settings.review_every;
  check_settings.landmarks = shape_predictor_available();
  const FrameCheck check = make_frame_check(check_settings, &out.counts);
  Redetector redetector(models, setup.lost, detector);
  PropagationContext ctx = setup.context(source);
  ctx.check = &check;
  ctx.skip_unreadable = settings.skip_unreadable;
  out.recovery = track_with_recovery(ctx, &redetector, settings.stop_on_lost, frames, from, to, progress, cancel,
                                     settings.redetect_first);
  return out;
}

}  // namespace candide
