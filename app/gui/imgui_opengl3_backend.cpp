// Dear ImGui's OpenGL3 backend, compiled here rather than taken from Debian's libimgui.a:
// the prebuilt one loads libGL through GLX and fails under OSMesa (engine/README.md, "Rendering and GL"). With
// IMGUI_IMPL_OPENGL_LOADER_CUSTOM it calls GL through whatever declarations precede it —
// glad's pointers, which each GlContext loads when made current — so the same backend draws
// into a GLFW window and into an OSMesa buffer.
#include <glad/gl.h>
#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#include "/usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp"
