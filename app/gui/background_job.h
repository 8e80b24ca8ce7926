#pragma once
// A background job on a worker thread: a propagation run, the adaptation of one frame
// ("Adapt this frame"), training the tracking models from the key frames, or the face
// detection of "Auto-fit" — each on a worker thread, so the UI keeps drawing. The job only
// schedules engine work and hands results over: the tracking itself is the engine's
// (track/tracking_setup.h, the same calls `candide track` makes). The worker owns what it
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
  detect,     // "Auto-fit": the face detector on frame `to`, the mean mesh placed on the face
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
  // propagate: the session's records of frames min(from, to) … max(from, to), which the run's
  // fits are weighed against (the better stays: track/propagation_over_fits.h).
  std::vector<FrameRecord> range_frames;
};

class BackgroundJob {
 public:
  explicit BackgroundJob(JobRequest request);
  ~BackgroundJob();  // cancels and joins
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  void cancel() { cancel_.request(); }
  bool finished() const { return finished_.load(); }
  // Frame records finished since the last call, in the order they were made. Of a
  // propagation, only the frames whose fit the run replaced: the frames where an earlier fit
  // was better and stayed come from take_kept_frames().
  std::vector<FrameRecord> take_results();
  std::vector<int> take_kept_frames();

  JobKind kind() const { return kind_; }
  // After finished() of a train job: the trained models (null when training failed).
  std::shared_ptr<const TrackingModels> take_trained();

  int from() const { return from_; }
  int to() const { return to_; }
  int done() const { return done_.load(); }
  int total() const { return total_; }
  double frames_per_second() const { return fps_.load(); }
  // After finished(): why it stopped ("reached key frame 80", "cancelled", an error).
  std::string outcome() const;
  bool was_cancelled() const { return cancel_.requested(); }

 private:
  void run(JobRequest request);
  std::string work(JobRequest& req);  // the outcome; throws on failure
  std::string run_train(const JobRequest& req, FrameSource& source, TrackingModels& models);
  std::string adapt_one(const JobRequest& req, FrameSource& source, TrackingModels& models);
  std::string run_propagation(const JobRequest& req, FrameSource& source);
  std::string detect_one(const JobRequest& req, FrameSource& source);
  std::string review_one(const JobRequest& req, FrameSource& source);

  const JobKind kind_;
  const int from_, to_, total_;
  CancelToken cancel_;
  std::atomic<bool> finished_{false};
  std::atomic<int> done_{0};
  std::atomic<double> fps_{0};
  mutable std::mutex mutex_;
  std::vector<FrameRecord> results_;
  std::vector<int> kept_frames_;
  std::string outcome_;
  std::shared_ptr<const TrackingModels> trained_;
  std::thread thread_;
};

}  // namespace candide::gui
