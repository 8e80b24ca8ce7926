#version 330 core
// The textured model: each mesh vertex at its target image point (pixel centres, as the
// landmarks), with the depth prepared on the CPU (nearer is smaller, in [-1,1]) and the UV of
// its landmark in the source image.
layout(location = 0) in vec2 position;
layout(location = 1) in float depth;
layout(location = 2) in vec2 texcoord;

uniform vec2 target_size;
uniform float y_sign;  // 1 off-screen, -1 in a window's framebuffer (image.vert)

out vec2 uv;

void main() {
  uv = texcoord;
  gl_Position = vec4((position.x + 0.5) / target_size.x * 2.0 - 1.0,
                     y_sign * ((position.y + 0.5) / target_size.y * 2.0 - 1.0), depth, 1.0);
}
