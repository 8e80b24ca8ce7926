#include "candide/io/project_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "candide/io/output_guard.h"
#include "candide/util/input_error.h"

namespace candide {

std::string ProjectLock::lock_path(const std::string& project_path) {
  return resolve_links(project_path) + ".lock";  // beside the file a symlinked project names
}

ProjectLock::ProjectLock(const std::string& project_path) : path_(lock_path(project_path)) {
  // The lock file may be unlinked by the holder releasing it between our open and our
  // flock; then we hold a lock on a file nobody else sees, so check and retry.
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw InputError("Cannot lock the project '" + project_path + "' (" + path_ + "): " + std::strerror(errno) + ".");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK)
        throw InputError("The project '" + project_path +
                         "' is being written by another run (a track or the GUI); wait for it to finish.");
      throw InputError("Cannot lock the project '" + project_path + "': " + std::strerror(err) + ".");
    }
    struct stat held {}, named {};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev)
      return;
    ::close(fd_);
    fd_ = -1;
  }
  throw InputError("Cannot lock the project '" + project_path + "': its lock file keeps changing.");
}

ProjectLock::~ProjectLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still locked: a waiting writer then retries on a new file
  ::close(fd_);
}

}  // namespace candide
