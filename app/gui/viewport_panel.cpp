// The frame view: the video frame with the wireframe, drawn by the scene renderer into its
// off-screen target at the view's size and shown with ImGui::Image; and the mouse editing on
// it — drag a vertex (least squares on the pinned vertices keeps it a Candide face), drag
// the mesh (move), turn it by its ring or Ctrl+drag (roll in the image plane, about the
// mesh centre, by the angle the cursor sweeps), scale it by the ring's square handle,
// Shift+drag or Ctrl+wheel (about the centre, by the ratio of the cursor's distances from
// it); the wheel zooms, right/middle drag pans.
#include <glad/gl.h>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "gui/drag_target.h"
#include "gui/gui_style.h"
#include "gui/studio_app.h"
#include "gui/viewport_panel.h"
#include "gui/view_scene.h"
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

void StudioApp::update_shown_picture() {
  // Never wait for the decoder: until the current frame arrives, the last picture shown
  // stands in (the caption says so).
  const int f = session_->current;
  cv::Mat bgr = session_->cache().peek(f);
  if (!bgr.empty()) {
    if (view_.shown_frame != f || view_.shown_image.data != bgr.data) ++view_.picture_serial;
    view_.shown_image = bgr;
    view_.shown_frame = f;
  } else if (session_->cache().failed(f)) {
    if (!view_.shown_image.empty() || view_.shown_frame != f) ++view_.picture_serial;
    view_.shown_image.release();
    view_.shown_frame = f;
  }
  // The mesh belongs to the picture: while f is still being decoded, the stand-in picture
  // keeps its own frame's mesh, never f's mesh on another frame's picture (during a run the
  // view follows the worker faster than the decoder, and the two once drifted apart).
  view_.mesh_frame = view_.show_mesh && view_.shown_frame >= 0 && session_->has_fit(view_.shown_frame) ? view_.shown_frame : -1;
}

void StudioApp::describe_scene(ImVec2 origin, cv::Size size) {
  const int f = session_->current;
  const int m = view_.mesh_frame;  // f once its picture is shown
  ViewScene& s = scene_;
  s.origin = origin;
  s.size = size;
  s.background = kViewBackground;
  s.image = view_.shown_image;  // shares the pixels, no copy
  s.picture_serial = view_.picture_serial;
  if (!s.image.empty()) s.image_rect = view_.transform.image_rect(s.image.size());
  s.smooth = view_.transform.zoom < 3.0f;  // past 3× show pixels as blocks, for precise placement
  s.textured = m >= 0 && view_.show_synth && m == f && texture_.shows(f, session_->record(f).b);
  s.onion = m >= 0 && view_.show_onion && session_->has_fit(m - 1);
  s.mesh = m >= 0;
  if (s.mesh) {
    s.points = view_.transform.to_view_pixels(session_->vertices(m));
    s.status = session_->record(m).status;
  }
  if (s.textured) {
    // The texture model's face for this fit, mapped from the normalised frame onto the mesh.
    const FrameRecord& rec = session_->record(f);
    const NormalizedImage& image = trained_ ? trained_->image : *texture_.image;
    const Eigen::VectorXd g = session_->basis().shape(rec.b.tail(session_->basis().free_count()));
    s.synth_source = texture_.synth_source;
    s.source_points = image.frontal_vertices();
    s.depth = vertex_depth(pose_of(rec.b), g);
  }
  if (s.onion) {
    s.onion_points = view_.transform.to_view_pixels(session_->vertices(m - 1));
    s.onion_status = session_->record(m - 1).status;
  }
  s.wire.line_width = 1.25f;
  s.wire.dot_radius = view_.show_vertices ? 2.0f : 0.0f;
  s.wire.highlight_radius = 4.0f;
  s.marked.clear();
  if (s.mesh) {
    if (auto it = session_->pins.find(m); it != session_->pins.end()) s.marked.assign(it->second.begin(), it->second.end());
    if (m == f && drag_.kind == DragKind::vertex) s.marked.push_back(drag_.vertex);
    else if (m == f && drag_.hovered_vertex >= 0) s.marked.push_back(drag_.hovered_vertex);
  }
}

