#version 330 core
// The source image's colour at the landmark-interpolated UV (affine per triangle, as the
// piecewise-affine warp of the normalised image).
in vec2 uv;

uniform sampler2D source;

out vec4 colour;

void main() {
  colour = vec4(texture(source, uv).rgb, 1.0);
}
