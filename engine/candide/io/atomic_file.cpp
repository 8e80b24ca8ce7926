#include "candide/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "candide/io/output_guard.h"
#include "candide/util/input_error.h"

namespace candide {

namespace {

// A device or FIFO (e.g. /dev/null) cannot be replaced by a rename without destroying it:
// it is written in place, and a device that cannot sync (EINVAL) is not an error.
void write_plainly(const std::string& path, const std::string& shown, const std::string& content, int flags = 0,
                   bool sync = true) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | flags, 0644);
  if (fd < 0) throw InputError("Cannot write '" + shown + "': " + std::strerror(errno) + ".");
  for (size_t done = 0; done < content.size();) {
    ssize_t w = ::write(fd, content.data() + done, content.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      int err = errno;
      ::close(fd);
      throw InputError("Cannot write '" + shown + "': " + std::strerror(err) + ".");
    }
    done += static_cast<size_t>(w);
  }
  if ((sync && ::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) || ::close(fd) != 0)
    throw InputError("Cannot write '" + shown + "': " + std::strerror(errno) + ".");
}

}  // namespace

void write_file_checked(const std::string& path, const std::string& content) {
  write_plainly(path, path, content, O_CREAT | O_TRUNC, /*sync=*/false);
}

void write_file_atomically(const std::string& shown_path, const std::string& content, bool keep_backup) {
  namespace fs = std::filesystem;
  // Through a symbolic link to the file it names: the link stays, its target is replaced.
  const std::string path = resolve_links(shown_path);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))
    return write_plainly(path, shown_path, content);
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  const std::string temp = (dir / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()))).string();
  int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError("Cannot write '" + shown_path + "': " + std::strerror(errno) + ".");
  size_t done = 0;
  while (done < content.size()) {
    ssize_t w = ::write(fd, content.data() + done, content.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      int err = errno;
      ::close(fd);
      ::unlink(temp.c_str());
      throw InputError("Cannot write '" + shown_path + "': " + std::strerror(err) + ".");
    }
    done += static_cast<size_t>(w);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    int err = errno;
    ::unlink(temp.c_str());
    throw InputError("Cannot write '" + shown_path + "': " + std::strerror(err) + ".");
  }
  std::error_code ec;
  if (keep_backup && fs::exists(target, ec)) {
    // A hard link keeps the old version under .bak without a moment where `path` is missing.
    const std::string bak = path + ".bak";
    fs::remove(bak, ec);
    fs::create_hard_link(target, bak, ec);
    if (ec) fs::copy_file(target, bak, fs::copy_options::overwrite_existing, ec);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    int err = errno;
    ::unlink(temp.c_str());
    throw InputError("Cannot write '" + shown_path + "': " + std::strerror(err) + ".");
  }
  int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);  // make the rename itself durable
    ::close(dfd);
  }
}

std::string read_text_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError("The " + what + " '" + path + "' is a folder, not a file.");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("Cannot open the " + what + " '" + path + "'.");
  // One read into a string of the file's size: a stringstream copy of a 50 MB project
  // took more time than parsing it (tests/bench/project_bench.cpp). Reads on to the end
  // whatever the size said, for files that grow or report no size.
  std::string text;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size > 0) {
    text.resize(static_cast<size_t>(size));
    in.read(text.data(), size);
    text.resize(static_cast<size_t>(in.gcount()));
  }
  in.clear();
  char chunk[65536];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) text.append(chunk, static_cast<size_t>(in.gcount()));
  return text;
}

}  // namespace candide
