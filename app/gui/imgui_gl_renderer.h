#pragma once
// Draws Dear ImGui's draw lists with GL 3.3 core, through glad's loader, so the same code
// draws into a GLFW window and into an OSMesa buffer (engine/README.md, "Rendering and GL").
// Our own renderer backend rather than the one Debian ships as example source: that copy lives
// under /usr/share/doc, which slim images leave out. Construct it after ImGui's context and
// fonts exist, with the GL context current; it owns the font atlas texture.
#include <imgui.h>
#include <memory>

namespace candide {
class ShaderProgram;
}

namespace candide::gui {

class ImGuiGlRenderer {
 public:
  ImGuiGlRenderer();
  ~ImGuiGlRenderer();
  ImGuiGlRenderer(const ImGuiGlRenderer&) = delete;
  ImGuiGlRenderer& operator=(const ImGuiGlRenderer&) = delete;

  // Draws one frame's lists into the bound framebuffer, whose size is the display size times
  // its framebuffer scale. Leaves the GL state it changes as it found it.
  void render(const ImDrawData* data);

 private:
  void set_state(const ImDrawData* data, int fb_width, int fb_height);
  std::unique_ptr<ShaderProgram> program_;
  int projection_ = -1, atlas_ = -1;
  unsigned vertex_array_ = 0, vertex_buffer_ = 0, index_buffer_ = 0, font_texture_ = 0;
};

}  // namespace candide::gui
