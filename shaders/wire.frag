#version 330 core
// Cuts a dot's square to a disc; edges (local = 0) pass unchanged.
in vec2 local;
in vec4 colour_v;

out vec4 colour;

void main() {
  if (dot(local, local) > 1.0) discard;
  colour = colour_v;
}
