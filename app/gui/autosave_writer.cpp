#include "gui/autosave_writer.h"

#include "gui/project_safekeeping.h"

namespace candide::gui {

AutosaveWriter::AutosaveWriter() : worker_([this] { run(); }) {}

AutosaveWriter::~AutosaveWriter() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void AutosaveWriter::submit(std::string path, Project project, int session_began_with) {
  {
    std::lock_guard lock(mutex_);
    waiting_ = Job{std::move(path), std::move(project), session_began_with};
  }
  wake_.notify_all();
}

bool AutosaveWriter::idle() const {
  std::lock_guard lock(mutex_);
  return !writing_ && !waiting_;
}

void AutosaveWriter::wait_idle() {
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return !writing_ && !waiting_; });
}

std::optional<AutosaveWriter::Outcome> AutosaveWriter::take_outcome() {
  std::lock_guard lock(mutex_);
  std::optional<Outcome> o;
  o.swap(outcome_);
  return o;
}

void AutosaveWriter::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || waiting_; });
    if (!waiting_) return;  // stopping with nothing left to write
    Job job = std::move(*waiting_);
    waiting_.reset();
    writing_ = true;
    lock.unlock();
    Outcome o{job.path, {}, {}, static_cast<int>(job.project.frames.size())};
    try {
      o.written = autosave_project(job.path, job.project, job.began_with);
    } catch (const std::exception& e) {
      o.error = e.what();
    }
    lock.lock();
    writing_ = false;
    outcome_ = std::move(o);
    done_.notify_all();
  }
}

}  // namespace candide::gui
