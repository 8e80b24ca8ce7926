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

#include "gui/studio_app.h"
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

StudioApp::MeshRing StudioApp::mesh_ring() const {
  MeshRing ring;
  const int f = session_->current;
  if (!view_valid_ || mesh_frame_ != f) return ring;  // the handles act on the mesh in view
  const Eigen::Matrix2Xd p = session_->vertices(f);
  const Eigen::Vector2d lo = p.rowwise().minCoeff(), hi = p.rowwise().maxCoeff();
  ring.centre_image = 0.5 * (lo + hi);
  ring.centre = view_.to_screen(ring.centre_image.x(), ring.centre_image.y());
  // Around the mesh's extent, a little out, so it never sits on the outline's vertices.
  ring.radius = float(0.5 * (hi - lo).maxCoeff() * view_.zoom * 1.15 + 14.0);
  const float d = ring.radius * 0.70710678f;
  ring.handle = ImVec2(ring.centre.x + d, ring.centre.y - d);  // top right
  ring.valid = true;
  return ring;
}

std::optional<ImVec2> StudioApp::mesh_centre_on_screen() const {
  const MeshRing ring = mesh_ring();
  if (!ring.valid) return std::nullopt;
  return ring.centre;
}

void StudioApp::update_shown_picture() {
  // Never wait for the decoder: until the current frame arrives, the last picture shown
  // stands in (the caption says so).
  const int f = session_->current;
  cv::Mat bgr = session_->cache().peek(f);
  if (!bgr.empty()) {
    shown_image_ = bgr;
    shown_frame_ = f;
  } else if (session_->cache().failed(f)) {
    shown_image_.release();
    shown_frame_ = f;
  }
  // The mesh belongs to the picture: while f is still being decoded, the stand-in picture
  // keeps its own frame's mesh, never f's mesh on another frame's picture (during a run the
  // view follows the worker faster than the decoder, and the two once drifted apart).
  mesh_frame_ = show_mesh_ && shown_frame_ >= 0 && session_->has_fit(shown_frame_) ? shown_frame_ : -1;
}

