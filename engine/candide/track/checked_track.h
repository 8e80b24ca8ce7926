#pragma once
// The track `candide track` runs and the GUI's propagation runs, in one place so the two
// never diverge: propagation from `from` toward `to` with the frame checks (the pose-change
// bound and, every `review_every` frames, the landmarks' review distance: track/frame_checks.h)
// and, unless stop_on_lost, re-detection and resumption after a lost frame
// (track/recovering_track.h). A key frame is never written over: the propagation and the
// re-detection both stop at one.
#include <vector>

#include "candide/adapt/detected_start.h"
#include "candide/track/frame_checks.h"
#include "candide/track/recovering_track.h"
#include "candide/track/tracking_setup.h"

namespace candide {

struct CheckedTrackSettings {
  int review_every = 25;      // the review check's period in frames (0: off)
  bool stop_on_lost = false;  // true: a lost frame ends the track (no re-detection)
  bool skip_unreadable = false;
  DetectorChoice detector = DetectorChoice::automatic;  // for the restarts; resolved here
  // frames[from] is a lost frame a resumed run saved (the loss, or a frame of the re-detection
  // after it): the re-detection goes on from the next frame, as the run it resumes would have.
  bool redetect_first = false;
};

struct CheckedTrack {
  RecoverySummary recovery;
  FrameCheckCounts counts;
};

// `setup` must have been made from `models` (its lost rule judges the restarts too).
// `progress` is called for every frame given a record, the lost and redetected ones included.
CheckedTrack run_checked_track(const CheckedTrackSettings& settings, TrackingModels& models, TrackingSetup& setup,
                               FrameSource& source, std::vector<FrameRecord>& frames, int from, int to,
                               const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

}  // namespace candide
