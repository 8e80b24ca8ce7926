#include "gui/file_picker.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

namespace candide::gui {

namespace fs = std::filesystem;

struct FilePicker::State {
  std::atomic<bool> done{false};
  std::mutex mutex;
  std::string result;
};

bool FilePicker::available() {
  static const bool found = [] {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::stringstream dirs(path);
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
      std::error_code ec;
      const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "zenity";
      const auto status = fs::status(candidate, ec);
      if (!ec && fs::is_regular_file(status) && (status.permissions() & fs::perms::owner_exec) != fs::perms::none)
        return true;
    }
    return false;
  }();
  return found;
}

namespace {
// Single quotes for /bin/sh: every ' inside becomes '\'' .
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

void FilePicker::open(const std::string& start_dir) {
  if (is_open()) return;
  state_ = std::make_shared<State>();
  std::string command = "zenity --file-selection --title='Open a video, image folder or project' 2>/dev/null";
  if (!start_dir.empty()) command += " --filename=" + shell_quoted(start_dir + "/");
  // Detached: a dialog left open when the tool quits must not hold the exit up.
  std::thread([state = state_, command] {
    std::string out;
    if (FILE* pipe = popen(command.c_str(), "r")) {
      char buffer[512];
      while (size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
      pclose(pipe);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    std::lock_guard<std::mutex> lock(state->mutex);
    state->result = out;
    state->done = true;
  }).detach();
}

bool FilePicker::is_open() const { return state_ && !state_->done; }

std::optional<std::string> FilePicker::take_result() {
  if (!state_ || !state_->done) return std::nullopt;
  std::string r;
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    r = state_->result;
  }
  state_.reset();
  return r;
}

}  // namespace candide::gui
