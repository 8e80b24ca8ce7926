#version 330 core
// One ImGui draw command: the vertex colour times its texture (the font atlas, whose white
// texel draws untextured shapes, or a picture such as the video frame).
in vec2 uv;
in vec4 tint;

uniform sampler2D atlas;

out vec4 colour;

void main() {
  colour = tint * texture(atlas, uv);
}
