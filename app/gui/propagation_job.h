#pragma once
// A propagation run on a worker thread, so the UI keeps drawing while adapters work. The
// worker owns everything it touches — its own frame source, tracking models and a copy of
// the frame records — and hands each finished frame to the UI thread through a mutex-guarded
// queue; the UI applies them (and so the view can follow). Esc sets the cancel token; the
// adapters check it between evaluations.
#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "io/frame_table.h"
#include "model/model.h"
#include "track/tracking_models.h"
#include "util/cancel.h"

namespace candide::gui {

struct PropagationRequest {
  std::string media_path;
  const Model* model = nullptr;  // outlives the job
  TrackerSettings settings;
  Eigen::VectorXd sigma;
  std::vector<FrameRecord> frames;  // a copy of every record
  int from = 0, to = 0;             // inclusive; to < from runs backward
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

  const int from_, to_, total_;
  CancelToken cancel_;
  std::atomic<bool> finished_{false};
  std::atomic<int> done_{0};
  std::atomic<double> fps_{0};
  mutable std::mutex mutex_;
  std::vector<FrameRecord> results_;
  std::string outcome_;
  std::thread thread_;
};

}  // namespace candide::gui
