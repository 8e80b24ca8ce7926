// The frame view: the video frame with the wireframe, drawn by the scene renderer into its
// off-screen target at the view's size and shown with ImGui::Image; and the mouse editing on
// it — drag a vertex (least squares on the pinned vertices keeps it a Candide face), drag
// the mesh (move), turn it by its ring or Ctrl+drag (roll in the image plane, about the
// mesh centre, by the angle the cursor sweeps), scale it by the ring's square handle,
// Shift+drag or Ctrl+wheel (about the centre, by the ratio of the cursor's distances from
// it); the wheel zooms, right/middle drag pans.
#include "gui/viewport_panel.h"

#include <glad/gl.h>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "gui/drag_target.h"
#include "gui/gui_style.h"
#include "gui/widget_registry.h"
#include "candide/fit/drag_fit.h"
#include "candide/geometry/pose_edit.h"
#include "candide/render/mesh_depth.h"

namespace candide::gui {

namespace {
constexpr float kGrabRadius = 8.0f;  // screen pixels within which a press takes a vertex
const Rgba kViewBackground{0.09f, 0.09f, 0.10f, 1.0f};
constexpr float kRingReach = 6.0f;     // screen pixels either side of the ring that grab it
constexpr float kHandleHalf = 6.0f;    // half the scale handle's side
constexpr float kMinLever = 10.0f;     // a rotate/scale lever shorter than this is too twitchy
constexpr double kWheelScaleStep = 1.05;

// What view_mouse's steps share: the view's state, the session it reads and the requests
// it makes.
struct ViewInput {
  const ViewArea& area;
  ViewState& view;
  DragState& drag;
  const Session& session;
  bool busy;
  Requests& asked;
  int frame() const { return session.current; }
};

// The hit area's state this frame (one invisible button over the whole view).
struct ViewHit {
  bool hovered, active, activated, deactivated;
};

}  // namespace

MeshRing mesh_ring(const ViewState& view, const Session& session) {
  MeshRing ring;
  const int f = session.current;
  if (!view.valid || view.mesh_frame != f) return ring;  // the handles act on the mesh in view
  const Eigen::Matrix2Xd p = session.vertices(f);
  const Eigen::Vector2d lo = p.rowwise().minCoeff(), hi = p.rowwise().maxCoeff();
  ring.centre_image = 0.5 * (lo + hi);
  ring.centre = view.transform.to_screen(ring.centre_image.x(), ring.centre_image.y());
  // Around the mesh's extent, a little out, so it never sits on the outline's vertices.
  ring.radius = float(0.5 * (hi - lo).maxCoeff() * view.transform.zoom * 1.15 + 14.0);
  const float d = ring.radius * 0.70710678f;
  ring.handle = ImVec2(ring.centre.x + d, ring.centre.y - d);  // top right
  ring.valid = true;
  return ring;
}

ViewArea place_view(ViewState& view, const Session& session) {
  ViewArea area;
  area.origin = ImGui::GetCursorScreenPos();
  area.avail = ImGui::GetContentRegionAvail();
  area.size = cv::Size(std::max(1, int(area.avail.x)), std::max(1, int(area.avail.y)));
  view.transform = fit_view(area.origin, area.avail, session.frame_size(), view.zoom_factor, view.pan);
  view.valid = true;
  view.size = area.size;
  return area;
}

void update_shown_picture(ViewState& view, Session& session) {
  // Never wait for the decoder: until the current frame arrives, the last picture shown
  // stands in (the caption says so).
  const int f = session.current;
  cv::Mat bgr = session.cache().peek(f);
  if (!bgr.empty()) {
    if (view.shown_frame != f || view.shown_image.data != bgr.data) ++view.picture_serial;
    view.shown_image = bgr;
    view.shown_frame = f;
  } else if (session.cache().failed(f)) {
    if (!view.shown_image.empty() || view.shown_frame != f) ++view.picture_serial;
    view.shown_image.release();
    view.shown_frame = f;
  }
  // The mesh belongs to the picture: while f is still being decoded, the stand-in picture
  // keeps its own frame's mesh, never f's mesh on another frame's picture (during a run the
  // view follows the worker faster than the decoder, and the two once drifted apart).
  view.mesh_frame = view.show_mesh && view.shown_frame >= 0 && session.has_fit(view.shown_frame) ? view.shown_frame : -1;
}

namespace {

// Hover: the nearest vertex within grab reach, else the ring or its handle.
void find_hover(const ViewInput& in, const ViewHit& hit) {
  DragState& drag = in.drag;
  drag.hovered_vertex = -1;
  drag.hovered_handle = DragKind::none;
  if (!hit.hovered || (hit.active && !hit.activated) || in.busy) return;
  const ImVec2 m = ImGui::GetIO().MousePos;
  if (in.view.mesh_frame == in.frame()) {
    float best = kGrabRadius * kGrabRadius;
    const Eigen::Matrix2Xd p = in.session.vertices(in.frame());
    for (int i = 0; i < p.cols(); ++i) {
      const ImVec2 s = in.view.transform.to_screen(p(0, i), p(1, i));
      const float d = (s.x - m.x) * (s.x - m.x) + (s.y - m.y) * (s.y - m.y);
      if (d < best) best = d, drag.hovered_vertex = i;
    }
  }
  const MeshRing ring = mesh_ring(in.view, in.session);
  if (drag.hovered_vertex >= 0 || !ring.valid) return;
  const float r = std::hypot(m.x - ring.centre.x, m.y - ring.centre.y);
  if (std::abs(m.x - ring.handle.x) <= kHandleHalf + 2 && std::abs(m.y - ring.handle.y) <= kHandleHalf + 2)
    drag.hovered_handle = DragKind::scale;
  else if (std::abs(r - ring.radius) <= kRingReach)
    drag.hovered_handle = DragKind::rotate;
}

// The wheel: with Ctrl it scales the mesh about its centre (each notch one undo step);
// without, it zooms about the mouse (the image point under it stays put).
void use_wheel(const ViewInput& in, const ViewHit& hit) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!hit.hovered || io.MouseWheel == 0 || hit.active) return;
  const MeshRing ring = mesh_ring(in.view, in.session);
  if (io.KeyCtrl && ring.valid && !in.busy) {
    const int f = in.frame();
    Eigen::VectorXd b = in.session.starting_fit(f);
    Pose p = pose_of(b);
    turn_about(p, ring.centre_image, 0.0, std::pow(kWheelScaleStep, io.MouseWheel));
    set_pose(b, p);
    in.asked.push_back(request::SetFit{b});
    in.asked.push_back(request::PushStep{"scale mesh", in.session.record(f)});
    return;
  }
  ViewState& view = in.view;
  const ImVec2 m = io.MousePos;
  const Eigen::Vector2d before = view.transform.to_image(m);
  view.zoom_factor = std::clamp(view.zoom_factor * std::pow(1.15f, io.MouseWheel), 0.25f, 16.0f);
  const ViewTransform t = fit_view(in.area.origin, in.area.avail, in.session.frame_size(), view.zoom_factor, view.pan);
  const ImVec2 after = t.to_screen(before.x(), before.y());
  view.pan.x += m.x - after.x;
  view.pan.y += m.y - after.y;
  view.transform = fit_view(in.area.origin, in.area.avail, in.session.frame_size(), view.zoom_factor, view.pan);
}

