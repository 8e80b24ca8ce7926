#include "gui/studio_app.h"

#include <glad/gl.h>
#include <algorithm>
#include <filesystem>

#include "gui/autosave_offer.h"
#include "gui/fit_panel.h"
#include "gui/gui_layout.h"
#include "gui/gui_style.h"
#include "gui/help_overlay.h"
#include "gui/menu_bar.h"
#include "gui/shortcuts.h"
#include "gui/toolbar.h"
#include "gui/viewport_panel.h"
#include "gui/widget_registry.h"

namespace candide::gui {

namespace fs = std::filesystem;

StudioApp::StudioApp(std::unique_ptr<Session> session, StudioOptions options)
    : session_(std::move(session)), options_(std::move(options)) {
  renderer_ = std::make_unique<SceneRenderer>(session_->model());
  const std::string opened = session_->project_path.empty() ? session_->media_path() : session_->project_path;
  adopt_session(std::move(session_), opened);
  std::snprintf(files_.path_field, sizeof files_.path_field, "%s", session_->media_path().c_str());
  autosave_.last = std::chrono::steady_clock::now();
  if (status_.empty())
    status_ = session_->notice.empty() ? "Opened " + fs::path(session_->media_path()).filename().string() + " (" +
                                           std::to_string(session_->frame_count()) + " frames). F1 lists the keys."
                                     : session_->notice;
}

StudioApp::~StudioApp() = default;

void StudioApp::frame() {
  const auto frame_start = std::chrono::steady_clock::now();
  widgets().begin_frame();
  poll_job();
  if (!jobs_.job && !jobs_.refused.empty()) {
    status_ += "  (" + jobs_.refused + " was not done while the run went on; do it again now.)";
    jobs_.refused.clear();
  }
  poll_autosave();
  poll_file_picker();
  apply(read_shortcuts(ShortcutState{export_, view_, frame_list_.shown}, *session_,
                       ShortcutInfo{files_.prompt.open || autosave_.offer || files_.save_as.open, show_help_,
                                    jobs_.job != nullptr}));
  draw_panels();
  if (auto said = export_.draw(*session_)) set_status(*said);
  if (show_help_) draw_help_overlay(show_help_);
  if (autosave_.offer) apply(draw_autosave_offer(autosave_, *session_));
  else if (files_.prompt.open) draw_save_prompt();
  else if (files_.save_as.open) draw_save_as();
  maybe_autosave();
  frame_time_.note(frame_start);
}

void StudioApp::draw_panels() {
  const Layout l = layout_for(ImGui::GetIO().DisplaySize, toolbar_rows_);
  apply(draw_menu_bar(MenuBarState{files_, view_, frame_list_.shown, frame_time_.shown}, *session_,
                      MenuBarInfo{FilePicker::available() && !options_.headless, first_save(), show_help_}));
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
  // The fixed panels draw no background: the framebuffer is cleared to their background
  // colour (clear_to_window_background, opaque), so theirs would repaint every pixel it
  // already has, and under llvmpipe a blended pass over half the window was most of a
  // frame's cost (tests/bench/gui_view_passes.sh). Popups and the help overlay keep theirs.
  // Whether a job runs is asked at each panel: a request of the one before may start one.
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));
  ImGui::PushStyleColor(ImGuiCol_ChildBg, ImVec4(0, 0, 0, 0));
  place(l.toolbar);
  ImGui::Begin("##toolbar", nullptr, fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  apply(draw_toolbar(toolbar_rows_, *session_, jobs_.job.get()));
  ImGui::End();

  place(l.viewport);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("##viewport", nullptr,
               fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse |
                   ImGuiWindowFlags_NoBackground);
  const ViewArea area = place_view(view_, *session_);
  update_shown_picture(view_, *session_);
  apply(view_mouse(area, view_, drag_, *session_, jobs_.job != nullptr));  // before drawing: the mesh shows the edit
  draw_view(area, view_, drag_, *session_, ViewDrawing{scene_, *renderer_, texture_, trained_.get(), jobs_.job != nullptr});
  ImGui::End();
  ImGui::PopStyleVar();

  place(l.side);
  if (frame_list_.shown) {
    ImGui::Begin("Frames", nullptr, fixed | ImGuiWindowFlags_NoScrollbar);
    apply(draw_frame_list(frame_list_, *session_, jobs_.job != nullptr, last_run_));
    ImGui::End();
    update_texture_panel(texture_, *session_, session_->cache(), trained_.get());  // the synthesised face, without the Fit panel
  } else {
    ImGui::Begin("Fit", nullptr, fixed);
    update_texture_panel(texture_, *session_, session_->cache(), trained_.get());  // also feeds the synthesised face, with the header closed
    apply(draw_fit_panel(FitPanelState{view_, drag_, texture_, jobs_.follow}, *session_,
                         FitPanelInfo{jobs_.job != nullptr, trained_.get(), last_run_}));
    ImGui::End();
  }

  place(l.timeline);
  ImGui::Begin("Timeline", nullptr, fixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  apply(draw_timeline(timeline_, *session_, jobs_.job.get()));
  ImGui::End();

  place(l.status);
  ImGui::Begin("##status", nullptr, fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  draw_status_bar(status_, frame_time_, *session_, jobs_.job.get(), trained_.get());
  ImGui::End();
  ImGui::PopStyleColor(2);
}

}  // namespace candide::gui
