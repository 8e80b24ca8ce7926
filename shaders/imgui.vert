#version 330 core
// Dear ImGui's vertices (app/gui/imgui_gl_renderer.cpp): positions in ImGui's display
// coordinates (y down), mapped to clip space by `projection`; colours are RGBA bytes, which
// the vertex layout normalises to [0,1].
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 texcoord;
layout(location = 2) in vec4 colour;

uniform mat4 projection;

out vec2 uv;
out vec4 tint;

void main() {
  uv = texcoord;
  tint = colour;
  gl_Position = projection * vec4(position, 0.0, 1.0);
}
