#include "gui/widget_registry.h"

#include <cstring>

namespace candide::gui {

void WidgetRegistry::note(const char* label) {
  const char* hash = std::strstr(label, "##");
  const std::string key = hash ? std::string(label, hash) : std::string(label);
  // Only the part a person can see: a widget scrolled out of its panel is not clickable, and
  // a click at its unclipped centre would land on whatever is drawn there instead.
  if (!ImGui::IsItemVisible()) return;
  const ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 lo = draw->GetClipRectMin(), hi = draw->GetClipRectMax();
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  const ImVec2 min(a.x > lo.x ? a.x : lo.x, a.y > lo.y ? a.y : lo.y);
  const ImVec2 max(b.x < hi.x ? b.x : hi.x, b.y < hi.y ? b.y : hi.y);
  if (min.x >= max.x || min.y >= max.y) return;
  rects_[key] = {min, max};
}

std::optional<ImVec2> WidgetRegistry::centre(const std::string& label) const {
  auto it = rects_.find(label);
  if (it == rects_.end()) return std::nullopt;
  const auto& [a, b] = it->second;
  return ImVec2(0.5f * (a.x + b.x), 0.5f * (a.y + b.y));
}

WidgetRegistry& widgets() {
  static WidgetRegistry registry;
  return registry;
}

bool tracked_button(const char* label, const ImVec2& size) {
  const bool pressed = ImGui::Button(label, size);
  widgets().note(label);
  return pressed;
}

bool tracked_header(const char* label, int flags) {
  const bool open = ImGui::CollapsingHeader(label, flags);
  widgets().note(label);
  return open;
}

}  // namespace candide::gui