// A press: what it grabbed (a vertex, the ring, the handle, the mesh, or the view to pan)
// and what was there, so the whole drag is one undo step.
void begin_drag(const ViewInput& in) {
  const ImGuiIO& io = ImGui::GetIO();
  DragState& drag = in.drag;
  const int f = in.frame();
  drag.start_mouse = drag.last_mouse = io.MousePos;
  drag.before = in.session.record(f);
  drag.sigma_before = in.session.basis().shape_parameters();
  drag.start_b = in.session.starting_fit(f);
  if (!io.MouseDown[0]) {
    drag.kind = DragKind::pan;
    drag.unpin_vertex = io.MouseDown[1] ? drag.hovered_vertex : -1;  // a right click (not a drag) unpins it
  } else if (in.busy) {
    drag.kind = DragKind::none;  // the fits are the worker's until it ends
    in.asked.push_back(request::Status{"The fits are locked while a propagation runs (Esc cancels it)."});
  } else if (drag.hovered_vertex >= 0) {
    drag.kind = DragKind::vertex;
    drag.vertex = drag.hovered_vertex;
    drag.basis.emplace(in.session.basis());
    // Keep the grab offset, so the vertex does not jump to the cursor's hot spot.
    drag.vertex_start = in.session.vertices(f).col(drag.vertex);
    drag.grab_offset = drag.vertex_start - in.view.transform.to_image(io.MousePos);
  } else {
    // A modifier chooses first; without one the ring and its handle turn and scale.
    drag.kind = io.KeyShift ? DragKind::scale
                : io.KeyCtrl ? DragKind::rotate
                : drag.hovered_handle != DragKind::none ? drag.hovered_handle
                                                        : DragKind::move;
    const MeshRing ring = mesh_ring(in.view, in.session);
    drag.centre = ring.valid ? ring.centre_image : Eigen::Vector2d(pose_of(drag.start_b).tx, pose_of(drag.start_b).ty);
  }
}