void StudioApp::render_scene(cv::Size size) {
  const int f = session_->current;
  const int m = mesh_frame_;  // f once its picture is shown
  renderer_->begin_frame(size, kViewBackground);
  if (!shown_image_.empty()) {
    ImageStyle style;
    style.smooth = view_.zoom < 3.0f;  // past 3× show pixels as blocks, for precise placement
    renderer_->draw_image(shown_image_, view_.image_rect(shown_image_.size()), style);
  }
  if (m >= 0 && show_synth_ && m == f && panel_ok_ && panel_frame_ == f && panel_b_ == session_->record(f).b &&
      !synth_source_.empty()) {
    // The texture model's face for this fit, mapped from the normalised frame onto the mesh.
    const FrameRecord& rec = session_->record(f);
    const NormalizedImage& image = trained_ ? trained_->image : *panel_image_;
    const Eigen::VectorXd g = session_->basis().shape(rec.b.tail(session_->basis().free_count()));
    renderer_->draw_textured_model(synth_source_, image.frontal_vertices(), view_.to_view_pixels(session_->vertices(f)),
                                   vertex_depth(pose_of(rec.b), g));
  }
  WireStyle wire;
  wire.line_width = 1.25f;
  wire.dot_radius = show_vertices_ ? 2.0f : 0.0f;
  wire.highlight_radius = 4.0f;
  if (m >= 0) {
    if (show_onion_ && session_->has_fit(m - 1))
      renderer_->draw_onion_skin(view_.to_view_pixels(session_->vertices(m - 1)), session_->record(m - 1).status,
                                 wire);
    const auto pts = view_.to_view_pixels(session_->vertices(m));
    renderer_->draw_wireframe(pts, session_->record(m).status, wire);
    std::vector<int> marked;
    if (auto it = session_->pins.find(m); it != session_->pins.end()) marked.assign(it->second.begin(), it->second.end());
    if (m == f && drag_ == Drag::vertex) marked.push_back(drag_vertex_);
    else if (m == f && hovered_vertex_ >= 0) marked.push_back(hovered_vertex_);
    if (!marked.empty()) renderer_->draw_highlights(pts, marked, wire);
  }
  // Back to the default framebuffer, where ImGui draws.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void StudioApp::draw_viewport() {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const cv::Size size(std::max(1, int(avail.x)), std::max(1, int(avail.y)));
  view_ = fit_view(origin, avail, session_->frame_size(), zoom_factor_, pan_);
  view_valid_ = true;
  view_size_ = size;

  update_shown_picture();
  // The hit area first, so this frame's hover is known before drawing the highlight.
  ImGui::InvisibleButton("##frame_view", avail,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  const bool activated = ImGui::IsItemActivated(), deactivated = ImGui::IsItemDeactivated();
  // Hover: the nearest vertex within grab reach.
  hovered_vertex_ = -1;
  const int f = session_->current;
  if (hovered && (!active || activated) && mesh_frame_ == f && !job_) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    float best = kGrabRadius * kGrabRadius;
    const Eigen::Matrix2Xd p = session_->vertices(f);
    for (int i = 0; i < p.cols(); ++i) {
      const ImVec2 s = view_.to_screen(p(0, i), p(1, i));
      const float d = (s.x - m.x) * (s.x - m.x) + (s.y - m.y) * (s.y - m.y);
      if (d < best) best = d, hovered_vertex_ = i;
    }
  }
  const MeshRing ring = mesh_ring();
  hovered_handle_ = Drag::none;
  if (hovered && (!active || activated) && hovered_vertex_ < 0 && ring.valid && !job_) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    const float r = std::hypot(m.x - ring.centre.x, m.y - ring.centre.y);
    if (std::abs(m.x - ring.handle.x) <= kHandleHalf + 2 && std::abs(m.y - ring.handle.y) <= kHandleHalf + 2)
      hovered_handle_ = Drag::scale;
    else if (std::abs(r - ring.radius) <= kRingReach)
      hovered_handle_ = Drag::rotate;
  }
  if (hovered && ImGui::GetIO().MouseWheel != 0 && !active && ImGui::GetIO().KeyCtrl && ring.valid && !job_) {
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
    const Eigen::Vector2d before = view_.to_image(m);
    zoom_factor_ = std::clamp(zoom_factor_ * std::pow(1.15f, ImGui::GetIO().MouseWheel), 0.25f, 16.0f);
    ViewTransform t = fit_view(origin, avail, session_->frame_size(), zoom_factor_, pan_);
    const ImVec2 after = t.to_screen(before.x(), before.y());
    pan_.x += m.x - after.x;
    pan_.y += m.y - after.y;
    view_ = fit_view(origin, avail, session_->frame_size(), zoom_factor_, pan_);
  }
  handle_view_mouse(active, activated, deactivated);

  render_scene(size);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const auto tex = reinterpret_cast<ImTextureID>(static_cast<intptr_t>(renderer_->target().color_texture()));
  dl->AddImage(tex, origin, ImVec2(origin.x + size.width, origin.y + size.height));
  // The ring and the scale handle: faint until the cursor is on them (or they are in use).
  const MeshRing shown_ring = mesh_ring();
  if (shown_ring.valid && !job_) {
    dl->PushClipRect(origin, ImVec2(origin.x + size.width, origin.y + size.height), true);
    const bool turning = drag_ == Drag::rotate || hovered_handle_ == Drag::rotate;
    const bool scaling = drag_ == Drag::scale || hovered_handle_ == Drag::scale;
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
  if (shown_frame_ == f && shown_image_.empty()) std::snprintf(picture, sizeof picture, "   (cannot be decoded)");
  else if (shown_frame_ != f && shown_frame_ >= 0)
    std::snprintf(picture, sizeof picture, "   (decoding…; frame %d and its mesh shown)", shown_frame_);
  else if (shown_frame_ != f) std::snprintf(picture, sizeof picture, "   (decoding…)");
  std::snprintf(caption, sizeof caption, "frame %d / %d   %s%s%s   %.0f%%%s", f, session_->frame_count() - 1,
                to_string(r.status), r.source.empty() ? "" : " · ", r.source.c_str(), 100.0 * view_.zoom, picture);
  const ImVec2 at(origin.x + 10, origin.y + 8);
  const ImVec2 ts = ImGui::CalcTextSize(caption);
  dl->AddRectFilled(ImVec2(at.x - 6, at.y - 3), ImVec2(at.x + ts.x + 6, at.y + ts.y + 3), IM_COL32(0, 0, 0, 160), 4);
  dl->AddText(at, IM_COL32(235, 235, 235, 255), caption);
  if (hovered_vertex_ >= 0 || hovered_handle_ != Drag::none) {
    char tip[32];
    if (hovered_vertex_ >= 0) std::snprintf(tip, sizeof tip, "vertex %d", hovered_vertex_);
    else std::snprintf(tip, sizeof tip, "%s", hovered_handle_ == Drag::rotate ? "turn (roll)" : "scale");
    const ImVec2 m = ImGui::GetIO().MousePos;
    dl->AddText(ImVec2(m.x + 12, m.y - 18), IM_COL32(255, 120, 255, 255), tip);
  }
}

