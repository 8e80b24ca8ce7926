#include "gui/view_scene.h"

#include <cmath>

namespace candide::gui {

void draw_view_scene(SceneRenderer& renderer, ViewScene& scene) {
  if (!scene.image.empty()) {
    if (scene.uploaded_serial != scene.picture_serial) {
      scene.picture.upload(scene.image);
      scene.uploaded_serial = scene.picture_serial;
    }
    ImageStyle style;
    style.smooth = scene.smooth;
    renderer.draw_image(scene.picture, scene.image_rect, style);
  }
  if (scene.textured)
    renderer.draw_textured_model(scene.synth_source, scene.source_points, scene.points, scene.depth);
  if (scene.onion) renderer.draw_onion_skin(scene.onion_points, scene.onion_status, scene.wire);
  if (scene.mesh) {
    renderer.draw_wireframe(scene.points, scene.status, scene.wire);
    if (!scene.marked.empty()) renderer.draw_highlights(scene.points, scene.marked, scene.wire);
  }
}

namespace {
void draw_in_place(const ImDrawList*, const ImDrawCmd* cmd) {
  ViewScene& scene = *static_cast<ViewScene*>(cmd->UserCallbackData);
  const ImDrawData* data = ImGui::GetDrawData();
  const ImVec2 scale = data->FramebufferScale, at = data->DisplayPos;
  // Screen rectangles in framebuffer pixels (a display that scales has more of them than the
  // scene has; the viewport maps the scene's own pixels onto them).
  const auto pixels = [&](float x0, float y0, float x1, float y1) {
    const int l = int(std::lround((x0 - at.x) * scale.x)), t = int(std::lround((y0 - at.y) * scale.y));
    return cv::Rect(l, t, int(std::lround((x1 - at.x) * scale.x)) - l, int(std::lround((y1 - at.y) * scale.y)) - t);
  };
  const cv::Rect view = pixels(scene.origin.x, scene.origin.y, scene.origin.x + scene.size.width,
                               scene.origin.y + scene.size.height);
  // The panel's clip when the callback was added: its content, inside the window's outline.
  const cv::Rect clip = pixels(cmd->ClipRect.x, cmd->ClipRect.y, cmd->ClipRect.z, cmd->ClipRect.w);
  // The framebuffer's height rounded as ImGuiGlRenderer rounds it, so both agree on row 0.
  const int framebuffer_height = int(data->DisplaySize.y * scale.y);
  scene.renderer->begin_in_view(view, clip, framebuffer_height, scene.size, scene.background);
  draw_view_scene(*scene.renderer, scene);
}
}  // namespace

void add_view_scene_callback(ImDrawList* list, ViewScene& scene, SceneRenderer& renderer) {
  scene.renderer = &renderer;
  list->AddCallback(draw_in_place, &scene);
  list->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

}  // namespace candide::gui