// A scale or roll about the drag's centre, by the lever from the centre to the cursor at the
// press and now (screen pixels).
void turn_by_lever(const ViewInput& in, Pose& p) {
  const ImGuiIO& io = ImGui::GetIO();
  const DragState& drag = in.drag;
  const ImVec2 c = in.view.transform.to_screen(drag.centre.x(), drag.centre.y());
  const Eigen::Vector2d a(drag.start_mouse.x - c.x, drag.start_mouse.y - c.y);
  const Eigen::Vector2d e(io.MousePos.x - c.x, io.MousePos.y - c.y);
  const ImVec2 d(io.MousePos.x - drag.start_mouse.x, io.MousePos.y - drag.start_mouse.y);
  if (a.norm() < kMinLever || e.norm() < kMinLever) {
    // Pressed on the centre: no lever to read, so the motion itself sets the amount.
    if (drag.kind == DragKind::scale) turn_about(p, drag.centre, 0.0, std::exp(-0.005 * d.y));
    else turn_about(p, drag.centre, 0.005 * d.x, 1.0);
  } else if (drag.kind == DragKind::scale) {
    turn_about(p, drag.centre, 0.0, e.norm() / a.norm());
  } else {
    turn_about(p, drag.centre, std::atan2(e.y(), e.x()) - std::atan2(a.y(), a.x()), 1.0);
  }
}

// The vertex drag's least squares (fit/drag_fit.h), always from the drag-start fit and σ, so
// the result depends on where the cursor is, not on the path it took.
void drag_vertex(const ViewInput& in) {
  const DragState& drag = in.drag;
  const int f = in.frame();
  std::vector<int> pinned;
  if (auto it = in.session.pins.find(f); it != in.session.pins.end()) pinned.assign(it->second.begin(), it->second.end());
  // A point of the picture: past its edge the vertex waits at the edge (drag_target.h).
  const Eigen::Vector2d cursor = drag_target(in.view.transform.to_image(ImGui::GetIO().MousePos) + drag.grab_offset,
                                             drag.vertex_start, in.session.frame_size());
  const DragFitResult fit = fit_vertex_drag(*drag.basis, drag.start_b, drag.vertex, cursor, pinned, drag.shape_unlocked);
  if (drag.shape_unlocked) in.asked.push_back(request::SetSigma{fit.sigma});  // first, so the fit is projected with it
  in.asked.push_back(request::SetFit{fit.b});
  if (fit.held_by_face && fit.dragged_miss > 1.0) {
    // No unit moves this vertex: it stops short rather than move the whole face (drag_fit.h).
    char text[240];
    std::snprintf(text, sizeof text,
                  "Vertex %d stops %.1f px short: none of the free animation units moves it, so only Shape "
                  "(or moving the whole mesh) can.",
                  drag.vertex, fit.dragged_miss);
    in.asked.push_back(request::Status{text});
  }
}

