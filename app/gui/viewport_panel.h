#pragma once
// The frame view's free functions (viewport_panel.cpp).
#include "gui/drag_state.h"
#include "gui/session.h"
#include "gui/view_state.h"

namespace candide::gui {

// The rotate/scale ring around the current frame's mesh, where the view drew it last; not
// valid when the view shows no mesh of the current frame.
MeshRing mesh_ring(const ViewState& view, const Session& session);

}  // namespace candide::gui