void StudioApp::draw_viewport() {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const cv::Size size(std::max(1, int(avail.x)), std::max(1, int(avail.y)));
  view_.transform = fit_view(origin, avail, session_->frame_size(), view_.zoom_factor, view_.pan);
  view_.valid = true;
  view_.size = size;

  update_shown_picture();
  // The hit area first, so this frame's hover is known before drawing the highlight.
  ImGui::InvisibleButton("##frame_view", avail,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  const bool activated = ImGui::IsItemActivated(), deactivated = ImGui::IsItemDeactivated();
  // Hover: the nearest vertex within grab reach.
  drag_.hovered_vertex = -1;
  const int f = session_->current;
  if (hovered && (!active || activated) && view_.mesh_frame == f && !jobs_.job) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    float best = kGrabRadius * kGrabRadius;
    const Eigen::Matrix2Xd p = session_->vertices(f);
    for (int i = 0; i < p.cols(); ++i) {
      const ImVec2 s = view_.transform.to_screen(p(0, i), p(1, i));
      const float d = (s.x - m.x) * (s.x - m.x) + (s.y - m.y) * (s.y - m.y);
      if (d < best) best = d, drag_.hovered_vertex = i;
    }
  }
  const MeshRing ring = mesh_ring(view_, *session_);
  drag_.hovered_handle = DragKind::none;
  if (hovered && (!active || activated) && drag_.hovered_vertex < 0 && ring.valid && !jobs_.job) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    const float r = std::hypot(m.x - ring.centre.x, m.y - ring.centre.y);
    if (std::abs(m.x - ring.handle.x) <= kHandleHalf + 2 && std::abs(m.y - ring.handle.y) <= kHandleHalf + 2)
      drag_.hovered_handle = DragKind::scale;
    else if (std::abs(r - ring.radius) <= kRingReach)
      drag_.hovered_handle = DragKind::rotate;
  }
  if (hovered && ImGui::GetIO().MouseWheel != 0 && !active && ImGui::GetIO().KeyCtrl && ring.valid && !jobs_.job) {
    // Ctrl+wheel scales the mesh about its centre; each notch is one undo step.
    const FrameRecord before = session_->record(f);
    Eigen::VectorXd b = session_->starting_fit(f);
    Pose p = pose_of(b);
    turn_about(p, ring.centre_image, 0.0, std::pow(kWheelScaleStep, ImGui::GetIO().MouseWheel));
    set_pose(b, p);
    set_fit(b);
    push_step("scale mesh", before);
  } else if (hovered && ImGui::GetIO().MouseWheel != 0 && !active) {
    // Zoom about the mouse: the image point under it stays put.
    const ImVec2 m = ImGui::GetIO().MousePos;
    const Eigen::Vector2d before = view_.transform.to_image(m);
    view_.zoom_factor = std::clamp(view_.zoom_factor * std::pow(1.15f, ImGui::GetIO().MouseWheel), 0.25f, 16.0f);
    ViewTransform t = fit_view(origin, avail, session_->frame_size(), view_.zoom_factor, view_.pan);
    const ImVec2 after = t.to_screen(before.x(), before.y());
    view_.pan.x += m.x - after.x;
    view_.pan.y += m.y - after.y;
    view_.transform = fit_view(origin, avail, session_->frame_size(), view_.zoom_factor, view_.pan);
  }
  handle_view_mouse(active, activated, deactivated);

  describe_scene(origin, size);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  // The window has no background under the scene (studio_app.cpp), so its outline, which
  // ImGui leaves out with the background, is drawn here.
  const ImVec2 wp = ImGui::GetWindowPos(), ws = ImGui::GetWindowSize();
  dl->PushClipRect(wp, ImVec2(wp.x + ws.x, wp.y + ws.y));  // the content's clip leaves the outline out
  dl->AddRect(wp, ImVec2(wp.x + ws.x, wp.y + ws.y), ImGui::GetColorU32(ImGuiCol_Border), ImGui::GetStyle().WindowRounding, 0,
              ImGui::GetStyle().WindowBorderSize);
  dl->PopClipRect();
  // The scene is drawn where it is shown (view_scene.h): under llvmpipe every pixel of a pass
  // costs. CANDIDE_GUI_VIEW_PASSES=copy draws it the previous way, into the off-screen target
  // and copied without blending, for tests/bench/gui_view_passes.sh to measure both in one run.
  if (view_drawn_by_copy()) {
    renderer_->begin_frame(size, kViewBackground);
    draw_view_scene(*renderer_, scene_);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);  // back to the default framebuffer, where ImGui draws
    const auto tex = reinterpret_cast<ImTextureID>(static_cast<intptr_t>(renderer_->target().color_texture()));
    dl->AddCallback([](const ImDrawList*, const ImDrawCmd*) { glDisable(GL_BLEND); }, nullptr);
    dl->AddImage(tex, origin, ImVec2(origin.x + size.width, origin.y + size.height));
    dl->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
  } else {
    add_view_scene_callback(dl, scene_, *renderer_);
  }
  // The ring and the scale handle: faint until the cursor is on them (or they are in use).
  const MeshRing shown_ring = mesh_ring(view_, *session_);
  if (shown_ring.valid && !jobs_.job) {
    dl->PushClipRect(origin, ImVec2(origin.x + size.width, origin.y + size.height), true);
    const bool turning = drag_.kind == DragKind::rotate || drag_.hovered_handle == DragKind::rotate;
    const bool scaling = drag_.kind == DragKind::scale || drag_.hovered_handle == DragKind::scale;
    dl->AddCircle(shown_ring.centre, shown_ring.radius, turning ? IM_COL32(140, 210, 255, 230) : IM_COL32(140, 210, 255, 70),
                  96, turning ? 2.0f : 1.0f);
    const ImVec2 h = shown_ring.handle;
    dl->AddRectFilled(ImVec2(h.x - kHandleHalf, h.y - kHandleHalf), ImVec2(h.x + kHandleHalf, h.y + kHandleHalf),
                      scaling ? IM_COL32(140, 210, 255, 240) : IM_COL32(140, 210, 255, 110), 2);
    dl->AddLine(ImVec2(shown_ring.centre.x - 4, shown_ring.centre.y), ImVec2(shown_ring.centre.x + 4, shown_ring.centre.y),
                IM_COL32(140, 210, 255, 110));
    dl->AddLine(ImVec2(shown_ring.centre.x, shown_ring.centre.y - 4), ImVec2(shown_ring.centre.x, shown_ring.centre.y + 4),
                IM_COL32(140, 210, 255, 110));
    dl->PopClipRect();
    // For scripts: the ring's rightmost point and the handle, by name.
    widgets().note_rect("rotate ring", ImVec2(shown_ring.centre.x + shown_ring.radius - 1, shown_ring.centre.y - 1),
                        ImVec2(shown_ring.centre.x + shown_ring.radius + 1, shown_ring.centre.y + 1));
    widgets().note_rect("scale handle", ImVec2(h.x - kHandleHalf, h.y - kHandleHalf),
                        ImVec2(h.x + kHandleHalf, h.y + kHandleHalf));
  }

  // A caption in the corner: frame, status, zoom. Drawn by ImGui so it stays crisp.
  const FrameRecord& r = session_->record(f);
  char caption[224];
  char picture[64] = "";
  if (view_.shown_frame == f && view_.shown_image.empty()) std::snprintf(picture, sizeof picture, "   (cannot be decoded)");
  else if (view_.shown_frame != f && view_.shown_frame >= 0)
    std::snprintf(picture, sizeof picture, "   (decoding…; frame %d and its mesh shown)", view_.shown_frame);
  else if (view_.shown_frame != f) std::snprintf(picture, sizeof picture, "   (decoding…)");
  std::snprintf(caption, sizeof caption, "frame %d / %d   %s%s%s   %.0f%%%s", f, session_->frame_count() - 1,
                to_string(r.status), r.source == RecordSource::none ? "" : " · ", to_string(r.source), 100.0 * view_.transform.zoom, picture);
  const ImVec2 at(origin.x + 10, origin.y + 8);
  const ImVec2 ts = ImGui::CalcTextSize(caption);
  dl->AddRectFilled(ImVec2(at.x - 6, at.y - 3), ImVec2(at.x + ts.x + 6, at.y + ts.y + 3), IM_COL32(0, 0, 0, 160), 4);
  dl->AddText(at, IM_COL32(235, 235, 235, 255), caption);
  if (drag_.hovered_vertex >= 0 || drag_.hovered_handle != DragKind::none) {
    char tip[32];
    if (drag_.hovered_vertex >= 0) std::snprintf(tip, sizeof tip, "vertex %d", drag_.hovered_vertex);
    else std::snprintf(tip, sizeof tip, "%s", drag_.hovered_handle == DragKind::rotate ? "turn (roll)" : "scale");
    const ImVec2 m = ImGui::GetIO().MousePos;
    dl->AddText(ImVec2(m.x + 12, m.y - 18), IM_COL32(255, 120, 255, 255), tip);
  }
}

