#include "gui/project_safekeeping.h"

#include <algorithm>
#include <filesystem>

#include "candide/io/atomic_file.h"
#include "candide/util/input_error.h"

namespace candide::gui {

namespace fs = std::filesystem;

// Fitted frames only: a project also keeps the lost frames a track gave no fit.
int fitted_frames_of(const Project& p) {
  return static_cast<int>(std::count_if(p.frames.begin(), p.frames.end(), [](const ProjectFrame& f) { return f.has_fit; }));
}

int fitted_frames_in(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return -1;
  try {
    return fitted_frames_of(load_project(path));
  } catch (const std::exception&) {
    return -1;  // unreadable: nothing in it a save could lose
  }
}

void save_project_keeping_fuller_backup(const std::string& path, const Project& project) {
  std::string text;
  try {
    text = project_to_json_text(project);
  } catch (const InputError& e) {
    throw InputError("The project '" + path + "' was not saved: " + e.what());
  }
  const int replaced = fitted_frames_in(path), backup = fitted_frames_in(path + ".bak");
  // The replaced version becomes the .bak only when it is at least as full as the .bak.
  write_file_atomically(path, text, replaced >= 0 && replaced >= backup);
}

std::string autosave_project(const std::string& path, const Project& project, int session_began_with) {
  const int ours = fitted_frames_of(project);
  const auto fuller = [&](const std::string& p) {
    const int there = fitted_frames_in(p);
    return there > ours && there > session_began_with;
  };
  std::string target = path;
  const fs::path base(path);
  for (int n = 2; fuller(target); ++n)
    target = (base.parent_path() / (base.stem().string() + "-" + std::to_string(n) + base.extension().string())).string();
  save_project_keeping_fuller_backup(target, project);
  return target;
}

}  // namespace candide::gui
