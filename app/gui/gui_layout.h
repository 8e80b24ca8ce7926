#pragma once
// Where the panels go: fixed regions computed from the display size each frame, so the
// layout is the same in every run (scripts and goldens rely on it) and needs no ini file.
#include <imgui.h>
#include <initializer_list>

namespace candide::gui {

struct Region {
  ImVec2 pos, size;
};

struct Layout {
  Region toolbar, viewport, side, timeline, status;
};

inline constexpr float kSideWidth = 350;
inline constexpr float kToolbarHeight = 38;
inline constexpr float kTimelineHeight = 150;
inline constexpr float kStatusHeight = 26;

// `toolbar_rows`: the rows the toolbar wrapped onto when last drawn (a narrow window wraps
// it rather than push Save and the frame field off-screen).
inline Layout layout_for(ImVec2 display, int toolbar_rows = 1) {
  const float menu = ImGui::GetFrameHeight();
  const float toolbar = kToolbarHeight + float(toolbar_rows - 1) * ImGui::GetFrameHeightWithSpacing();
  const float top = menu + toolbar;
  const float bottom = display.y - kTimelineHeight - kStatusHeight;
  Layout l;
  l.toolbar = {{0, menu}, {display.x, toolbar}};
  l.viewport = {{0, top}, {display.x - kSideWidth, bottom - top}};
  l.side = {{display.x - kSideWidth, top}, {kSideWidth, bottom - top}};
  l.timeline = {{0, bottom}, {display.x, kTimelineHeight}};
  l.status = {{0, display.y - kStatusHeight}, {display.x, kStatusHeight}};
  return l;
}

// The width a row of buttons with these labels takes (plus `extra` for other widgets), for a
// panel that wraps or right-aligns a group of them.
inline float buttons_width(std::initializer_list<const char*> labels, float extra = 0) {
  const ImGuiStyle& st = ImGui::GetStyle();
  float w = extra;
  for (const char* l : labels) w += ImGui::CalcTextSize(l, nullptr, true).x + 2 * st.FramePadding.x + st.ItemSpacing.x;
  return w;
}

// A modal prompt in the middle of the display, `width_em` font heights wide at most, that
// keeps its size and place while open (a button must not move under a pointer on its way).
inline bool begin_centred_modal(const char* title, float width_em) {
  ImGui::OpenPopup(title);
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(display.x - 2 * em < width_em * em ? display.x - 2 * em : width_em * em, 0), ImGuiCond_Always);
  return ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove);
}

inline void place(const Region& r) {
  ImGui::SetNextWindowPos(r.pos);
  ImGui::SetNextWindowSize(r.size);
}

}  // namespace candide::gui
