#include "gui/export_job.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide::gui {

ExportJob::ExportJob(ExportRequest request) : request_(std::move(request)), thread_([this] { run(); }) {}

ExportJob::~ExportJob() {
  cancel_.request();
  if (thread_.joinable()) thread_.join();
}

std::string ExportJob::outcome() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return outcome_;
}

void ExportJob::run() {
  // The export is background work and the window's frames have a deadline: this thread (on
  // Linux a thread has its own nice value) yields the cores to the UI thread whenever both
  // want them, so encoding thousands of images never starves a frame.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 19);
  std::string said;
  try {
    const ExportRequest& r = request_;
    TrainingSetExport set(r.output, r.settings, false, {r.project_path, r.model_path, r.media});
    ExportProgress progress;
    progress.cancel = &cancel_;
    progress.report = [this](int done, int total) {
      total_.store(total);
      done_.store(done);
    };
    total_.store(int(chosen_frames(r.project, r.settings.choice).size()));
    const size_t n = set.add({r.project_path, &r.project, &r.model, r.model_path, r.media}, "", progress);
    if (set.cancelled()) {
      said = "Export cancelled after " + std::to_string(done_.load()) + " of " + std::to_string(total_.load()) +
             " frames; nothing was written to " + r.output + ".";
    } else if (n == 0) {
      said = "No frame has the chosen statuses in the chosen range; nothing was exported.";
    } else {
      set.commit();
      said = "Exported " + counted(n, "frame") + " as " + to_string(r.settings.format) +
             " to " + r.output + " (index.csv lists them).";
    }
  } catch (const std::exception& e) {
    said = std::string("The export was not done: ") + e.what();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    outcome_ = said;
  }
  finished_.store(true);
}

}  // namespace candide::gui