void StudioApp::handle_view_mouse(bool active, bool activated, bool deactivated) {
  ImGuiIO& io = ImGui::GetIO();
  const int f = session_->current;
  if (activated) {
    drag_start_mouse_ = last_mouse_ = io.MousePos;
    drag_before_ = session_->record(f);
    sigma_before_ = session_->basis().shape_parameters();
    drag_start_b_ = session_->starting_fit(f);
    if (!io.MouseDown[0]) {
      drag_ = Drag::pan;
      unpin_vertex_ = io.MouseDown[1] ? hovered_vertex_ : -1;  // a right click (not a drag) unpins it
    } else if (job_) {
      drag_ = Drag::none;  // the fits are the worker's until it ends
      set_status("The fits are locked while a propagation runs (Esc cancels it).");
    } else if (hovered_vertex_ >= 0) {
      drag_ = Drag::vertex;
      drag_vertex_ = hovered_vertex_;
      drag_basis_.emplace(session_->basis());
      // Keep the grab offset, so the vertex does not jump to the cursor's hot spot.
      grab_offset_ = session_->vertices(f).col(drag_vertex_) - view_.to_image(io.MousePos);
    } else {
      // A modifier chooses first; without one the ring and its handle turn and scale.
      drag_ = io.KeyShift ? Drag::scale : io.KeyCtrl ? Drag::rotate : hovered_handle_ != Drag::none ? hovered_handle_ : Drag::move;
      const MeshRing ring = mesh_ring();
      drag_centre_ = ring.valid ? ring.centre_image : Eigen::Vector2d(pose_of(drag_start_b_).tx, pose_of(drag_start_b_).ty);
    }
  }
  if (active && drag_ != Drag::none && (io.MousePos.x != last_mouse_.x || io.MousePos.y != last_mouse_.y)) {
    const ImVec2 d(io.MousePos.x - drag_start_mouse_.x, io.MousePos.y - drag_start_mouse_.y);
    Eigen::VectorXd b = drag_start_b_;
    Pose p = pose_of(b);
    switch (drag_) {
      case Drag::pan:
        pan_.x += io.MousePos.x - last_mouse_.x;
        pan_.y += io.MousePos.y - last_mouse_.y;
        break;
      case Drag::move:
        p.tx += d.x / view_.zoom;
        p.ty += d.y / view_.zoom;
        set_pose(b, p);
        set_fit(b);
        break;
      case Drag::scale:
      case Drag::rotate: {
        // The lever from the mesh centre to the cursor, at the press and now (screen pixels).
        const ImVec2 c = view_.to_screen(drag_centre_.x(), drag_centre_.y());
        const Eigen::Vector2d a(drag_start_mouse_.x - c.x, drag_start_mouse_.y - c.y);
        const Eigen::Vector2d e(io.MousePos.x - c.x, io.MousePos.y - c.y);
        if (a.norm() < kMinLever || e.norm() < kMinLever) {
          // Pressed on the centre: no lever to read, so the motion itself sets the amount.
          if (drag_ == Drag::scale) turn_about(p, drag_centre_, 0.0, std::exp(-0.005 * d.y));
          else turn_about(p, drag_centre_, 0.005 * d.x, 1.0);
        } else if (drag_ == Drag::scale) {
          turn_about(p, drag_centre_, 0.0, e.norm() / a.norm());
        } else {
          turn_about(p, drag_centre_, std::atan2(e.y(), e.x()) - std::atan2(a.y(), a.x()), 1.0);
        }
        set_pose(b, p);
        set_fit(b);
        break;
      }
      case Drag::vertex: {
        // The drag's least squares (fit/drag_fit.h), always from the drag-start fit and σ,
        // so the result depends on where the cursor is, not on the path it took.
        std::vector<int> pinned;
        if (auto it = session_->pins.find(f); it != session_->pins.end()) pinned.assign(it->second.begin(), it->second.end());
        const Eigen::Vector2d cursor = view_.to_image(io.MousePos) + grab_offset_;
        const DragFitResult fit = fit_vertex_drag(*drag_basis_, drag_start_b_, drag_vertex_, cursor, pinned, shape_unlocked_);
        if (shape_unlocked_) session_->set_sigma(fit.sigma);  // first, so the record is projected with the new σ
        set_fit(fit.b);
        if (fit.held_by_face && fit.dragged_miss > 1.0) {
          // No unit moves this vertex: it stops short rather than move the whole face (drag_fit.h).
          char text[240];
          std::snprintf(text, sizeof text,
                        "Vertex %d stops %.1f px short: none of the free animation units moves it, so only Shape "
                        "(or moving the whole mesh) can.",
                        drag_vertex_, fit.dragged_miss);
          set_status(text);
        }
        break;
      }
      case Drag::none:
        break;
    }
    last_mouse_ = io.MousePos;
  }
  if (deactivated) {
    const float moved = std::hypot(io.MousePos.x - drag_start_mouse_.x, io.MousePos.y - drag_start_mouse_.y);
    if (drag_ == Drag::pan && unpin_vertex_ >= 0 && moved < 3.0f) {
      auto it = session_->pins.find(f);
      if (it != session_->pins.end() && it->second.erase(unpin_vertex_))
        set_status("Unpinned vertex " + std::to_string(unpin_vertex_) + ".");
      else
        set_status("Vertex " + std::to_string(unpin_vertex_) + " is not pinned (a drag pins the vertex it moves).");
    }
    unpin_vertex_ = -1;
    if (drag_ == Drag::vertex && session_->record(f).b.size()) {
      end_vertex_drag();
    } else if (drag_ == Drag::move || drag_ == Drag::scale || drag_ == Drag::rotate) {
      push_step(drag_ == Drag::move ? "move mesh" : drag_ == Drag::scale ? "scale mesh" : "roll mesh", drag_before_);
    }
    drag_ = Drag::none;
    drag_vertex_ = -1;
  }
}

}  // namespace candide::gui
