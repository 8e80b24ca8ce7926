#pragma once
// What the File menu and the save prompt hold between frames: the fields a person types
// paths into, the recent files, the system file picker, and the open "Unsaved changes"
// prompt (session_files.cpp).
#include <memory>
#include <string>

#include "gui/file_picker.h"
#include "gui/recent_files.h"
#include "gui/session.h"

namespace candide::gui {

// Quit or open another file, with unsaved work or a run: Save / Discard / Cancel first.
struct SavePrompt {
  bool open = false;
  bool quit = false;  // else: open open_path
  std::string open_path;
  // open_path, already opened and checked: a file that cannot be opened is refused before
  // the prompt, which would otherwise have the person discard work for nothing.
  std::unique_ptr<Session> opened;
  bool run_when_opened = false;  // keeps the run's line in place after the run ends
  std::string save_error;        // why the prompt's Save failed; the prompt stays open
  // Where the prompt's Save writes a project never saved yet (its proposed place, editable).
  char save_path[1024] = {};
  std::string confirmed;  // an existing file the next Save replaces
  // The frames the prompt has been drawn in. The window draws on without input only until it
  // has appeared and its dimming faded in (ImGui's fade takes 1/6 s); a prompt left up for
  // minutes once redrew at the display's rate, a whole core under llvmpipe.
  int frames_drawn = 0;
  static constexpr int kFramesToSettle = 12;
  bool settling() const { return open && frames_drawn < kFramesToSettle; }
};

// File → Save project as…, and the first save of a project never saved (save_as.cpp).
struct SaveAsPrompt {
  bool open = false;
  char path[1024] = {};
  std::string error;      // why the last Save did not write; the prompt stays open
  std::string confirmed;  // an existing file the next Save replaces (asked once)
  bool focused = false;   // the path field took the keyboard when the prompt opened
};

struct FileState {
  SaveAsPrompt save_as;
  SavePrompt prompt;
  // Discard at the quit prompt: the session ends as it is, without the autosave on the way
  // out (its unsaved mark stays until then: it clears only by a save or a replacement).
  bool discarded = false;
  RecentFiles recent{RecentFiles::default_path()};
  FilePicker picker;
  char path_field[1024] = {};      // File → Open
  char landmarks_path[1024] = {};  // File → Import landmarks
};

}  // namespace candide::gui
