#include "gui/menu_bar.h"

#include <filesystem>

#include "gui/gui_layout.h"
#include "gui/widget_registry.h"

namespace candide::gui {

namespace fs = std::filesystem;

namespace {

// A menu's title, noted for scripts where BeginMenu drew it (its own item data is the popup's).
bool begin_noted_menu(const char* title, const std::string& note) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const bool open = ImGui::BeginMenu(title);
  const ImVec2 size = ImGui::CalcTextSize(title);
  widgets().note_rect(note, at, ImVec2(at.x + size.x + 8, at.y + ImGui::GetFrameHeight()));
  return open;
}

// A menu item, noted for scripts by its label.
bool noted_item(const char* label, const char* shortcut = nullptr) {
  const bool clicked = ImGui::MenuItem(label, shortcut);
  widgets().note(label);
  return clicked;
}

void draw_open_field(FileState& files, const Session& session, bool can_browse, Requests& asked) {
  ImGui::TextDisabled("Open a project (.json), video or image folder:");
  ImGui::SetNextItemWidth(can_browse ? 340 : 420);
  // Enter in the field opens, as the button does (a typed path ends with Enter).
  const bool entered = ImGui::InputText("##open_path", files.path_field, sizeof files.path_field, ImGuiInputTextFlags_EnterReturnsTrue);
  widgets().note("open path");
  ImGui::SameLine();
  if (tracked_button("Open") || entered) {
    asked.push_back(request::Open{files.path_field});
    ImGui::CloseCurrentPopup();
  }
  if (can_browse) {
    ImGui::SameLine();
    ImGui::BeginDisabled(files.picker.is_open());
    if (tracked_button("Browse…")) files.picker.open(fs::path(session.media_path()).parent_path().string());
    ImGui::EndDisabled();
  }
}

void draw_recent_files(const RecentFiles& recent, Requests& asked) {
  if (!recent.items().empty()) {
    ImGui::TextDisabled("Recent:");
    for (size_t i = 0; i < recent.items().size(); ++i) {
      const std::string& item = recent.items()[i];
      // The file name shows; the whole path is the tooltip; the index keeps ids unique.
      const std::string label = "  " + fs::path(item).filename().string() + "##recent" + std::to_string(i);
      const bool chosen = ImGui::MenuItem(label.c_str());
      widgets().note_rect("recent: " + fs::path(item).filename().string(), ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", item.c_str());
      if (chosen) {
        asked.push_back(request::Open{item});
        break;
      }
    }
  }
  if (!recent.problem().empty()) ImGui::TextDisabled("%s", recent.problem().c_str());
}

void draw_file_menu(FileState& files, const Session& session, const MenuBarInfo& info, Requests& asked) {
  draw_open_field(files, session, info.can_browse, asked);
  draw_recent_files(files.recent, asked);
  ImGui::Separator();
  if (ImGui::MenuItem("Save project", "Ctrl+S")) asked.push_back(request::Save{});
  if (noted_item("Save project as…")) asked.push_back(request::SaveAs{});
  ImGui::TextDisabled("  %s%s", session.project_path.c_str(), info.first_save ? "  (not saved yet)" : "");
  ImGui::Separator();
  if (noted_item("Export…")) asked.push_back(request::OpenExport{});  // the Export dialog (export_dialog.h)
  ImGui::Separator();
  ImGui::TextDisabled("Landmarks of this frame (.pts/.ljson, 113 vertices or 68 iBUG points):");
  ImGui::SetNextItemWidth(420);
  const bool entered = ImGui::InputText("##landmarks_path", files.landmarks_path, sizeof files.landmarks_path,
                                        ImGuiInputTextFlags_EnterReturnsTrue);
  widgets().note("landmarks path");
  const bool import_clicked = ImGui::MenuItem("Import landmarks (fits the shape units)");
  widgets().note("Import landmarks");
  if (import_clicked || entered) {
    asked.push_back(request::ImportLandmarks{files.landmarks_path});
    if (entered) ImGui::CloseCurrentPopup();  // as a chosen menu item closes the menu
  }
  if (noted_item("Fit shape from key frames")) asked.push_back(request::FitShapeFromKeys{});
  ImGui::Separator();
  if (noted_item("Quit", "Ctrl+Q")) asked.push_back(request::Quit{});
}

void draw_view_menu(const MenuBarState& state) {
  ImGui::MenuItem("Mesh", "L", &state.view.show_mesh);
  ImGui::MenuItem("Vertices", nullptr, &state.view.show_vertices);
  ImGui::MenuItem("Onion skin", nullptr, &state.view.show_onion);
  if (ImGui::MenuItem("Reset zoom")) state.view.reset_zoom();
  ImGui::MenuItem("Frame list", "Ctrl+L", &state.frame_list_shown);
  widgets().note("Frame list");
  ImGui::MenuItem("Frame time", nullptr, &state.frame_time_shown);
  widgets().note("Frame time");
}

// The project's file name at the right end, with a mark while there is unsaved work.
void draw_project_title(const Session& session) {
  const std::string title = fs::path(session.project_path).filename().string() + (session.unsaved() ? " •" : "");
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 16);
  ImGui::TextDisabled("%s", title.c_str());
  if (session.unsaved()) widgets().note_rect("unsaved mark", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
}

}  // namespace

Requests draw_menu_bar(const MenuBarState& state, const Session& session, const MenuBarInfo& info) {
  Requests asked;
  if (!ImGui::BeginMainMenuBar()) return asked;
  if (begin_noted_menu("File", "File")) {
    draw_file_menu(state.files, session, info, asked);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, session.history.can_undo())) asked.push_back(request::Undo{});
    if (ImGui::MenuItem("Redo", "Ctrl+Y", false, session.history.can_redo())) asked.push_back(request::Redo{});
    ImGui::EndMenu();
  }
  if (begin_noted_menu("View", "menu: View")) {
    draw_view_menu(state);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Keys", "F1", info.help_shown)) asked.push_back(request::ToggleHelp{});
    ImGui::EndMenu();
  }
  draw_project_title(session);
  ImGui::EndMainMenuBar();
  return asked;
}

}  // namespace candide::gui
