#pragma once
// After a run over frames that were fitted already (a re-propagation), the fits they had
// before, scored on the run's scale: Eq. 4 under the run's texture model, the error each of
// the run's own fits got. Then "did this frame get better" compares like with like (each
// run's error is relative to its own lost threshold, from a template of its own, so two
// runs' stored errors do not).
#include <functional>
#include <vector>

#include "candide/core/frame_record.h"
#include "candide/track/frame_source.h"
#include "candide/track/tracking_models.h"
#include "candide/util/cancel.h"

namespace candide::gui {

struct PreviousFitScore {
  int frame = 0;
  double error = 0;  // Eq. 4 under the run's model; NaN when the frame could not be decoded
};

// The frames of `previous` (fitted records, in frame order) read in order from `source`.
// Stops early when `cancel` is requested; `progress(n)` after each n-th frame.
std::vector<PreviousFitScore> score_previous_fits(const TrackingModels& models, FrameSource& source,
                                                  const std::vector<FrameRecord>& previous, const CancelToken& cancel,
                                                  const std::function<void(int)>& progress);

}  // namespace candide::gui
