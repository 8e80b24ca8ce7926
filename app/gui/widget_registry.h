#pragma once
// Where each labelled widget was drawn this frame, so a script can click "Auto-fit" by name
// instead of by coordinates that break whenever the layout changes.
#include <imgui.h>
#include <map>
#include <optional>
#include <string>

namespace candide::gui {

class WidgetRegistry {
 public:
  // Records the visible part of the last item's rectangle under `label` (the text before any
  // "##"); an item scrolled out of sight is not recorded.
  void note(const char* label);
  // Records a rectangle drawn by hand (a menu title, a handle in the frame view).
  void note_rect(const std::string& label, ImVec2 min, ImVec2 max) { rects_[label] = {min, max}; }
  // Forgets the previous frame's widgets; widgets not drawn this frame cannot be clicked.
  void begin_frame() { rects_.clear(); }
  std::optional<ImVec2> centre(const std::string& label) const;

 private:
  std::map<std::string, std::pair<ImVec2, ImVec2>> rects_;
};

// The registry of the running GUI (one GUI per process).
WidgetRegistry& widgets();

// A labelled button that is also recorded for scripts.
bool tracked_button(const char* label, const ImVec2& size = ImVec2(0, 0));
// A collapsing header that is also recorded (a script opens or closes it by clicking).
bool tracked_header(const char* label, int flags = 0);

}  // namespace candide::gui
