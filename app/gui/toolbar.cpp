// The menu bar, the toolbar (the actions a person reaches for every few seconds) and the
// status bar (what just happened, and a running propagation's progress with Cancel).
#include <filesystem>

#include "gui/file_picker.h"
#include "gui/gui_layout.h"
#include "gui/studio_app.h"
#include "gui/widget_registry.h"
#include "candide/util/input_error.h"

namespace candide::gui {

namespace fs = std::filesystem;

void StudioApp::draw_menu_bar() {
  if (!ImGui::BeginMainMenuBar()) return;
  const ImVec2 file_at = ImGui::GetCursorScreenPos();
  const bool file_open = ImGui::BeginMenu("File");
  // The menu title for scripts: where BeginMenu drew it (its own item data is the popup's).
  const ImVec2 file_size = ImGui::CalcTextSize("File");
  widgets().note_rect("File", file_at, ImVec2(file_at.x + file_size.x + 8, file_at.y + ImGui::GetFrameHeight()));
  if (file_open) {
    ImGui::TextDisabled("Open a project (.json), video or image folder:");
    ImGui::SetNextItemWidth(FilePicker::available() && !options_.headless ? 340 : 420);
    ImGui::InputText("##open_path", files_.path_field, sizeof files_.path_field);
    widgets().note("open path");
    ImGui::SameLine();
    if (tracked_button("Open")) {
      request_open(files_.path_field);
      ImGui::CloseCurrentPopup();
    }
    if (FilePicker::available() && !options_.headless) {
      ImGui::SameLine();
      ImGui::BeginDisabled(files_.picker.is_open());
      if (tracked_button("Browse…")) files_.picker.open(fs::path(session_->media_path()).parent_path().string());
      ImGui::EndDisabled();
    }
    if (!files_.recent.items().empty()) {
      ImGui::TextDisabled("Recent:");
      for (size_t i = 0; i < files_.recent.items().size(); ++i) {
        const std::string& item = files_.recent.items()[i];
        // The file name shows; the whole path is the tooltip; the index keeps ids unique.
        const std::string label = "  " + fs::path(item).filename().string() + "##recent" + std::to_string(i);
        const bool chosen = ImGui::MenuItem(label.c_str());
        widgets().note_rect("recent: " + fs::path(item).filename().string(), ImGui::GetItemRectMin(),
                            ImGui::GetItemRectMax());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", item.c_str());
        if (chosen) {
          const std::string path = item;  // opening reorders the list
          request_open(path);
          break;
        }
      }
    }
    if (!files_.recent.problem().empty()) ImGui::TextDisabled("%s", files_.recent.problem().c_str());
    ImGui::Separator();
    if (ImGui::MenuItem("Save project", "Ctrl+S")) save();
    const bool save_as_clicked = ImGui::MenuItem("Save project as…");
    widgets().note("Save project as…");
    if (save_as_clicked) open_save_as();
    ImGui::TextDisabled("  %s%s", session_->project_path.c_str(), first_save() ? "  (not saved yet)" : "");
    ImGui::Separator();
    const bool export_clicked = ImGui::MenuItem("Export…");  // the Export dialog (export_dialog.h)
    widgets().note("Export…");
    if (export_clicked) export_.open(*session_);
    ImGui::Separator();
    ImGui::TextDisabled("Landmarks of this frame (.pts/.ljson, 113 vertices or 68 iBUG points):");
    ImGui::SetNextItemWidth(420);
    ImGui::InputText("##landmarks_path", files_.landmarks_path, sizeof files_.landmarks_path);
    widgets().note("landmarks path");
    const bool import_clicked = ImGui::MenuItem("Import landmarks (fits the shape units)");
    widgets().note("Import landmarks");
    if (import_clicked) import_landmarks(files_.landmarks_path);
    const bool shape_clicked = ImGui::MenuItem("Fit shape from key frames");
    widgets().note("Fit shape from key frames");
    if (shape_clicked) fit_shape_from_key_frames();
    ImGui::Separator();
    const bool quit_clicked = ImGui::MenuItem("Quit");
    widgets().note("Quit");
    if (quit_clicked) request_quit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, session_->history.can_undo())) undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Y", false, session_->history.can_redo())) redo();
    ImGui::EndMenu();
  }
  const ImVec2 view_at = ImGui::GetCursorScreenPos();
  const bool view_open = ImGui::BeginMenu("View");
  widgets().note_rect("menu: View", view_at,
                      ImVec2(view_at.x + ImGui::CalcTextSize("View").x + 8, view_at.y + ImGui::GetFrameHeight()));
  if (view_open) {
    ImGui::MenuItem("Mesh", "L", &view_.show_mesh);
    ImGui::MenuItem("Vertices", nullptr, &view_.show_vertices);
    ImGui::MenuItem("Onion skin", nullptr, &view_.show_onion);
    if (ImGui::MenuItem("Reset zoom")) view_.reset_zoom();
    ImGui::MenuItem("Frame list", "Ctrl+L", &frame_list_.shown);
    widgets().note("Frame list");
    ImGui::MenuItem("Frame time", nullptr, &frame_time_.shown);
    widgets().note("Frame time");
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::MenuItem("Keys", "F1", &show_help_);
    ImGui::EndMenu();
  }
  const std::string title = fs::path(session_->project_path).filename().string() + (session_->unsaved() ? " •" : "");
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 16);
  ImGui::TextDisabled("%s", title.c_str());
  if (session_->unsaved()) widgets().note_rect("unsaved mark", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  ImGui::EndMainMenuBar();
}

