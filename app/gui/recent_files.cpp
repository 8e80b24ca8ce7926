#include "gui/recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "candide/io/atomic_file.h"
#include "candide/util/input_error.h"

namespace candide::gui {

namespace fs = std::filesystem;

std::string RecentFiles::default_path() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  fs::path base;
  if (xdg && *xdg) {
    base = xdg;
  } else if (const char* home = std::getenv("HOME"); home && *home) {
    base = fs::path(home) / ".config";
  } else {
    return {};
  }
  return (base / "candide-studio" / "recent.json").string();
}

RecentFiles::RecentFiles(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  if (path_.empty() || !fs::exists(path_, ec)) return;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_text_file(path_, "recent files list"));
    if (!j.is_object() || !j.contains("recent") || !j.at("recent").is_array())
      throw InputError("The recent files list '" + path_ + "' is not {\"recent\": [paths…]}; it was ignored.");
    for (const auto& item : j.at("recent"))
      if (item.is_string() && items_.size() < kMax) items_.push_back(item.get<std::string>());
  } catch (const nlohmann::json::exception&) {
    problem_ = "The recent files list '" + path_ + "' is not valid JSON; it was ignored.";
  } catch (const InputError& e) {
    problem_ = e.what();
  }
}

void RecentFiles::add(const std::string& opened) {
  std::error_code ec;
  fs::path p = fs::absolute(opened, ec);
  const std::string item = (ec ? fs::path(opened) : p).lexically_normal().string();
  items_.erase(std::remove(items_.begin(), items_.end(), item), items_.end());
  items_.insert(items_.begin(), item);
  if (items_.size() > kMax) items_.resize(kMax);
  save();
}

void RecentFiles::save() {
  if (path_.empty()) return;
  try {
    std::error_code ec;
    fs::create_directories(fs::path(path_).parent_path(), ec);
    nlohmann::json j;
    j["recent"] = items_;
    write_file_atomically(path_, j.dump(2) + "\n");
    problem_.clear();
  } catch (const InputError& e) {
    problem_ = e.what();
  }
}

}  // namespace candide::gui
