#pragma once
// The keys people expect from annotation tools (shortcuts.cpp; the help overlay lists them),
// read as the panels are drawn: a free function of what the keys toggle in place and the
// session, returning the rest as requests (requests.h).
#include "gui/export_dialog.h"
#include "gui/requests.h"
#include "gui/session.h"
#include "gui/view_state.h"

namespace candide::gui {

// What the keys edit in place: Esc closes the Export dialog, L toggles the mesh, Ctrl+L the
// frame list.
struct ShortcutState {
  ExportDialog& export_dialog;
  ViewState& view;
  bool& frame_list_shown;
};

struct ShortcutInfo {
  bool prompt_open = false;  // a prompt on top takes the keys
  bool help_shown = false;
  bool job_running = false;
};

Requests read_shortcuts(const ShortcutState& state, const Session& session, const ShortcutInfo& info);

}  // namespace candide::gui
