#pragma once
// The menu bar (menu_bar.cpp): File, Edit, View, Help and the project's name, drawn as a
// free function of what its menus edit in place and the session; the rest it returns as
// requests (requests.h).
#include "gui/file_state.h"
#include "gui/requests.h"
#include "gui/session.h"
#include "gui/view_state.h"

namespace candide::gui {

// What the menus edit in place: the File menu's fields, the View menu's toggles (each its
// owner's flag).
struct MenuBarState {
  FileState& files;
  ViewState& view;
  bool& frame_list_shown;
  bool& frame_time_shown;
};

// What the menus show beside the session.
struct MenuBarInfo {
  bool can_browse = false;  // a system file picker, in a window (not headless)
  bool first_save = false;  // the project's file does not exist yet
  bool help_shown = false;
};

Requests draw_menu_bar(const MenuBarState& state, const Session& session, const MenuBarInfo& info);

}  // namespace candide::gui
