#pragma once
// A propagation from a frame's fit over frames that may already hold fits: the GUI's Propagate
// (a run from the current frame over the range the person chose) and the re-propagation after a
// correction (a run forward to the next key frame and one back to the previous key frame).
//   1. The run: propagation_request makes the track_video request (track/video_track.h) both the
//      GUI's job (app/gui/background_job.cpp) and `candide eval --annotate` send — the frame's
//      fit given as the start under the session's σ, the person's key frames, the GUI's review
//      check every kReviewEvery frames — so the run is the GUI's, not a copy of it. It goes on
//      from its own fits and stops at a key frame, never writing over one.
//   2. The merge: each frame the run fits is weighed against the fit it held before the run
//      (track/better_fit.h, the error relative to each run's lost threshold) and the better one
//      stays, as the GUI applies a run's frames (app/gui/job_results.cpp, with its undo step).
//      So a forward run from one key and a backward run from the next leave every frame between
//      them the better of the two fits.
#include <memory>
#include <vector>

#include "candide/core/frame_record.h"
#include "candide/model/model.h"
#include "candide/track/video_track.h"
#include "candide/util/cancel.h"

namespace candide {

struct PropagationFromFit {
  const Model* model = nullptr;
  FrameSource* source = nullptr;  // the media; frame `start.frame` must be readable
  FrameRecord start;              // the fit the run starts from (its frame, b, source)
  int to = 0;                     // the run's last frame (to < start.frame: backward)
  TrackerSettings tracker;        // the adapter and the free units
  Eigen::VectorXd sigma;          // the person's σ, one value per model shape unit
  // The person's key frames, anywhere in the media: the run stops at those in its range and
  // learns from those nearest the start.
  std::vector<FrameRecord> key_frames;
  // Trained from accepted frames (the GUI's "Train"); null: the template learnt around the start.
  std::shared_ptr<const TrackingModels> trained;
  bool stop_on_lost = false;
};

TrackRequest propagation_request(const PropagationFromFit& p);

struct OverFitsOutcome {
  TrackReport report;
  int replaced = 0;      // frames the run's fit replaced
  int kept_earlier = 0;  // frames whose earlier fit was better and stayed
};

// `frames` is indexed by frame number and covers 0 … max(start.frame, to); it holds the fits
// there now and receives the merged ones. Throws InputError when the start frame cannot be read.
OverFitsOutcome propagate_over_fits(const PropagationFromFit& p, std::vector<FrameRecord>& frames,
                                    const CancelToken* cancel = nullptr);

// Where a run from `from` going `step` (+1 forward, −1 backward) ends when it runs to the next
// key frame: the frame before the next fitted key frame in that direction, else the first or
// last frame of `frames` (indexed by frame number, one per frame of the media). Equals `from`
// when there is nothing to run over.
int frame_before_next_key(const std::vector<FrameRecord>& frames, int from, int step);

}  // namespace candide
