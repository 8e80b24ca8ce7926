#pragma once
// Tracking a video, as one engine call (engine/README.md, "Tracking"): a request in — the media,
// the frames and their direction, how the start is made, the person's key frames, the tracker
// and the checked track's settings, where the models come from, and, for a run that goes on from
// a saved one, the resume point — and the records and a report out. `candide track`, the GUI's
// propagation and `candide eval` all run this, so what differs between them is in their
// requests, never in another composition of the steps:
//   the start (track/track_start.h) → the models under its σ (track/model_source.h) → the
//   accepted frames: the start and the key frames nearest it (track/accepted_frames.h) → the
//   template trained on them when no model was given, and the lost rule learnt on them
//   (track/tracking_setup.h) → the checked track with recovery (track/checked_track.h).
// A resumed run is the same request with the saved records: its start is the saved start
// frame's fit under the saved σ, so the models, the template and the lost rule are those of the
// run it resumes, and the track goes on from the last saved frame; the report counts the whole
// run's frames.
#include <functional>
#include <memory>
#include <vector>

#include "candide/core/frame_record.h"
#include "candide/model/model.h"
#include "candide/track/checked_track.h"
#include "candide/track/model_source.h"
#include "candide/track/review_check.h"
#include "candide/track/track_start.h"
#include "candide/util/cancel.h"

namespace candide {

// A run of the same request that stopped part-way (killed, cancelled): its records from the start
// frame up to `frame`, the last one it saved, in any order (the start frame's must have a fit).
// `complete`: that run had finished (resume_point said so); nothing is tracked again.
struct TrackResume {
  int frame = -1;  // -1: a fresh run
  bool complete = false;
  std::vector<FrameRecord> records;
};

struct TrackRequest {
  const Model* model = nullptr;
  FrameSource* source = nullptr;  // the media; the start frame must be readable
  int start = 0, stop = 0;        // the track runs from `start` to `stop`, both included (stop < start: backward)
  StartRequest first;             // how the start frame's fit is made
  // The σ the start begins from (a project's, the GUI session's); empty: the mean shape.
  // A landmark start fits σ from it or keeps it, a given fit has its own, a detection
  // measures σ afresh unless its shape is fixed.
  Eigen::VectorXd sigma;
  // The person's fits (status key): the track never passes or overwrites one, and the ones
  // nearest the start are accepted frames.
  std::vector<FrameRecord> key_frames;
  TrackerSettings tracker;
  ModelSource models;
  CheckedTrackSettings checks;
  double review_flag = kReviewFlag;  // review distance above which the report counts a frame flagged
  TrackResume resume;
};

struct TrackReport {
  // Over the whole track, a resumed one's saved frames included (counted from its records).
  int tracked = 0;     // frames given a fit: the start and every frame the track fitted
  int lost = 0, redetected = 0, flagged = 0;
  int unreadable = 0;  // of the lost frames, those skipped as unreadable or of another size
  // This call's: the frames it adapted and the review checks it ran (a resumed run's earlier
  // part was timed by the run that saved it).
  double mean_ms = 0, mean_evaluations = 0;
  int reviewed = 0;
  double review_ms = 0;  // mean time of one review check
  std::string adapter;          // the adapter's name
  std::string stop_reason;
  std::string detector_notice;  // why the Haar box runs instead of the landmarks, if it does
  bool cancelled = false;
};

struct TrackResult {
  // By frame number, 0 … max(start, stop): the track's frames, and the key frames of the request.
  std::vector<FrameRecord> frames;
  Eigen::VectorXd sigma;  // the track's σ (the start's)
  TrackStart start;
  TrackReport report;
  // The models the track ran with (its template trained on the accepted frames, or the ones
  // given), so a caller can score other fits on the track's own scale.
  std::shared_ptr<const TrackingModels> models;
};

struct TrackCallbacks {
  // The start frame's record once it is made, before the track goes on (a resumed run's start
  // was handed over by the run that saved it, so not again). `basis` holds the track's σ.
  std::function<void(const FrameRecord& first, const TrackStart& start, const ShapeBasis& basis)> on_start;
  // Every frame given a record as the track goes (lost and redetected ones included), in order.
  std::function<void(const FrameRecord& record, const ShapeBasis& basis, const PropagationProgress& progress)> on_frame;
};

// Throws NoFaceFound when a detection start finds no face, InputError for bad input (a start
// frame that cannot be read, landmark files that give no face, a model folder that does not
// fit); `cancel` ends the track early, with what was tracked returned.
TrackResult track_video(const TrackRequest& request, const TrackCallbacks& callbacks = {},
                        const CancelToken* cancel = nullptr);

}  // namespace candide
