#version 330 core
// Wireframe edges (thin quads) and vertex dots (small squares cut round in wire.frag).
// Positions are image pixels in OpenCV's convention: integer coordinates are pixel centres,
// the same as the landmarks, so a point at (3, 4) lands on pixel column 3, row 4 (GL row 0 is
// the image's top row, as in image.vert).
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 corner;  // dots: where in the dot's square, in [-1,1]²; edges: 0
layout(location = 2) in vec4 colour_in;

uniform vec2 target_size;
uniform float y_sign;  // 1 off-screen, -1 in a window's framebuffer (image.vert)
uniform float layer_depth;  // one value per layer, so each pixel of a layer blends once

out vec2 local;
out vec4 colour_v;

void main() {
  local = corner;
  colour_v = colour_in;
  gl_Position = vec4((position.x + 0.5) / target_size.x * 2.0 - 1.0,
                     y_sign * ((position.y + 0.5) / target_size.y * 2.0 - 1.0), layer_depth, 1.0);
}
