// The frame view: the video frame with the wireframe, drawn by the scene renderer into its
// off-screen target at the view's size and shown with ImGui::Image; and the mouse editing on
// it — drag a vertex (least squares on the pinned vertices keeps it a Candide face), drag
// the mesh (move; Shift scales, Ctrl rolls), wheel zooms, right/middle drag pans.
#include <glad/gl.h>
#include <cmath>
#include <cstdint>

#include "gui/studio_app.h"
#include "gui/widget_registry.h"
#include "io/landmark_fit.h"

namespace candide::gui {

namespace {
constexpr float kGrabRadius = 8.0f;  // screen pixels within which a press takes a vertex
// Weights of the drag's least squares: the dragged vertex leads, the pinned ones hold, and
// every other vertex gets a whisper of weight so that freedom the pins leave open (a single
// dragged vertex could be met by any mix of pose and AUs) is spent keeping the rest of the
// mesh where it was, not on an arbitrary least-norm step.
constexpr double kDraggedWeight = 4.0, kPinnedWeight = 1.0, kOtherWeight = 1e-4;
const Rgba kViewBackground{0.09f, 0.09f, 0.10f, 1.0f};
}  // namespace

void StudioApp::render_scene(cv::Size size) {
  const int f = session_->current;
  renderer_->begin_frame(size, kViewBackground);
  const cv::Mat& bgr = session_->cache().get(f);
  if (!bgr.empty()) {
    ImageStyle style;
    style.smooth = view_.zoom < 3.0f;  // past 3× show pixels as blocks, for precise placement
    renderer_->draw_image(bgr, view_.image_rect(bgr.size()), style);
  }
  WireStyle wire;
  wire.line_width = 1.25f;
  wire.dot_radius = show_vertices_ ? 2.0f : 0.0f;
  wire.highlight_radius = 4.0f;
  if (show_mesh_) {
    if (show_onion_ && session_->has_fit(f - 1))
      renderer_->draw_onion_skin(view_.to_view_pixels(session_->record(f - 1).landmarks), session_->record(f - 1).status,
                                 wire);
    if (session_->has_fit(f)) {
      const auto pts = view_.to_view_pixels(session_->record(f).landmarks);
      renderer_->draw_wireframe(pts, session_->record(f).status, wire);
      std::vector<int> marked;
      if (auto it = session_->pins.find(f); it != session_->pins.end()) marked.assign(it->second.begin(), it->second.end());
      if (drag_ == Drag::vertex) marked.push_back(drag_vertex_);
      else if (hovered_vertex_ >= 0) marked.push_back(hovered_vertex_);
      if (!marked.empty()) renderer_->draw_highlights(pts, marked, wire);
    }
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

  // The hit area first, so this frame's hover is known before drawing the highlight.
  ImGui::InvisibleButton("##frame_view", avail,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  const bool activated = ImGui::IsItemActivated(), deactivated = ImGui::IsItemDeactivated();
  // Hover: the nearest vertex within grab reach.
  hovered_vertex_ = -1;
  const int f = session_->current;
  if (hovered && (!active || activated) && session_->has_fit(f) && show_mesh_ && !job_) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    float best = kGrabRadius * kGrabRadius;
    const auto& p = session_->record(f).landmarks;
    for (int i = 0; i < p.cols(); ++i) {
      const ImVec2 s = view_.to_screen(p(0, i), p(1, i));
      const float d = (s.x - m.x) * (s.x - m.x) + (s.y - m.y) * (s.y - m.y);
      if (d < best) best = d, hovered_vertex_ = i;
    }
  }
  if (hovered && ImGui::GetIO().MouseWheel != 0 && !active) {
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

  // A caption in the corner: frame, status, zoom. Drawn by ImGui so it stays crisp.
  const FrameRecord& r = session_->record(f);
  char caption[160];
  std::snprintf(caption, sizeof caption, "frame %d / %d   %s%s%s   %.0f%%", f, session_->frame_count() - 1,
                to_string(r.status), r.source.empty() ? "" : " · ", r.source.c_str(), 100.0 * view_.zoom);
  const ImVec2 at(origin.x + 10, origin.y + 8);
  const ImVec2 ts = ImGui::CalcTextSize(caption);
  dl->AddRectFilled(ImVec2(at.x - 6, at.y - 3), ImVec2(at.x + ts.x + 6, at.y + ts.y + 3), IM_COL32(0, 0, 0, 160), 4);
  dl->AddText(at, IM_COL32(235, 235, 235, 255), caption);
  if (hovered_vertex_ >= 0) {
    char tip[32];
    std::snprintf(tip, sizeof tip, "vertex %d", hovered_vertex_);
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
    drag_start_b_ = session_->starting_fit(f);
    if (!io.MouseDown[0]) {
      drag_ = Drag::pan;
    } else if (job_) {
      drag_ = Drag::none;  // the fits are the worker's until it ends
      set_status("The fits are locked while a propagation runs (Esc cancels it).");
    } else if (hovered_vertex_ >= 0) {
      drag_ = Drag::vertex;
      drag_vertex_ = hovered_vertex_;
      drag_targets_ = session_->record(f).landmarks;
      // Keep the grab offset, so the vertex does not jump to the cursor's hot spot.
      grab_offset_ = drag_targets_.col(drag_vertex_) - view_.to_image(io.MousePos);
    } else {
      drag_ = io.KeyShift ? Drag::scale : io.KeyCtrl ? Drag::rotate : Drag::move;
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
        p.scale *= std::exp(-0.005 * d.y);  // up grows, like a zoom handle
        set_pose(b, p);
        set_fit(b);
        break;
      case Drag::rotate:
        p.rz -= 0.25 * d.x;  // rolls with the cursor, as if turning a dial
        set_pose(b, p);
        set_fit(b);
        break;
      case Drag::vertex: {
        const int n = static_cast<int>(drag_targets_.cols());
        std::vector<double> w(n, kOtherWeight);
        if (auto it = session_->pins.find(f); it != session_->pins.end())
          for (int v : it->second) w[v] = kPinnedWeight;
        w[drag_vertex_] = kDraggedWeight;
        Eigen::Matrix2Xd target = drag_targets_;
        target.col(drag_vertex_) = view_.to_image(io.MousePos) + grab_offset_;
        // Starting from the last solution keeps each frame's solve to a few iterations.
        set_fit(fit_landmarks(session_->basis(), target, &w, session_->record(f).b).b);
        break;
      }
      case Drag::none:
        break;
    }
    last_mouse_ = io.MousePos;
  }
  if (deactivated) {
    if (drag_ == Drag::vertex && session_->record(f).b.size()) {
      session_->pins[f].insert(drag_vertex_);
      push_step("drag vertex " + std::to_string(drag_vertex_), drag_before_);
    } else if (drag_ == Drag::move || drag_ == Drag::scale || drag_ == Drag::rotate) {
      push_step(drag_ == Drag::move ? "move mesh" : drag_ == Drag::scale ? "scale mesh" : "roll mesh", drag_before_);
    }
    drag_ = Drag::none;
    drag_vertex_ = -1;
  }
}

}  // namespace candide::gui
