#include "candide/io/staged_output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "candide/util/input_error.h"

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

// Throws when `folder`, which a commit is about to replace whole, holds one of `inputs`
// (by device and inode), since replacing it would delete that input.
void refuse_folder_holding_inputs(const fs::path& folder, const std::vector<std::string>& inputs, const std::string& what) {
  std::vector<std::pair<struct stat, std::string>> ins;
  for (const std::string& in : inputs) {
    struct stat s {};
    if (!in.empty() && ::stat(in.c_str(), &s) == 0) ins.push_back({s, in});
  }
  if (ins.empty()) return;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    struct stat s {};
    if (::lstat(it->path().c_str(), &s) != 0) continue;
    for (const auto& [in, name] : ins)
      if (in.st_dev == s.st_dev && in.st_ino == s.st_ino)
        throw InputError("The output '" + folder.string() + "' (" + what + ") holds the input '" + name +
                         "', which replacing the folder would delete; choose another folder.");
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

void StagedOutput::commit(const std::vector<std::string>& inputs, const std::string& what) {
  std::error_code ec;
  try {
    // Where each staged piece goes, every place checked before the first rename, so a
    // refusal leaves the target as it was.
    check_output(target_, inputs, what, kind_);
    std::vector<std::pair<fs::path, fs::path>> moves;  // staged entry → its place
    const fs::path staged = kind_ == OutputKind::folder ? fs::path(stage_).parent_path() : fs::path(stage_);
    const bool into_existing = kind_ == OutputKind::folder && fs::exists(target_, ec);
    if (into_existing) {
      for (const auto& e : fs::directory_iterator(staged, ec)) {
        const fs::path to = fs::path(target_) / e.path().filename();
        if (e.is_directory()) {
          const fs::path real = check_output(to.string(), inputs, what, OutputKind::folder).path;
          if (fs::is_directory(real)) refuse_folder_holding_inputs(real, inputs, what);
          moves.push_back({e.path(), real});
        } else {
          moves.push_back({e.path(), check_output(to.string(), inputs, what, OutputKind::file).path});
        }
      }
      if (ec) throw InputError("Cannot write the folder '" + shown_ + "': " + ec.message() + ".");
    }
    if (kind_ == OutputKind::file) {
      sync_file(stage_, shown_);
      if (::rename(stage_.c_str(), target_.c_str()) != 0)
        throw InputError("Cannot write '" + shown_ + "': " + std::strerror(errno) + ".");
      sync_dir(fs::path(target_).parent_path());
    } else {
      for (const auto& e : fs::recursive_directory_iterator(stage_, ec))
        if (e.is_regular_file()) sync_file(e.path().string(), shown_);
      if (ec) throw InputError("Cannot write the folder '" + shown_ + "': " + ec.message() + ".");
      if (!into_existing) {
        // A new folder appears whole, in one rename.
        if (::rename(staged.c_str(), target_.c_str()) != 0)
          throw InputError("Cannot write the folder '" + shown_ + "': " + std::strerror(errno) + ".");
      } else {
        // Into an existing folder: entry by entry, each rename replacing the old entry whole
        // (a sub-folder is swapped in, then the old one removed).
        for (const auto& [from, to] : moves) {
          if (fs::is_directory(from) && fs::is_directory(to)) {
            const fs::path old = to.parent_path() / ("." + to.filename().string() + ".old" + unique_suffix());
            fs::rename(to, old, ec);
            if (!ec) fs::rename(from, to, ec);
            std::error_code ignored;
            fs::remove_all(old, ignored);
          } else {
            fs::rename(from, to, ec);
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
