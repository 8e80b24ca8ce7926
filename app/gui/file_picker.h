#pragma once
// "Browse…": zenity's file dialog, when zenity is installed (no file-dialog library is
// packaged). zenity runs as a child process read by a thread of its own, so the UI keeps
// drawing while the dialog is open; the UI polls for the chosen path.
#include <memory>
#include <optional>
#include <string>

namespace candide::gui {

class FilePicker {
 public:
  // True when an executable `zenity` is on PATH (looked up once).
  static bool available();

  // Opens the dialog unless one is already open.
  void open(const std::string& start_dir);
  bool is_open() const;
  // Once the dialog has closed: the chosen path, or an empty string when it was cancelled.
  // Returns nothing while it is still open (or was never opened).
  std::optional<std::string> take_result();

 private:
  struct State;
  std::shared_ptr<State> state_;  // shared with the reading thread, which may outlive us
};

}  // namespace candide::gui