void StudioApp::poll_file_picker() {
  if (auto chosen = files_.picker.take_result(); chosen && !chosen->empty()) {
    std::snprintf(files_.path_field, sizeof files_.path_field, "%s", chosen->c_str());
    request_open(*chosen);
  }
}

void StudioApp::draw_toolbar() {
  const bool busy = jobs_.job != nullptr;
  // The toolbar is groups of buttons; a group that does not fit on the row goes to the next,
  // so at 800 px Save and the frame field stay on screen (the layout grows the toolbar).
  int rows = 1;
  const float right_edge = ImGui::GetWindowContentRegionMax().x;
  const auto group = [&](float width, float gap) {
    ImGui::SameLine(0, gap);
    if (ImGui::GetCursorPosX() + width > right_edge) {
      ImGui::NewLine();
      ++rows;
    }
  };
  ImGui::BeginDisabled(busy);
  if (tracked_button("Auto-fit")) auto_fit();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Detect the face on this frame and place the mean mesh on it");
  ImGui::SameLine();
  if (tracked_button("Adapt (A)")) adapt_frame();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Adapt this frame: run the selected adapter from this frame's fit (or the nearest fitted one's)");
  ImGui::SameLine();
  if (tracked_button("Key (K)")) mark_key(true);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Accept this frame's fit as a key frame");
  ImGui::SameLine();
  if (tracked_button("Unkey (Shift+K)")) mark_key(false);
  ImGui::SameLine();
  if (tracked_button("Train")) train_from_keys();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Train the texture model and the AAM from the accepted (key) frames");
  group(buttons_width({"← Propagate", "Propagate →", "Cancel (Esc)"}), 18);
  if (tracked_button("← Propagate")) start_propagation(false);
  ImGui::SameLine();
  if (tracked_button("Propagate →")) start_propagation(true);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!busy);
  if (tracked_button("Cancel (Esc)") && jobs_.job) jobs_.job->cancel();
  ImGui::EndDisabled();
  group(buttons_width({"Undo", "Redo", "Save"}, 18), 18);
  ImGui::BeginDisabled(busy || !session_->history.can_undo());
  if (tracked_button("Undo")) undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(busy || !session_->history.can_redo());
  if (tracked_button("Redo")) redo();
  ImGui::EndDisabled();
  ImGui::SameLine(0, 18);
  if (tracked_button("Save")) save();
  group(buttons_width({"|<", "<", ">", ">|"}, 90), 18);
  if (tracked_button("|<")) go_to(0);
  ImGui::SameLine();
  if (tracked_button("<")) go_to(session_->current - 1);
  ImGui::SameLine();
  if (tracked_button(">")) go_to(session_->current + 1);
  ImGui::SameLine();
  if (tracked_button(">|")) go_to(session_->frame_count() - 1);
  ImGui::SameLine();
  int frame = session_->current;
  ImGui::SetNextItemWidth(90);
  if (ImGui::InputInt("##frame", &frame, 0, 0, ImGuiInputTextFlags_EnterReturnsTrue)) go_to(frame);
  widgets().note("frame number");
  // Help at the right end of the last row.
  const float help_width = buttons_width({"Help"});
  ImGui::SameLine();
  if (ImGui::GetCursorPosX() + help_width > right_edge) {
    ImGui::NewLine();
    ++rows;
  } else {
    ImGui::SameLine(right_edge - help_width + ImGui::GetStyle().ItemSpacing.x);
  }
  if (tracked_button("Help")) show_help_ = !show_help_;
  toolbar_rows_ = rows;
}

