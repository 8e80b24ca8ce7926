#pragma once
// One writer per project. `track --project P.json` and the GUI's save hold an advisory lock
// (flock) on P.json.lock beside the project while they read, change and write it; a second
// writer is refused with one sentence instead of both saving and one run's frames being lost.
// The lock file is removed when the lock is released, so nothing is left beside the project.
#include <string>

namespace candide {

class ProjectLock {
 public:
  // Takes the lock or throws InputError naming the project (another process holds it).
  explicit ProjectLock(const std::string& project_path);
  ~ProjectLock();
  ProjectLock(const ProjectLock&) = delete;
  ProjectLock& operator=(const ProjectLock&) = delete;

  static std::string lock_path(const std::string& project_path);

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace candide