// The cursor moved during a drag: the view pans, or the fit follows it.
void continue_drag(const ViewInput& in) {
  const ImGuiIO& io = ImGui::GetIO();
  DragState& drag = in.drag;
  Eigen::VectorXd b = drag.start_b;
  Pose p = pose_of(b);
  switch (drag.kind) {
    case DragKind::pan:
      in.view.pan.x += io.MousePos.x - drag.last_mouse.x;
      in.view.pan.y += io.MousePos.y - drag.last_mouse.y;
      break;
    case DragKind::move:
      p.tx += (io.MousePos.x - drag.start_mouse.x) / in.view.transform.zoom;
      p.ty += (io.MousePos.y - drag.start_mouse.y) / in.view.transform.zoom;
      set_pose(b, p);
      in.asked.push_back(request::SetFit{b});
      break;
    case DragKind::scale:
    case DragKind::rotate:
      turn_by_lever(in, p);
      set_pose(b, p);
      in.asked.push_back(request::SetFit{b});
      break;
    case DragKind::vertex:
      drag_vertex(in);
      break;
    case DragKind::none:
      break;
  }
  drag.last_mouse = io.MousePos;
}

// The release: a right click unpins its vertex; a drag of the fit becomes its undo step.
void end_drag(const ViewInput& in) {
  const ImGuiIO& io = ImGui::GetIO();
  DragState& drag = in.drag;
  const float moved = std::hypot(io.MousePos.x - drag.start_mouse.x, io.MousePos.y - drag.start_mouse.y);
  if (drag.kind == DragKind::pan && drag.unpin_vertex >= 0 && moved < 3.0f)
    in.asked.push_back(request::Unpin{drag.unpin_vertex});
  drag.unpin_vertex = -1;
  if (drag.kind == DragKind::vertex)
    in.asked.push_back(request::EndVertexDrag{drag.vertex});
  else if (drag.kind == DragKind::move || drag.kind == DragKind::scale || drag.kind == DragKind::rotate)
    in.asked.push_back(request::PushStep{
        drag.kind == DragKind::move ? "move mesh" : drag.kind == DragKind::scale ? "scale mesh" : "roll mesh", drag.before});
  drag.kind = DragKind::none;
  drag.vertex = -1;
}

}  // namespace

