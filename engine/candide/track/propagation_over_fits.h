#pragma once
// A propagation run over frames that may already hold fits, as one engine operation: the GUI's
// Propagate (a run from the current frame over the range the person chose) and the
// re-propagation after a correction (a run forward to the next key frame and one back to the
// previous key frame) both call it, and so does `candide eval --annotate`'s simulated person,
// so the loop it measures is the GUI's, not a copy of it.
//   1. The run: the checked track of `candide track` (track/checked_track.h) from frames[from]'s
//      fit, with the accepted frames gathered around it — that fit and the person's key frames
//      nearest it (track/accepted_frames.h) — the template trained on them unless trained
//      models are given, and the lost rule learnt on them (track/tracking_setup.h). It goes on
//      from its own fits and stops at a key frame, never writing over one.
//   2. The merge: each frame the run fits is weighed against the fit the frame held before the
//      run (track/better_fit.h, the error relative to each run's lost threshold): the better
//      one stays. So a forward run from one key and a backward run from the next leave every
//      frame between them the better of the two fits.
#include <functional>
#include <memory>
#include <vector>

#include "candide/core/frame_record.h"
#include "candide/model/model.h"
#include "candide/track/checked_track.h"
#include "candide/track/frame_source.h"
#include "candide/track/tracking_models.h"
#include "candide/util/cancel.h"

namespace candide {

struct PropagationOverFits {
  const Model* model = nullptr;
  FrameSource* source = nullptr;  // the media; frame `from` must be readable
  int from = 0, to = 0;           // the run goes from `from` to `to`, both included (to < from: backward)
  TrackerSettings tracker;
  Eigen::VectorXd sigma;          // the person's σ, one value per model shape unit
  // Trained from accepted frames (the GUI's "Train from accepted frames"): their texture
  // model and AAM gradient are used instead of a template learnt around `from`.
  std::shared_ptr<const TrackingModels> trained;
  CheckedTrackSettings checks;
  // The person's key frames, anywhere in the media: the run stops at those in its range, and
  // learns from those nearest `from`.
  std::vector<FrameRecord> key_frames;
};

struct OverFitsOutcome {
  CheckedTrack track;
  int replaced = 0;      // frames the run's fit replaced
  int kept_earlier = 0;  // frames whose earlier fit was better and stayed
  bool cancelled = false;
};

// Called for every frame the run gives a record, in order: the frame's record after the merge
// and whether that is the earlier fit (kept) rather than the run's.
using OverFitsCallback = std::function<void(const FrameRecord& merged, bool kept_earlier, const PropagationProgress&)>;

// `frames` is indexed by frame number and covers 0 … max(from, to); it holds the fits there now
// (frames[from]'s is the start) and receives the merged ones. Throws InputError when frame
// `from` cannot be read.
OverFitsOutcome propagate_over_fits(const PropagationOverFits& request, std::vector<FrameRecord>& frames,
                                    const OverFitsCallback& on_frame = {}, const CancelToken* cancel = nullptr);

// Where a run from `from` going `step` (+1 forward, −1 backward) ends when it runs to the next
// key frame: the frame before the next fitted key frame in that direction, else the first or
// last frame of `frames` (indexed by frame number, one per frame of the media). Equals `from`
// when there is nothing to run over.
int frame_before_next_key(const std::vector<FrameRecord>& frames, int from, int step);

}  // namespace candide
