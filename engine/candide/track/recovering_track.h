#pragma once
// Propagation that recovers from a lost frame: after a lost frame it re-detects on the
// following frames (track/redetector.h) and resumes from the first accepted detection,
// marking the frames between `lost` (with no fit: none is trusted there) and the restart
// `redetected`. It never writes over a key frame: the search stops at one, as the
// propagation does. With stop_on_lost it is the plain propagation (the behaviour before
// recovery existed).
#include <vector>

#include "candide/track/propagation.h"
#include "candide/track/redetector.h"

namespace candide {

struct RecoverySummary {
  PropagationSummary last;  // the last propagation run (its stop reason ends the track)
  int adapted = 0;          // frames given a fit, restarts included
  int lost = 0;             // frames marked lost
  int redetected = 0;       // restarts
  int restarts_failed = 0;  // lost frames after which no detection was accepted to the end
  int skipped = 0;          // of the lost frames, those that could not be read (skip_unreadable)
  double mean_ms = 0, mean_evaluations = 0;  // over the propagated frames
};

// As propagate(), plus `redetector` (null, or stop_on_lost: no recovery). `progress` is
// also called for the lost and redetected frames of a recovery. `redetect_first`: frames[from]
// is lost (a resumed run's last saved frame), so the track starts by re-detecting after it.
RecoverySummary track_with_recovery(PropagationContext& ctx, Redetector* redetector, bool stop_on_lost,
                                    std::vector<FrameRecord>& frames, int from, int to,
                                    const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr,
                                    bool redetect_first = false);

}  // namespace candide
