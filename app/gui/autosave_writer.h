#pragma once
// The autosave's file writing, off the UI thread: the UI thread hands over a snapshot (a
// Project, already a copy of the session), a worker thread turns it into JSON and writes it
// atomically under the rules of project_safekeeping.h. One write at a time; a snapshot
// submitted while one is being written waits, replacing any older one still waiting.
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "candide/io/project_file.h"

namespace candide::gui {

class AutosaveWriter {
 public:
  struct Outcome {
    std::string requested, written;  // where it was asked to go, where it went
    std::string error;               // empty when written
    int frames = 0;
  };

  AutosaveWriter();
  ~AutosaveWriter();  // writes what is still waiting, then stops
  AutosaveWriter(const AutosaveWriter&) = delete;
  AutosaveWriter& operator=(const AutosaveWriter&) = delete;

  void submit(std::string path, Project project, int session_began_with);
  bool idle() const;
  void wait_idle();
  std::optional<Outcome> take_outcome();  // the latest finished write's, once

 private:
  void run();
  struct Job {
    std::string path;
    Project project;
    int began_with = 0;
  };
  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::optional<Job> waiting_;
  bool writing_ = false, stop_ = false;
  std::optional<Outcome> outcome_;
  std::thread worker_;
};

}  // namespace candide::gui
