#pragma once
// What the frame view draws in one UI frame, and the drawing of it. The viewport panel takes
// the description while ImGui builds the frame; the pixels are drawn later, when ImGui's draw
// lists are rendered, by a draw callback straight into the window's framebuffer at the view's
// place. Under llvmpipe every pass over a pixel costs: the older way drew the scene into an
// off-screen target (a clear and the scene) and then copied all of it into the window (one
// more pass over the largest panel). Describing first keeps the picture the one the panel
// saw when it placed the ring and the caption, whatever later panels change in the frame.
#include <Eigen/Core>
#include <imgui.h>
#include <opencv2/core.hpp>
#include <vector>

#include "candide/io/frame_table.h"
#include "candide/render/overlay_style.h"
#include "candide/render/scene_renderer.h"

namespace candide::gui {

struct ViewScene {
  ImVec2 origin{0, 0};  // the view's top-left corner on the screen (ImGui's coordinates)
  cv::Size size;        // the view's size in screen pixels; the scene's pixels are these
  Rgba background;
  cv::Mat image;  // the picture shown (may be empty: no frame decoded yet, or undecodable)
  long picture_serial = 0;  // ViewState's: a new value is a new picture
  cv::Rect2f image_rect;
  bool smooth = true;
  // The texture model's face mapped onto the mesh (View → Synthesised face).
  bool textured = false;
  cv::Mat synth_source;
  Eigen::Matrix2Xd source_points;  // in the normalised frame; drawn at `points`
  Eigen::VectorXd depth;
  // The previous frame's mesh, faint (View → Onion skin), then this picture's own mesh.
  bool onion = false, mesh = false;
  Eigen::Matrix2Xd onion_points, points;
  FrameStatus onion_status = FrameStatus::none, status = FrameStatus::none;
  std::vector<int> marked;  // highlighted vertices: the pins, the dragged or hovered one
  WireStyle wire;
  SceneRenderer* renderer = nullptr;  // set by add_view_scene_callback, for the callback
  // The picture in GL, uploaded when picture_serial moves on: under llvmpipe an upload is a
  // conversion of every pixel, and most UI frames (a drag, a hover) show the same picture.
  GlTexture picture;
  long uploaded_serial = -1;
};

// Draws `scene` with the renderer's current picture begun (begin_frame or begin_in_view).
void draw_view_scene(SceneRenderer& renderer, ViewScene& scene);

// Adds to `list` the draw callback that draws `scene` with `renderer` into the framebuffer
// ImGui renders to, at the scene's place, then restores ImGui's render state. Both must live
// until the frame's draw data has been rendered.
void add_view_scene_callback(ImDrawList* list, ViewScene& scene, SceneRenderer& renderer);

}  // namespace candide::gui
