#include "gui/gui_style.h"

#include <glad/gl.h>
#include <GLFW/glfw3.h>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <imgui.h>

#include "candide/render/overlay_style.h"

namespace candide::gui {

void apply_studio_style() {
  ImGuiIO& io = ImGui::GetIO();
  const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  // Latin-1 for the labels and units (°, ·), plus the arrows, dashes and the ellipsis.
  static const ImWchar ranges[] = {0x0020, 0x00FF, 0x2013, 0x2014, 0x2022, 0x2022, 0x2026, 0x2026,
                                   0x2190, 0x2193, 0};
  if (std::filesystem::exists(font)) io.Fonts->AddFontFromFileTTF(font, 15.0f, nullptr, ranges);

  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 0;
  s.FrameRounding = 3;
  s.GrabRounding = 3;
  s.WindowBorderSize = 1;
  s.FramePadding = ImVec2(7, 4);
  s.ItemSpacing = ImVec2(7, 5);
  s.WindowPadding = ImVec2(9, 7);
  ImVec4* c = s.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(0.13f, 0.14f, 0.16f, 1.0f);
  c[ImGuiCol_ChildBg] = c[ImGuiCol_WindowBg];
  c[ImGuiCol_MenuBarBg] = ImVec4(0.10f, 0.11f, 0.12f, 1.0f);
  c[ImGuiCol_TitleBg] = c[ImGuiCol_TitleBgActive] = ImVec4(0.10f, 0.11f, 0.12f, 1.0f);
  c[ImGuiCol_Border] = ImVec4(0.22f, 0.23f, 0.26f, 1.0f);
  c[ImGuiCol_FrameBg] = ImVec4(0.19f, 0.20f, 0.23f, 1.0f);
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.24f, 0.26f, 0.30f, 1.0f);
  c[ImGuiCol_FrameBgActive] = ImVec4(0.28f, 0.30f, 0.35f, 1.0f);
  c[ImGuiCol_Button] = ImVec4(0.22f, 0.24f, 0.28f, 1.0f);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.26f, 0.42f, 0.60f, 1.0f);
  c[ImGuiCol_ButtonActive] = ImVec4(0.20f, 0.50f, 0.78f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.20f, 0.22f, 0.26f, 1.0f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.26f, 0.42f, 0.60f, 1.0f);
  c[ImGuiCol_SliderGrab] = ImVec4(0.35f, 0.65f, 0.95f, 1.0f);
  c[ImGuiCol_SliderGrabActive] = ImVec4(0.50f, 0.78f, 1.0f, 1.0f);
  c[ImGuiCol_CheckMark] = ImVec4(0.45f, 0.75f, 1.0f, 1.0f);
  c[ImGuiCol_PlotHistogram] = ImVec4(0.35f, 0.65f, 0.95f, 1.0f);
}

void map_glfw_keys() {
  ImGuiIO& io = ImGui::GetIO();
  io.KeyMap[ImGuiKey_Tab] = GLFW_KEY_TAB;
  io.KeyMap[ImGuiKey_LeftArrow] = GLFW_KEY_LEFT;
  io.KeyMap[ImGuiKey_RightArrow] = GLFW_KEY_RIGHT;
  io.KeyMap[ImGuiKey_UpArrow] = GLFW_KEY_UP;
  io.KeyMap[ImGuiKey_DownArrow] = GLFW_KEY_DOWN;
  io.KeyMap[ImGuiKey_PageUp] = GLFW_KEY_PAGE_UP;
  io.KeyMap[ImGuiKey_PageDown] = GLFW_KEY_PAGE_DOWN;
  io.KeyMap[ImGuiKey_Home] = GLFW_KEY_HOME;
  io.KeyMap[ImGuiKey_End] = GLFW_KEY_END;
  io.KeyMap[ImGuiKey_Insert] = GLFW_KEY_INSERT;
  io.KeyMap[ImGuiKey_Delete] = GLFW_KEY_DELETE;
  io.KeyMap[ImGuiKey_Backspace] = GLFW_KEY_BACKSPACE;
  io.KeyMap[ImGuiKey_Space] = GLFW_KEY_SPACE;
  io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
  io.KeyMap[ImGuiKey_Escape] = GLFW_KEY_ESCAPE;
  io.KeyMap[ImGuiKey_KeyPadEnter] = GLFW_KEY_KP_ENTER;
  io.KeyMap[ImGuiKey_A] = GLFW_KEY_A;
  io.KeyMap[ImGuiKey_C] = GLFW_KEY_C;
  io.KeyMap[ImGuiKey_V] = GLFW_KEY_V;
  io.KeyMap[ImGuiKey_X] = GLFW_KEY_X;
  io.KeyMap[ImGuiKey_Y] = GLFW_KEY_Y;
  io.KeyMap[ImGuiKey_Z] = GLFW_KEY_Z;
}

void clear_to_window_background() {
  const ImVec4 c = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  glClearColor(c.x, c.y, c.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

bool view_drawn_by_copy() {
  static const bool before = [] {
    const char* v = std::getenv("CANDIDE_GUI_VIEW_PASSES");
    return v && std::string(v) == "copy";
  }();
  return before;
}

ImVec4 status_text_colour(FrameStatus s) {
  const Rgba c = status_colour(s);
  return ImVec4(c.r, c.g, c.b, 1.0f);
}

}  // namespace candide::gui