Requests view_mouse(const ViewArea& area, ViewState& view, DragState& drag, const Session& session, bool busy) {
  Requests asked;
  const ViewInput in{area, view, drag, session, busy, asked};
  // The hit area first, so this frame's hover is known before drawing the highlight.
  ImGui::InvisibleButton("##frame_view", area.avail,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const ViewHit hit{ImGui::IsItemHovered(), ImGui::IsItemActive(), ImGui::IsItemActivated(), ImGui::IsItemDeactivated()};
  find_hover(in, hit);
  use_wheel(in, hit);
  if (hit.activated) begin_drag(in);
  // The release's own frame moves too: a hand that lets go while still moving sends the last
  // motion and the release together, the window reads both in one UI frame, and the item is
  // no longer active in it (the vertex once stopped a step short of where the mouse let go).
  const ImGuiIO& io = ImGui::GetIO();
  const bool motion = io.MousePos.x != drag.last_mouse.x || io.MousePos.y != drag.last_mouse.y;
  if ((hit.active || hit.deactivated) && drag.kind != DragKind::none && motion && ImGui::IsMousePosValid(&io.MousePos))
    continue_drag(in);
  if (hit.deactivated) end_drag(in);
  return asked;
}

namespace {

// What the renderer draws this frame (view_scene.h).
void describe_scene(const ViewArea& area, const ViewState& view, const DragState& drag, const Session& session,
                    const ViewDrawing& with) {
  const int f = session.current;
  const int m = view.mesh_frame;  // f once its picture is shown
  ViewScene& s = with.scene;
  s.origin = area.origin;
  s.size = area.size;
  s.background = kViewBackground;
  s.image = view.shown_image;  // shares the pixels, no copy
  s.picture_serial = view.picture_serial;
  if (!s.image.empty()) s.image_rect = view.transform.image_rect(s.image.size());
  s.smooth = view.transform.zoom < 3.0f;  // past 3× show pixels as blocks, for precise placement
  s.textured = m >= 0 && view.show_synth && m == f && with.texture.shows(f, session.record(f).b);
  s.onion = m >= 0 && view.show_onion && session.has_fit(m - 1);
  s.mesh = m >= 0;
  if (s.mesh) {
    s.points = view.transform.to_view_pixels(session.vertices(m));
    s.status = session.record(m).status;
  }
  if (s.textured) {
    // The texture model's face for this fit, mapped from the normalised frame onto the mesh.
    const FrameRecord& rec = session.record(f);
    const NormalizedImage& image = with.trained ? with.trained->image : *with.texture.image;
    const Eigen::VectorXd g = session.basis().shape(rec.b.tail(session.basis().free_count()));
    s.synth_source = with.texture.synth_source;
    s.source_points = image.frontal_vertices();
    s.depth = vertex_depth(pose_of(rec.b), g);
  }
  if (s.onion) {
    s.onion_points = view.transform.to_view_pixels(session.vertices(m - 1));
    s.onion_status = session.record(m - 1).status;
  }
  s.wire.line_width = 1.25f;
  s.wire.dot_radius = view.show_vertices ? 2.0f : 0.0f;
  s.wire.highlight_radius = 4.0f;
  s.marked.clear();
  if (s.mesh) {
    if (auto it = session.pins.find(m); it != session.pins.end()) s.marked.assign(it->second.begin(), it->second.end());
    if (m == f && drag.kind == DragKind::vertex) s.marked.push_back(drag.vertex);
    else if (m == f && drag.hovered_vertex >= 0) s.marked.push_back(drag.hovered_vertex);
  }
}

// The window's outline: it has no background under the scene (studio_app.cpp), and ImGui
// leaves the outline out with the background.
void draw_outline(ImDrawList* dl) {
  const ImVec2 wp = ImGui::GetWindowPos(), ws = ImGui::GetWindowSize();
  dl->PushClipRect(wp, ImVec2(wp.x + ws.x, wp.y + ws.y));  // the content's clip leaves the outline out
  dl->AddRect(wp, ImVec2(wp.x + ws.x, wp.y + ws.y), ImGui::GetColorU32(ImGuiCol_Border), ImGui::GetStyle().WindowRounding, 0,
              ImGui::GetStyle().WindowBorderSize);
  dl->PopClipRect();
}

// The scene is drawn where it is shown (view_scene.h): under llvmpipe every pixel of a pass
// costs. CANDIDE_GUI_VIEW_PASSES=copy draws it the previous way, into the off-screen target
// and copied without blending, for tests/bench/gui_view_passes.sh to measure both in one run.
void draw_scene(ImDrawList* dl, const ViewArea& area, const ViewDrawing& with) {
  if (!view_drawn_by_copy()) return add_view_scene_callback(dl, with.scene, with.renderer);
  with.renderer.begin_frame(area.size, kViewBackground);
  draw_view_scene(with.renderer, with.scene);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);  // back to the default framebuffer, where ImGui draws
  const auto tex = reinterpret_cast<ImTextureID>(static_cast<intptr_t>(with.renderer.target().color_texture()));
  dl->AddCallback([](const ImDrawList*, const ImDrawCmd*) { glDisable(GL_BLEND); }, nullptr);
  dl->AddImage(tex, area.origin, ImVec2(area.origin.x + area.size.width, area.origin.y + area.size.height));
  dl->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

// The ring and the scale handle: faint until the cursor is on them (or they are in use).
void draw_ring(ImDrawList* dl, const ViewArea& area, const MeshRing& ring, const DragState& drag) {
  dl->PushClipRect(area.origin, ImVec2(area.origin.x + area.size.width, area.origin.y + area.size.height), true);
  const bool turning = drag.kind == DragKind::rotate || drag.hovered_handle == DragKind::rotate;
  const bool scaling = drag.kind == DragKind::scale || drag.hovered_handle == DragKind::scale;
  dl->AddCircle(ring.centre, ring.radius, turning ? IM_COL32(140, 210, 255, 230) : IM_COL32(140, 210, 255, 70), 96,
                turning ? 2.0f : 1.0f);
  const ImVec2 h = ring.handle;
  dl->AddRectFilled(ImVec2(h.x - kHandleHalf, h.y - kHandleHalf), ImVec2(h.x + kHandleHalf, h.y + kHandleHalf),
                    scaling ? IM_COL32(140, 210, 255, 240) : IM_COL32(140, 210, 255, 110), 2);
  dl->AddLine(ImVec2(ring.centre.x - 4, ring.centre.y), ImVec2(ring.centre.x + 4, ring.centre.y), IM_COL32(140, 210, 255, 110));
  dl->AddLine(ImVec2(ring.centre.x, ring.centre.y - 4), ImVec2(ring.centre.x, ring.centre.y + 4), IM_COL32(140, 210, 255, 110));
  dl->PopClipRect();
  // For scripts: the ring's rightmost point and the handle, by name.
  widgets().note_rect("rotate ring", ImVec2(ring.centre.x + ring.radius - 1, ring.centre.y - 1),
                      ImVec2(ring.centre.x + ring.radius + 1, ring.centre.y + 1));
  widgets().note_rect("scale handle", ImVec2(h.x - kHandleHalf, h.y - kHandleHalf), ImVec2(h.x + kHandleHalf, h.y + kHandleHalf));
}

// A caption in the corner: frame, status, zoom. Drawn by ImGui so it stays crisp.
void draw_caption(ImDrawList* dl, const ViewArea& area, const ViewState& view, const Session& session) {
  const int f = session.current;
  const FrameRecord& r = session.record(f);
  char caption[224];
  char picture[64] = "";
  if (view.shown_frame == f && view.shown_image.empty()) std::snprintf(picture, sizeof picture, "   (cannot be decoded)");
  else if (view.shown_frame != f && view.shown_frame >= 0)
    std::snprintf(picture, sizeof picture, "   (decoding…; frame %d and its mesh shown)", view.shown_frame);
  else if (view.shown_frame != f) std::snprintf(picture, sizeof picture, "   (decoding…)");
  std::snprintf(caption, sizeof caption, "frame %d / %d   %s%s%s   %.0f%%%s", f, session.frame_count() - 1,
                to_string(r.status), r.source == RecordSource::none ? "" : " · ", to_string(r.source),
                100.0 * view.transform.zoom, picture);
  const ImVec2 at(area.origin.x + 10, area.origin.y + 8);
  const ImVec2 ts = ImGui::CalcTextSize(caption);
  dl->AddRectFilled(ImVec2(at.x - 6, at.y - 3), ImVec2(at.x + ts.x + 6, at.y + ts.y + 3), IM_COL32(0, 0, 0, 160), 4);
  dl->AddText(at, IM_COL32(235, 235, 235, 255), caption);
}

// What the cursor would take: a vertex by its number, or the ring's turn or scale.
void draw_hover_tip(ImDrawList* dl, const DragState& drag) {
  if (drag.hovered_vertex < 0 && drag.hovered_handle == DragKind::none) return;
  char tip[32];
  if (drag.hovered_vertex >= 0) std::snprintf(tip, sizeof tip, "vertex %d", drag.hovered_vertex);
  else std::snprintf(tip, sizeof tip, "%s", drag.hovered_handle == DragKind::rotate ? "turn (roll)" : "scale");
  const ImVec2 m = ImGui::GetIO().MousePos;
  dl->AddText(ImVec2(m.x + 12, m.y - 18), IM_COL32(255, 120, 255, 255), tip);
}

}  // namespace

void draw_view(const ViewArea& area, const ViewState& view, const DragState& drag, const Session& session,
               const ViewDrawing& with) {
  describe_scene(area, view, drag, session, with);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  draw_outline(dl);
  draw_scene(dl, area, with);
  const MeshRing ring = mesh_ring(view, session);
  if (ring.valid && !with.busy) draw_ring(dl, area, ring, drag);
  draw_caption(dl, area, view, session);
  draw_hover_tip(dl, drag);
}

}  // namespace candide::gui
