// Saving: Ctrl+S, the toolbar's Save, File → Save project / Save project as…, and the Save of
// the Unsaved changes prompt. A project never saved yet is not written without asking: the
// first save proposes a place beside the video (the Save As prompt, or the path field of
// the Unsaved changes prompt), and every save says where it wrote. A save then removes what
// it supersedes beside the project (project_tidying.h).
#include <GLFW/glfw3.h>
#include <filesystem>

#include "gui/gui_layout.h"
#include "gui/project_tidying.h"
#include "gui/studio_app.h"
#include "gui/widget_registry.h"
#include "candide/util/input_error.h"

namespace candide::gui {

namespace fs = std::filesystem;

bool StudioApp::first_save() const {
  std::error_code ec;
  return !fs::exists(session_->project_path, ec);
}

bool StudioApp::save() {
  if (first_save()) {
    open_save_as();
    return false;
  }
  return save_to(session_->project_path);
}

void StudioApp::open_save_as() {
  files_.save_as = SaveAsPrompt{};
  files_.save_as.open = true;
  std::snprintf(files_.save_as.path, sizeof files_.save_as.path, "%s", session_->project_path.c_str());
}

std::optional<std::string> StudioApp::refuse_save_target(const std::string& path, std::string& confirmed) const {
  if (path.empty()) return std::string("Type the path to save the project to.");
  if (!is_project_path(path)) return "'" + path + "' does not end in .json, as a project file does.";
  std::error_code ec;
  const bool elsewhere = fs::absolute(path).lexically_normal() != fs::absolute(session_->project_path).lexically_normal();
  // Another file is replaced only when Save is pressed a second time for it.
  if (elsewhere && fs::exists(path, ec) && confirmed != path) {
    confirmed = path;
    return "'" + path + "' exists already: Save again replaces it.";
  }
  return std::nullopt;
}

bool StudioApp::save_to(const std::string& path) {
  try {
    autosave_.writer.wait_idle();  // a write still going must not land after this save
    poll_autosave();               // and the one that finished is counted as this session's
    session_->save(path);
  } catch (const InputError& e) {
    set_status(e.what());
    return false;
  }
  int saved = 0;
  for (const auto& r : session_->frames()) saved += r.b.size() > 0;
  const std::vector<std::string> removed = tidy_beside_saved_project(session_->project_path, saved, autosave_.written);
  autosave_.written.clear();
  const std::string where = fs::absolute(session_->project_path).lexically_normal().string();
  set_status("Saved " + std::to_string(saved) + " fitted frames to " + where +
             (removed.empty() ? "." : " (and removed " + std::to_string(removed.size()) + " file" +
                                          (removed.size() == 1 ? "" : "s") + " it supersedes beside it)."));
  return true;
}

void StudioApp::draw_save_as() {
  if (!begin_centred_modal("Save project as", 40)) return;
  SaveAsPrompt& p = files_.save_as;
  // The place proposed for a first save is beside the video (default_project_path).
  if (first_save()) ImGui::TextWrapped("This project has not been saved yet. Save it to:");
  else ImGui::TextUnformatted("Save the project to:");
  ImGui::SetNextItemWidth(-1);
  if (!p.focused) ImGui::SetKeyboardFocusHere(), p.focused = true;
  const bool entered = ImGui::InputText("##save_as_path", p.path, sizeof p.path, ImGuiInputTextFlags_EnterReturnsTrue);
  widgets().note_rect("save as: path", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  if (!p.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", p.error.c_str());
    ImGui::PopStyleColor();
  }
  const auto button = [](const char* label) {
    const bool clicked = ImGui::Button(label);
    widgets().note_rect(std::string("save as: ") + label, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
    return clicked;
  };
  const bool save_clicked = button("Save") || entered;
  ImGui::SameLine();
  // Esc is Cancel, also while the path field has the keyboard: the field is the prompt's own.
  const bool cancel_clicked = button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false);
  if (save_clicked) {
    const std::string path = p.path;
    if (auto refused = refuse_save_target(path, p.confirmed)) {
      p.error = *refused;
    } else if (save_to(path)) {
      files_.save_as = SaveAsPrompt{};
      ImGui::CloseCurrentPopup();
    } else {
      p.error = status_;  // why it could not be written; the prompt stays for another place
    }
  }
  if (cancel_clicked) {
    files_.save_as = SaveAsPrompt{};
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace candide::gui