void StudioApp::handle_view_mouse(bool active, bool activated, bool deactivated) {
  ImGuiIO& io = ImGui::GetIO();
  const int f = session_->current;
  if (activated) {
    drag_.start_mouse = drag_.last_mouse = io.MousePos;
    drag_.before = session_->record(f);
    drag_.sigma_before = session_->basis().shape_parameters();
    drag_.start_b = session_->starting_fit(f);
    if (!io.MouseDown[0]) {
      drag_.kind = DragKind::pan;
      drag_.unpin_vertex = io.MouseDown[1] ? drag_.hovered_vertex : -1;  // a right click (not a drag) unpins it
    } else if (jobs_.job) {
      drag_.kind = DragKind::none;  // the fits are the worker's until it ends
      set_status("The fits are locked while a propagation runs (Esc cancels it).");
    } else if (drag_.hovered_vertex >= 0) {
      drag_.kind = DragKind::vertex;
      drag_.vertex = drag_.hovered_vertex;
      drag_.basis.emplace(session_->basis());
      // Keep the grab offset, so the vertex does not jump to the cursor's hot spot.
      drag_.vertex_start = session_->vertices(f).col(drag_.vertex);
      drag_.grab_offset = drag_.vertex_start - view_.transform.to_image(io.MousePos);
    } else {
      // A modifier chooses first; without one the ring and its handle turn and scale.
      drag_.kind = io.KeyShift ? DragKind::scale : io.KeyCtrl ? DragKind::rotate : drag_.hovered_handle != DragKind::none ? drag_.hovered_handle : DragKind::move;
      const MeshRing ring = mesh_ring(view_, *session_);
      drag_.centre = ring.valid ? ring.centre_image : Eigen::Vector2d(pose_of(drag_.start_b).tx, pose_of(drag_.start_b).ty);
    }
  }
  // The release's own frame moves too: a hand that lets go while still moving sends the last
  // motion and the release together, the window reads both in one UI frame, and the item is
  // no longer active in it (the vertex once stopped a step short of where the mouse let go).
  const bool motion = io.MousePos.x != drag_.last_mouse.x || io.MousePos.y != drag_.last_mouse.y;
  if ((active || deactivated) && drag_.kind != DragKind::none && motion && ImGui::IsMousePosValid(&io.MousePos)) {
    const ImVec2 d(io.MousePos.x - drag_.start_mouse.x, io.MousePos.y - drag_.start_mouse.y);
    Eigen::VectorXd b = drag_.start_b;
    Pose p = pose_of(b);
    switch (drag_.kind) {
      case DragKind::pan:
        view_.pan.x += io.MousePos.x - drag_.last_mouse.x;
        view_.pan.y += io.MousePos.y - drag_.last_mouse.y;
        break;
      case DragKind::move:
        p.tx += d.x / view_.transform.zoom;
        p.ty += d.y / view_.transform.zoom;
        set_pose(b, p);
        set_fit(b);
        break;
      case DragKind::scale:
      case DragKind::rotate: {
        // The lever from the mesh centre to the cursor, at the press and now (screen pixels).
        const ImVec2 c = view_.transform.to_screen(drag_.centre.x(), drag_.centre.y());
        const Eigen::Vector2d a(drag_.start_mouse.x - c.x, drag_.start_mouse.y - c.y);
        const Eigen::Vector2d e(io.MousePos.x - c.x, io.MousePos.y - c.y);
        if (a.norm() < kMinLever || e.norm() < kMinLever) {
          // Pressed on the centre: no lever to read, so the motion itself sets the amount.
          if (drag_.kind == DragKind::scale) turn_about(p, drag_.centre, 0.0, std::exp(-0.005 * d.y));
          else turn_about(p, drag_.centre, 0.005 * d.x, 1.0);
        } else if (drag_.kind == DragKind::scale) {
          turn_about(p, drag_.centre, 0.0, e.norm() / a.norm());
        } else {
          turn_about(p, drag_.centre, std::atan2(e.y(), e.x()) - std::atan2(a.y(), a.x()), 1.0);
        }
        set_pose(b, p);
        set_fit(b);
        break;
      }
      case DragKind::vertex: {
        // The drag's least squares (fit/drag_fit.h), always from the drag-start fit and σ,
        // so the result depends on where the cursor is, not on the path it took.
        std::vector<int> pinned;
        if (auto it = session_->pins.find(f); it != session_->pins.end()) pinned.assign(it->second.begin(), it->second.end());
        // A point of the picture: past its edge the vertex waits at the edge (drag_target.h).
        const Eigen::Vector2d cursor = drag_target(view_.transform.to_image(io.MousePos) + drag_.grab_offset,
                                                   drag_.vertex_start, session_->frame_size());
        const DragFitResult fit = fit_vertex_drag(*drag_.basis, drag_.start_b, drag_.vertex, cursor, pinned, drag_.shape_unlocked);
        if (drag_.shape_unlocked) session_->set_sigma(fit.sigma);  // first, so the record is projected with the new σ
        set_fit(fit.b);
        if (fit.held_by_face && fit.dragged_miss > 1.0) {
          // No unit moves this vertex: it stops short rather than move the whole face (drag_fit.h).
          char text[240];
          std::snprintf(text, sizeof text,
                        "Vertex %d stops %.1f px short: none of the free animation units moves it, so only Shape "
                        "(or moving the whole mesh) can.",
                        drag_.vertex, fit.dragged_miss);
          set_status(text);
        }
        break;
      }
      case DragKind::none:
        break;
    }
    drag_.last_mouse = io.MousePos;
  }
  if (deactivated) {
    const float moved = std::hypot(io.MousePos.x - drag_.start_mouse.x, io.MousePos.y - drag_.start_mouse.y);
    if (drag_.kind == DragKind::pan && drag_.unpin_vertex >= 0 && moved < 3.0f) {
      auto it = session_->pins.find(f);
      if (it != session_->pins.end() && it->second.erase(drag_.unpin_vertex))
        set_status("Unpinned vertex " + std::to_string(drag_.unpin_vertex) + ".");
      else
        set_status("Vertex " + std::to_string(drag_.unpin_vertex) + " is not pinned (a drag pins the vertex it moves).");
    }
    drag_.unpin_vertex = -1;
    if (drag_.kind == DragKind::vertex && session_->record(f).b.size()) {
      end_vertex_drag();
    } else if (drag_.kind == DragKind::move || drag_.kind == DragKind::scale || drag_.kind == DragKind::rotate) {
      push_step(drag_.kind == DragKind::move ? "move mesh" : drag_.kind == DragKind::scale ? "scale mesh" : "roll mesh", drag_.before);
    }
    drag_.kind = DragKind::none;
    drag_.vertex = -1;
  }
}

}  // namespace candide::gui
