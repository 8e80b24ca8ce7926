#version 330 core
// A textured rectangle (the video frame, a panel). Positions are output pixels in edge
// coordinates: (0,0) is the top-left corner of the top-left pixel, (W,H) the bottom-right
// corner, so a rectangle {0,0,W,H} covers the output exactly, pixel for pixel. The output's
// GL row 0 is the image's top row (NDC y = -1 at the top), so reading it back needs no flip
// and the target texture shows upright wherever texture row 0 is drawn at the top.
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 texcoord;

uniform vec2 target_size;
// 1 for an off-screen target (its GL row 0 is the image's top row, as above); -1 for a
// window's framebuffer, whose GL row 0 is its bottom row (SceneRenderer::begin_in_view).
uniform float y_sign;

out vec2 uv;

void main() {
  uv = texcoord;
  gl_Position = vec4(position.x / target_size.x * 2.0 - 1.0, y_sign * (position.y / target_size.y * 2.0 - 1.0), 0.0, 1.0);
}
