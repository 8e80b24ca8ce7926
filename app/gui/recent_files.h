#pragma once
// The File menu's recent files: the last media and projects opened, newest first, kept in
// a small JSON file ($XDG_CONFIG_HOME/candide-studio/recent.json, else
// ~/.config/candide-studio/recent.json) written atomically, so two tools closing at once
// or a crash mid-write never leave half a list.
#include <string>
#include <vector>

namespace candide::gui {

class RecentFiles {
 public:
  // Where the list lives; empty when neither XDG_CONFIG_HOME nor HOME is set.
  static std::string default_path();

  // Reads the list at `path` (a missing file is an empty list; a broken one is reported in
  // problem() and treated as empty, never fatal: it is only a convenience).
  explicit RecentFiles(std::string path);

  const std::vector<std::string>& items() const { return items_; }
  // Puts `opened` (made absolute) first, drops its older entry and anything past kMax, and
  // writes the file. A failure to write is kept in problem().
  void add(const std::string& opened);
  const std::string& problem() const { return problem_; }
  const std::string& path() const { return path_; }

  static constexpr size_t kMax = 10;

 private:
  void save();

  std::string path_;
  std::vector<std::string> items_;
  std::string problem_;
};

}  // namespace candide::gui
