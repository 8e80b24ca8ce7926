#pragma once
// The look: a dark theme with the status colours as accents, and DejaVu Sans (Debian's
// fonts-dejavu-core) with the arrows the labels use; ImGui's built-in font when it is absent.
namespace candide::gui {

// Call after ImGui::CreateContext and before the first frame.
void apply_studio_style();

// ImGui's key map for GLFW key codes, for the headless player (the GLFW backend sets the
// same map in a window).
void map_glfw_keys();

}  // namespace candide::gui
