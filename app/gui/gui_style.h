#pragma once
// The look: a dark theme with the status colours as accents, and DejaVu Sans (Debian's
// fonts-dejavu-core) with the arrows the labels use; ImGui's built-in font when it is absent.
#include <imgui.h>

#include "candide/core/frame_record.h"

namespace candide::gui {

// Call after ImGui::CreateContext and before the first frame.
void apply_studio_style();

// A frame status's colour (the timeline's and the overlay's) for text.
ImVec4 status_text_colour(FrameStatus s);

// Clears the bound framebuffer to the panels' background colour. The viewport window has no
// background of its own (the scene covers it), so what shows at its edges is this colour.
void clear_to_window_background();

// CANDIDE_GUI_VIEW_PASSES=copy: the scene drawn the previous way, into the off-screen target
// and copied into the window (view_scene.h), for the benchmark that compares the two in one run.
bool view_drawn_by_copy();

// ImGui's key map for GLFW key codes, for the headless player (the GLFW backend sets the
// same map in a window).
void map_glfw_keys();

}  // namespace candide::gui
