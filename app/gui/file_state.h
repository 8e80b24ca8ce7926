#pragma once
// What the File menu and the save prompt hold between frames: the fields a person types
// paths into, the recent files, the system file picker, and the open "Unsaved changes"
// prompt (session_files.cpp).
#include <string>

#include "gui/file_picker.h"
#include "gui/recent_files.h"

namespace candide::gui {

// Quit or open another file, with unsaved work or a run: Save / Discard / Cancel first.
struct SavePrompt {
  bool open = false;
  bool quit = false;  // else: open open_path
  std::string open_path;
  bool run_when_opened = false;  // keeps the run's line in place after the run ends
  std::string save_error;        // why the prompt's Save failed; the prompt stays open
  // The frames the prompt has been drawn in. The window draws on without input only until it
  // has appeared and its dimming faded in (ImGui's fade takes 1/6 s); a prompt left up for
  // minutes once redrew at the display's rate, a whole core under llvmpipe.
  int frames_drawn = 0;
  static constexpr int kFramesToSettle = 12;
  bool settling() const { return open && frames_drawn < kFramesToSettle; }
};

struct FileState {
  SavePrompt prompt;
  RecentFiles recent{RecentFiles::default_path()};
  FilePicker picker;
  char path_field[1024] = {};      // File → Open
  char landmarks_path[1024] = {};  // File → Import landmarks
};

}  // namespace candide::gui
