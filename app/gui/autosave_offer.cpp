// The "Recover unsaved work?" prompt (autosave_offer.h): where the autosave is and how much it
// holds; Restore or Not now (Esc) close it.
#include <GLFW/glfw3.h>
#include <filesystem>
#include <imgui.h>

#include "gui/autosave_offer.h"
#include "gui/widget_registry.h"

namespace candide::gui {

Requests draw_autosave_offer(AutosaveState& autosave, const Session& session) {
  Requests asked;
  ImGui::OpenPopup("Recover unsaved work?");
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal("Recover unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return asked;
  const std::string autosave_path = Session::autosave_path_for(session.project_path);
  ImGui::Text(std::filesystem::exists(session.project_path) ? "An autosave newer than the project was found:"
                                                            : "An autosave of this video was found:");
  ImGui::TextDisabled("%s (%d fitted frames)", autosave_path.c_str(), autosave.offered_frames);
  ImGui::Text("The last session probably ended without saving.");
  if (tracked_button("Restore autosave")) {
    asked.push_back(request::RestoreAutosave{});
    autosave.offer = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (tracked_button("Not now") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) {  // Esc: not now
    autosave.offer = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  return asked;
}

}  // namespace candide::gui