void StudioApp::draw_status_bar() {
  if (jobs_.job) {
    const float fraction = jobs_.job->total() > 0 ? float(jobs_.job->done()) / float(jobs_.job->total()) : 0.0f;
    char text[96];
    if (jobs_.job->kind() == JobKind::propagate && jobs_.job->scoring_previous())
      std::snprintf(text, sizeof text, "comparing with the earlier fits %d / %d", jobs_.job->done(), jobs_.job->total());
    else if (jobs_.job->kind() == JobKind::propagate)
      std::snprintf(text, sizeof text, "propagating %d / %d  ·  %.1f frames/s", jobs_.job->done(), jobs_.job->total(),
                    jobs_.job->frames_per_second());
    else if (jobs_.job->kind() == JobKind::adapt)
      std::snprintf(text, sizeof text, "adapting frame %d", jobs_.job->to());
    else if (jobs_.job->kind() == JobKind::review)
      std::snprintf(text, sizeof text, "checking frame %d", jobs_.job->to());
    else if (jobs_.job->kind() == JobKind::detect)
      std::snprintf(text, sizeof text, "looking for a face on frame %d", jobs_.job->to());
    else
      std::snprintf(text, sizeof text, "training: %d / %d key frames decoded", jobs_.job->done(), jobs_.job->total());
    ImGui::ProgressBar(fraction, ImVec2(360, 0), text);
    ImGui::SameLine();
  }
  // The status sentence comes first: the model and cache figures on the right are drawn only
  // where the sentence leaves room for them (a long sentence once ran under them), and a
  // sentence wider than the bar shows whole in a tooltip.
  const std::string sentence = frame_time_.shown ? frame_time_.text() : status_;
  const float sentence_left = ImGui::GetCursorPosX();
  ImGui::TextUnformatted(sentence.c_str());
  const float sentence_right = sentence_left + ImGui::GetItemRectSize().x;
  widgets().note_rect("status text", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  if (sentence_right > ImGui::GetWindowWidth() - 12 && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", sentence.c_str());
  char right[160];
  char model[80] = "texture model: template";
  if (trained_)
    std::snprintf(model, sizeof model, "texture model: %d modes, %.1f%% variance", trained_->texture.mode_count(),
                  100.0 * trained_->texture.variance_kept());
  std::snprintf(right, sizeof right, "%s  ·  cache %d frames, %.0f MB", model, session_->cache().cached_count(),
                session_->cache().bytes() / 1048576.0);
  const float right_left = ImGui::GetWindowWidth() - ImGui::CalcTextSize(right).x - 12;
  if (right_left < sentence_right + 24) return;
  ImGui::SameLine(right_left);
  ImGui::TextDisabled("%s", right);
  widgets().note_rect("status info", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
}

}  // namespace candide::gui
