#pragma once
// A training-set export on a worker thread, so the window keeps drawing while thousands of
// frames and their images are written: the engine's one export path
// (engine/candide/export/training_set.h, what `candide export` runs) over a snapshot of the
// session taken when it starts. The job owns everything it reads (the project, a copy of the
// model), so the session may change meanwhile; progress is two atomics, the outcome a sentence.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "candide/export/training_set.h"
#include "candide/io/project_file.h"
#include "candide/model/model.h"
#include "candide/util/cancel.h"

namespace candide::gui {

struct ExportRequest {
  std::string output;        // the folder the set goes to
  ExportSettings settings;
  std::string project_path;  // names the project in messages (where Ctrl+S writes)
  Project project;           // the session's fitted frames, σ and adapter settings
  Model model;
  std::string model_path, media;
};

class ExportJob {
 public:
  explicit ExportJob(ExportRequest request);
  ~ExportJob();  // cancels and waits: nothing half-written is moved into place
  ExportJob(const ExportJob&) = delete;
  ExportJob& operator=(const ExportJob&) = delete;

  bool finished() const { return finished_.load(); }
  int done() const { return done_.load(); }
  int total() const { return total_.load(); }
  void cancel() { cancel_.request(); }
  bool cancel_requested() const { return cancel_.requested(); }
  // After finished(): what happened, as the status line says it.
  std::string outcome() const;

 private:
  void run();

  ExportRequest request_;
  CancelToken cancel_;
  std::atomic<int> done_{0}, total_{0};
  std::atomic<bool> finished_{false};
  mutable std::mutex mutex_;
  std::string outcome_;
  std::thread thread_;
};

}  // namespace candide::gui
