#pragma once
// The frame view (viewport_panel.cpp), drawn Dear ImGui's way in three steps each UI frame:
// place_view (where the image lies in the view); view_mouse (the hit area, hover, the wheel
// and the drags: the view's own state edited in place, every edit of the fits returned as
// requests); and, once the app has applied those, draw_view (the picture, the mesh, the ring
// and the caption), so the mesh drawn is the one this frame's edit made.
#include <opencv2/core.hpp>

#include "gui/drag_state.h"
#include "gui/requests.h"
#include "gui/session.h"
#include "gui/texture_panel_state.h"
#include "gui/view_scene.h"
#include "gui/view_state.h"
#include "candide/render/scene_renderer.h"
#include "candide/track/tracking_models.h"

namespace candide::gui {

// The rotate/scale ring around the current frame's mesh, where the view drew it last; not
// valid when the view shows no mesh of the current frame.
MeshRing mesh_ring(const ViewState& view, const Session& session);

// The view's place on screen this frame (the window's content region).
struct ViewArea {
  ImVec2 origin, avail;
  cv::Size size;  // avail in whole pixels, at least 1×1
};

// Sets the view's transform from the area, its zoom and pan.
ViewArea place_view(ViewState& view, const Session& session);
// The picture (and so the mesh) the view shows: the current frame's once decoded, the last
// one shown until then (never waits for the decoder, which it asks for the frame).
void update_shown_picture(ViewState& view, Session& session);
// `busy`: a job runs, and the fits are the worker's until it ends.
Requests view_mouse(const ViewArea& area, ViewState& view, DragState& drag, const Session& session, bool busy);

// What the view draws with beside its own state.
struct ViewDrawing {
  ViewScene& scene;  // handed to the renderer when the frame's draw lists are rendered
  SceneRenderer& renderer;
  const TexturePanelState& texture;  // the synthesised face (View → synthesised)
  const TrackingModels* trained;     // null until trained from key frames
  bool busy;                         // a job runs: no ring
};
void draw_view(const ViewArea& area, const ViewState& view, const DragState& drag, const Session& session,
               const ViewDrawing& with);

}  // namespace candide::gui
