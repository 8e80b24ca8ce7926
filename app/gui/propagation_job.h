#pragma once
// A background job on a worker thread: a propagation run, the adaptation of one frame
// ("Adapt this frame"), training the tracking models from the key frames, or the face
// detection of "Auto-fit" — each on a worker thread, so the UI keeps drawing. The
// worker owns everything it touches — its own frame source, tracking models and a copy of
// the frame records — and hands each finished frame to the UI thread through a mutex-guarded
// queue; the UI applies them (and so the view can follow). Esc sets the cancel token; the
// adapters check it between evaluations.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "io/frame_table.h"
#include "model/model.h"
#include "track/frame_source.h"
#include "track/tracking_models.h"
#include "util/cancel.h"

namespace candide::gui {

enum class JobKind {
  propagate,  // from `from` toward `to`
  adapt,      // frame `to` only, starting from frames[from]'s fit (from == to: its own fit)
  train,      // TrackingModels::train on every key frame; take_trained() afterwards
  detect,     // "Auto-fit": the face detector on frame `to`, the mean mesh placed on the face
};

struct PropagationRequest {
  JobKind kind = JobKind::propagate;
  std::string media_path;
  const Model* model = nullptr;  // outlives the job
  TrackerSettings settings;
  Eigen::VectorXd sigma;
  std::vector<FrameRecord> frames;  // a copy of every record
  int from = 0, to = 0;             // inclusive; to < from runs backward
  // Models trained from accepted frames: when set, their texture model and AAM gradient are
  // used instead of a template learnt around `from`. The worker copies them.
  std::shared_ptr<const TrackingModels> trained;
};

class PropagationJob {
 public:
  explicit PropagationJob(PropagationRequest request);
  ~PropagationJob();  // cancels and joins
  PropagationJob(const PropagationJob&) = delete;
  PropagationJob& operator=(const PropagationJob&) = delete;

  void cancel() { cancel_.request(); }
  bool finished() const { return finished_.load(); }
  // Frame records finished since the last call, in the order they were made.
  std::vector<FrameRecord> take_results();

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
  void run(PropagationRequest request);
  std::string work(PropagationRequest& req);  // the outcome; throws on failure
  std::string run_train(const PropagationRequest& req, FrameSource& source, TrackingModels& models);
  std::string adapt_one(const PropagationRequest& req, FrameSource& source, TrackingModels& models,
                        TextureError& scorer, Adapter& adapter, const cv::Mat& start_gray);
  std::string detect_one(const PropagationRequest& req, FrameSource& source);

  const JobKind kind_;
  const int from_, to_, total_;
  CancelToken cancel_;
  std::atomic<bool> finished_{false};
  std::atomic<int> done_{0};
  std::atomic<double> fps_{0};
  mutable std::mutex mutex_;
  std::vector<FrameRecord> results_;
  std::string outcome_;
  std::shared_ptr<const TrackingModels> trained_;
  std::thread thread_;
};

}  // namespace candide::gui
