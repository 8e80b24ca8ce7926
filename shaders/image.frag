#version 330 core
// Shows an image: colour, grey (one channel shown as grey) or float values mapped to [0,1]
// by value_scale and value_offset (a residual with 0 at mid-grey, say). With a mask, pixels
// outside it (mask < 0.5) take outside_colour, as the normalised texture has no value there.
in vec2 uv;

uniform sampler2D image;
uniform sampler2D mask;
uniform bool grey;
uniform bool use_mask;
uniform float value_scale;
uniform float value_offset;
uniform vec4 outside_colour;

out vec4 colour;

void main() {
  if (use_mask && texture(mask, uv).r < 0.5) {
    colour = outside_colour;
    return;
  }
  vec4 t = texture(image, uv);
  vec3 rgb = grey ? vec3(t.r) : t.rgb;
  colour = vec4(clamp(rgb * value_scale + value_offset, 0.0, 1.0), 1.0);
}
