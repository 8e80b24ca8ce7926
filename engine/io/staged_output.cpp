#include "io/staged_output.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "util/input_error.h"

namespace candide {

namespace fs = std::filesystem;

namespace {

std::string unique_suffix() {
  static std::atomic<int> counter{0};
  return std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

void sync_dir(const fs::path& dir) {
  int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

void sync_file(const std::string& path, const std::string& shown) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError("Cannot write '" + shown + "': " + std::strerror(errno) + ".");
  const bool ok = ::fsync(fd) == 0;
  const int err = errno;
  ::close(fd);
  if (!ok) throw InputError("Cannot write '" + shown + "': " + std::strerror(err) + ".");
}

StagedOutput::StagedOutput(const std::string& target, OutputKind kind) : shown_(target), kind_(kind) {
  fs::path t = fs::path(resolve_links(target)).lexically_normal();
  if (t.filename().empty()) t = t.parent_path();  // "DIR/" names the folder DIR
  target_ = t.string();
  fs::path dir = t.parent_path();
  std::error_code ec;
  if (!dir.empty()) fs::create_directories(dir, ec);
  if (ec) throw InputError("Cannot create the folder '" + dir.string() + "' for '" + shown_ + "': " + ec.message() + ".");
  const std::string name = "." + t.stem().string() + ".part" + unique_suffix();
  if (kind == OutputKind::folder) {
    stage_ = ((dir.empty() ? fs::path(".") : dir) / name).string() + "/";
    fs::create_directory(stage_, ec);
    if (ec) throw InputError("Cannot write the folder '" + shown_ + "': " + ec.message() + ".");
  } else {
    stage_ = ((dir.empty() ? fs::path(".") : dir) / (name + t.extension().string())).string();
  }
}

StagedOutput::~StagedOutput() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(stage_, ec);
}

void StagedOutput::commit() {
  std::error_code ec;
  try {
    if (kind_ == OutputKind::file) {
      sync_file(stage_, shown_);
      if (::rename(stage_.c_str(), target_.c_str()) != 0)
        throw InputError("Cannot write '" + shown_ + "': " + std::strerror(errno) + ".");
      sync_dir(fs::path(target_).parent_path());
    } else {
      for (const auto& e : fs::recursive_directory_iterator(stage_, ec))
        if (e.is_regular_file()) sync_file(e.path().string(), shown_);
      if (ec) throw InputError("Cannot write the folder '" + shown_ + "': " + ec.message() + ".");
      const fs::path staged = fs::path(stage_).parent_path();  // without the trailing '/'
      if (!fs::exists(target_, ec)) {
        // A new folder appears whole, in one rename.
        if (::rename(staged.c_str(), target_.c_str()) != 0)
          throw InputError("Cannot write the folder '" + shown_ + "': " + std::strerror(errno) + ".");
      } else {
        // Into an existing folder: entry by entry, each rename replacing the old entry whole
        // (a sub-folder is swapped in, then the old one removed).
        for (const auto& e : fs::directory_iterator(staged, ec)) {
          const fs::path to = fs::path(target_) / e.path().filename();
          if (e.is_directory() && fs::is_directory(to)) {
            const fs::path old = fs::path(target_) / ("." + e.path().filename().string() + ".old" + unique_suffix());
            fs::rename(to, old, ec);
            if (!ec) fs::rename(e.path(), to, ec);
            std::error_code ignored;
            fs::remove_all(old, ignored);
          } else {
            fs::rename(e.path(), to, ec);
          }
          if (ec) throw InputError("Cannot write '" + to.string() + "': " + ec.message() + ".");
        }
        fs::remove_all(staged, ec);
        sync_dir(target_);
      }
      sync_dir(fs::path(target_).parent_path());
    }
  } catch (...) {
    fs::remove_all(stage_, ec);
    throw;
  }
  committed_ = true;
}

}  // namespace candide
