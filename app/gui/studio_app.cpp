#include "gui/studio_app.h"

#include <glad/gl.h>
#include <algorithm>
#include <filesystem>

#include "gui/gui_layout.h"
#include "gui/gui_style.h"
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
  handle_shortcuts();
  const Layout l = layout_for(ImGui::GetIO().DisplaySize, toolbar_rows_);
  draw_menu_bar();

  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
  // The fixed panels draw no background: the framebuffer is cleared to their background
  // colour (clear_to_window_background, opaque), so theirs would repaint every pixel it
  // already has, and under llvmpipe a blended pass over half the window was most of a
  // frame's cost (tests/bench/gui_view_passes.sh). Popups and the help overlay keep theirs.
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));
  ImGui::PushStyleColor(ImGuiCol_ChildBg, ImVec4(0, 0, 0, 0));
  place(l.toolbar);
  ImGui::Begin("##toolbar", nullptr, fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  draw_toolbar();
  ImGui::End();

  place(l.viewport);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("##viewport", nullptr,
               fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse |
                   ImGuiWindowFlags_NoBackground);
  draw_viewport();
  ImGui::End();
  ImGui::PopStyleVar();

  place(l.side);
  if (frame_list_.shown) {
    ImGui::Begin("Frames", nullptr, fixed | ImGuiWindowFlags_NoScrollbar);
    draw_frame_list_panel();
    ImGui::End();
    update_texture_panel(texture_, *session_, trained_.get());  // the synthesised face, without the Fit panel
  } else {
    ImGui::Begin("Fit", nullptr, fixed);
    draw_fit_panel();
    ImGui::End();
  }

  place(l.timeline);
  ImGui::Begin("Timeline", nullptr, fixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  draw_timeline_panel();
  ImGui::End();

  place(l.status);
  ImGui::Begin("##status", nullptr, fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  draw_status_bar();
  ImGui::End();
  ImGui::PopStyleColor(2);

  if (auto said = export_.draw(*session_)) set_status(*said);
  if (show_help_) draw_help_overlay();
  if (autosave_.offer) draw_autosave_offer();
  else if (files_.prompt.open) draw_save_prompt();
  else if (files_.save_as.open) draw_save_as();
  maybe_autosave();
  frame_time_.note(frame_start);
}

void StudioApp::draw_timeline_panel() {
  const TimelineActions asked = draw_timeline(timeline_, *session_, jobs_.job.get());
  if (asked.seek) go_to(*asked.seek);
  if (asked.check_frame) check_frame();
  if (asked.next_to_review) next_frame_to_review();
  if (asked.jump_to_worst) {
    const int w = worst_frame();
    if (w >= 0) go_to(w), set_status(describe_worst(w));
    else set_status("No scored frame to jump to yet.");
  }
}

}  // namespace candide::gui
