#include "gui/widget_registry.h"

#include <cstring>

namespace candide::gui {

void WidgetRegistry::note(const char* label) {
  const char* hash = std::strstr(label, "##");
  const std::string key = hash ? std::string(label, hash) : std::string(label);
  rects_[key] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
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
