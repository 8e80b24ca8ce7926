#include "gui/project_tidying.h"

#include <signal.h>

#include <cerrno>
#include <filesystem>

#include "gui/project_safekeeping.h"
#include "candide/io/project_file.h"

namespace candide::gui {

namespace fs = std::filesystem;

namespace {

bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
std::string normal(const fs::path& p) { return fs::absolute(p).lexically_normal().string(); }

// A Train's partial folder whose process has ended (kill(pid, 0) finds no such process).
bool abandoned_partial(const std::string& name, const std::string& prefix) {
  if (!starts_with(name, prefix)) return false;
  const std::string pid = name.substr(prefix.size());
  if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) return false;
  return ::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH;
}

}  // namespace

std::vector<std::string> tidy_beside_saved_project(const std::string& project, int saved,
                                                   const std::set<std::string>& own_autosaves) {
  std::vector<std::string> removed;
  const fs::path path = fs::absolute(project);
  const fs::path folder = path.parent_path();
  const std::string stem = path.stem().string();
  const std::string autosave_prefix = stem + ".autosave";
  std::set<std::string> own;
  for (const std::string& a : own_autosaves) own.insert(normal(a));
  const auto remove = [&](const fs::path& p) {
    std::error_code ec;
    if (fs::remove_all(p, ec) > 0 && !ec) removed.push_back(p.string());
  };

  std::error_code ec;
  std::vector<fs::path> autosaves, project_files, models;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (!starts_with(name, stem + ".")) continue;
    if (entry.is_directory(ec)) {
      if (starts_with(name, stem + ".models-")) models.push_back(entry.path());
      else if (abandoned_partial(name, stem + ".models.partial-")) remove(entry.path());
      continue;
    }
    if (!ends_with(name, ".json") && !ends_with(name, ".json.bak")) continue;
    project_files.push_back(entry.path());
    if (starts_with(name, autosave_prefix)) autosaves.push_back(entry.path());
  }
  for (const fs::path& a : autosaves) {
    const int there = fitted_frames_in(a.string());
    const bool is_bak = ends_with(a.filename().string(), ".bak");
    if ((!is_bak && own.count(normal(a))) || (there >= 0 && there <= saved)) remove(a);
  }
  // The models folders the project files still there name; one that cannot be read may name
  // any, so then none is removed.
  std::set<std::string> named;
  for (const fs::path& p : project_files) {
    if (!fs::exists(p, ec)) continue;  // removed above
    try {
      const std::string dir = trained_models_path(load_project(p.string()), p.string());
      if (!dir.empty()) named.insert(normal(dir));
    } catch (const std::exception&) {
      return removed;
    }
  }
  for (const fs::path& m : models)
    if (!named.count(normal(m))) remove(m);
  return removed;
}

}  // namespace candide::gui
