#pragma once
// The offer to restore an autosave found beside a project that was not saved when the last
// session ended (autosave_offer.cpp). Drawn as a free function of its state and the session:
// closing it is its own state's (AutosaveState::offer), the restore is asked for
// (request::RestoreAutosave).
#include "gui/autosave_state.h"
#include "gui/requests.h"
#include "gui/session.h"

namespace candide::gui {

Requests draw_autosave_offer(AutosaveState& autosave, const Session& session);

}  // namespace candide::gui
