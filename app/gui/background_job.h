#pragma once
// A background job on a worker thread: a propagation run, the adaptation of one frame
// ("Adapt this frame"), training the tracking models from the key frames, or the face
// start of "Auto-fit" — each on a worker thread, so the UI keeps drawing. The job only
// schedules engine work and hands results over: a propagation is the engine's track call and
// Auto-fit its start call (track/video_track.h, track/track_start.h: what `candide track`
// runs). The worker owns what it
// touches — its own frame source, tracking models, the start frame's record and the key
// frames (never a copy of every record) — and hands each finished frame to the UI thread
// through a mutex-guarded queue; the UI applies them (and so the view can follow). A review
// job hands back the checked frame's record with only its `review` distance filled. Esc sets
// the cancel token; the adapters check it between evaluations.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "gui/job_outcome.h"
#include "gui/previous_fit_scores.h"
#include "candide/core/frame_record.h"
#include "candide/model/model.h"
#include "candide/track/frame_source.h"
#include "candide/track/tracking_models.h"
#include "candide/util/cancel.h"

namespace candide::gui {

enum class JobKind {
  propagate,  // from `from` toward `to`
  adapt,      // frame `to` only, starting from frames[from]'s fit (from == to: its own fit)
  train,      // TrackingModels::train on every key frame; take_trained() afterwards
  detect,     // "Auto-fit": the start of `track --detect` on frame `to` (track/track_start.h)
  review,     // "Check this frame": the review distance of frame `to`'s fit (`start`) to the landmarks
};

struct JobRequest {
  JobKind kind = JobKind::propagate;
  std::string media_path;
  const Model* model = nullptr;  // outlives the job
  TrackerSettings settings;
  Eigen::VectorXd sigma;
  int from = 0, to = 0;             // inclusive; to < from runs backward
  FrameRecord start;                // frame `from`'s record (propagate, adapt)
  // The fitted key frames, in frame order: a propagation stops at them, the template and
  // the lost rule learn from those nearest `from`, training uses them all.
  std::vector<FrameRecord> key_frames;
  // Models trained from accepted frames: when set, their texture model and AAM gradient are
  // used instead of a template learnt around `from`. The worker copies them.
  std::shared_ptr<const TrackingModels> trained;
  // propagate: after a lost frame, re-detect and resume (the default, as `candide track`),
  // or end the run there.
  bool stop_on_lost = false;
  // detect: keep the session's σ (other frames have fits under it) instead of fitting it to
  // the detection, as a track's start fits it.
  bool keep_sigma = false;
  // propagate: the range's frames fitted before the run (not key frames), in frame order;
  // once the run ends their fits are scored on its scale (previous_fit_scores.h).
  std::vector<FrameRecord> previous;
};

class BackgroundJob {
 public:
  explicit BackgroundJob(JobRequest request);
  ~BackgroundJob();  // cancels and joins
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  void cancel() { cancel_.request(); }
  bool finished() const { return finished_.load(); }
  // Frame records finished since the last call, in the order they were made.
  std::vector<FrameRecord> take_results();

  JobKind kind() const { return kind_; }
  // After finished() of a train job: the trained models (null when training failed).
  std::shared_ptr<const TrackingModels> take_trained();
  // After finished() of a detect job that fitted σ: the σ its fit goes with (else empty).
  Eigen::VectorXd take_sigma();

  int from() const { return from_; }
  int to() const { return to_; }
  int done() const { return done_.load(); }
  // A propagation that ended and now scores the range's previous fits on its scale: done()
  // and total() then count those.
  bool scoring_previous() const { return scoring_previous_.load(); }
  int total() const { return scoring_previous_ ? previous_count_ : total_; }
  // After finished() of a propagation: its previous fits' scores (previous_fit_scores.h).
  std::vector<PreviousFitScore> take_previous_scores();
  double frames_per_second() const { return fps_.load(); }
  // After finished(): how it ended, and why ("reached key frame 80", an error).
  JobOutcome outcome() const;

 private:
  void run(JobRequest request);
  // The outcome; throws on failure, and JobCancelled (background_job.cpp) once cancelled.
  JobOutcome work(JobRequest& req);
  JobOutcome run_train(const JobRequest& req, FrameSource& source, TrackingModels& models);
  JobOutcome run_propagation(const JobRequest& req, FrameSource& source);
  JobOutcome adapt_one(const JobRequest& req, FrameSource& source, TrackingModels& models);
  JobOutcome detect_one(const JobRequest& req, FrameSource& source);
  JobOutcome review_one(const JobRequest& req, FrameSource& source);
  void stop_if_cancelled() const;  // throws JobCancelled when Esc was pressed

  const JobKind kind_;
  const int from_, to_, total_;
  const int previous_count_;
  std::atomic<bool> scoring_previous_{false};
  std::vector<PreviousFitScore> previous_scores_;
  CancelToken cancel_;
  std::atomic<bool> finished_{false};
  std::atomic<int> done_{0};
  std::atomic<double> fps_{0};
  mutable std::mutex mutex_;
  std::vector<FrameRecord> results_;
  JobOutcome outcome_;
  std::shared_ptr<const TrackingModels> trained_;
  Eigen::VectorXd sigma_;
  std::thread thread_;
};

}  // namespace candide::gui
