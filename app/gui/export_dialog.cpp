#include "gui/export_dialog.h"

#include <filesystem>
#include <imgui.h>

#include "gui/widget_registry.h"
#include "candide/batch/work_list.h"
#include "candide/util/input_error.h"

namespace candide::gui {

namespace fs = std::filesystem;

namespace {

constexpr FrameStatus kStatuses[6] = {FrameStatus::key,  FrameStatus::adapted, FrameStatus::propagated,
                                      FrameStatus::redetected, FrameStatus::lost, FrameStatus::none};

// A radio button recorded for scripts as "WHAT: VALUE".
void choice(const char* what, const char* value, int* current, int mine) {
  ImGui::RadioButton((std::string(value) + "##" + what).c_str(), current, mine);
  widgets().note_rect(std::string(what) + ": " + value, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  ImGui::SameLine();
}

void tracked_checkbox(const char* label, bool* value) {
  ImGui::Checkbox(label, value);
  widgets().note(label);
}

}  // namespace

void ExportDialog::open(const Session& session) {
  shown_ = focus_ = true;
  from_ = 0;
  to_ = session.frame_count();
  if (folder_[0] == 0 || folder_for_ != session.project_path) {  // a new project: a new place beside it
    folder_for_ = session.project_path;
    const fs::path beside = fs::path(session.project_path).parent_path() / (media_stem(session.media_path()) + "_set");
    std::snprintf(folder_, sizeof folder_, "%s", beside.string().c_str());
  }
}

bool ExportDialog::take_escape() {
  if (job_) {
    job_->cancel();
    return true;
  }
  if (!shown_) return false;
  shown_ = false;
  return true;
}

ExportSettings ExportDialog::settings(const Session& session) const {
  ExportSettings s;
  s.format = static_cast<ExportFormat>(format_);
  s.points = static_cast<PointSetKind>(points_);
  s.images = images_;
  s.jpeg_quality = jpeg_ ? jpeg_quality_ : 0;
  s.choice.statuses.clear();
  for (int k = 0; k < 6; ++k)
    if (status_[k]) s.choice.statuses.insert(kStatuses[k]);
  s.choice.unflagged = unflagged_;
  s.choice.begin = std::max(0, from_);
  s.choice.end = std::min(to_, session.frame_count());
  return s;
}

std::optional<std::string> ExportDialog::start(const Session& session) {
  const ExportSettings s = settings(session);
  if (s.choice.statuses.empty()) return "Tick at least one status to export; nothing was exported.";
  if (s.choice.begin >= s.choice.end)
    return "The frame range " + std::to_string(from_) + " to " + std::to_string(to_) + " is empty; nothing was exported.";
  if (folder_[0] == 0) return "Type the folder to export into; nothing was exported.";
  ExportRequest r{folder_, s, session.project_path, session.to_project(session.project_path), session.model(),
                  session.model_path(), session.media_path()};
  job_ = std::make_unique<ExportJob>(std::move(r));
  return "Exporting to " + std::string(folder_) + "…";
}

void ExportDialog::draw_format_choices() {
  ImGui::TextUnformatted("Format");
  ImGui::SameLine(90);
  choice("format", "csv", &format_, int(ExportFormat::csv));
  choice("format", "pts", &format_, int(ExportFormat::pts));
  choice("format", "ljson", &format_, int(ExportFormat::ljson));
  choice("format", "textures", &format_, int(ExportFormat::textures));
  ImGui::NewLine();
  const bool landmarks = format_ == int(ExportFormat::pts) || format_ == int(ExportFormat::ljson);
  ImGui::BeginDisabled(!landmarks);
  ImGui::TextUnformatted("Points");
  ImGui::SameLine(90);
  choice("points", "meshed", &points_, int(PointSetKind::meshed));
  choice("points", "all", &points_, int(PointSetKind::all));
  choice("points", "ibug68", &points_, int(PointSetKind::ibug68));
  ImGui::NewLine();
  tracked_checkbox("Images beside the landmarks", &images_);
  ImGui::SameLine();
  tracked_checkbox("as JPEG", &jpeg_);
  if (jpeg_) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    ImGui::InputInt("quality", &jpeg_quality_);
    jpeg_quality_ = std::clamp(jpeg_quality_, 1, 100);
  }
  ImGui::EndDisabled();
}

void ExportDialog::draw_frame_choices() {
  ImGui::TextUnformatted("Statuses");
  ImGui::SameLine(90);
  for (int k = 0; k < 6; ++k) {
    tracked_checkbox(to_string(kStatuses[k]), &status_[k]);
    ImGui::SameLine();
  }
  ImGui::NewLine();
  tracked_checkbox("unflagged: leave out the frames flagged for review", &unflagged_);
  ImGui::TextUnformatted("Frames");
  ImGui::SameLine(90);
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("##from", &from_);
  widgets().note_rect("export from", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  ImGui::SameLine();
  ImGui::TextUnformatted("to");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("##to", &to_);
  widgets().note_rect("export to", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  ImGui::SameLine();
  ImGui::TextDisabled("(the video's frames, from 0; the last not included)");
  ImGui::TextUnformatted("Folder");
  ImGui::SameLine(90);
  ImGui::SetNextItemWidth(460);
  ImGui::InputText("##export_folder", folder_, sizeof folder_);
  widgets().note_rect("export folder", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
}

void ExportDialog::draw_progress_or_close(bool& open) {
  if (job_) {
    const int done = job_->done(), total = std::max(1, job_->total());
    const std::string text = std::to_string(done) + " / " + std::to_string(job_->total()) + " frames" +
                             (job_->cancel_requested() ? " (cancelling)" : "");
    ImGui::ProgressBar(float(done) / float(total), ImVec2(360, 0), text.c_str());
    widgets().note_rect("export progress", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
    ImGui::SameLine();
    if (tracked_button("Cancel export (Esc)")) job_->cancel();
  } else {
    ImGui::SameLine();
    if (tracked_button("Close")) open = false;
  }
}

std::optional<std::string> ExportDialog::draw(const Session& session) {
  std::optional<std::string> said;
  if (job_ && job_->finished()) {
    said = job_->outcome();
    job_.reset();
  }
  if (!shown_) return said;
  const ImGuiViewport* view = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(view->WorkPos.x + view->WorkSize.x * 0.5f, view->WorkPos.y + view->WorkSize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (focus_) ImGui::SetNextWindowFocus();
  focus_ = false;
  bool open = true;
  ImGui::Begin("Export training set", &open, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                                                 ImGuiWindowFlags_NoSavedSettings);
  ImGui::BeginDisabled(job_ != nullptr);  // the choices stay as they are while the export runs
  draw_format_choices();
  draw_frame_choices();
  const bool go = tracked_button("Export");
  ImGui::EndDisabled();
  draw_progress_or_close(open);
  ImGui::End();
  if (go && !job_) said = start(session);
  if (!open) {
    if (job_) job_->cancel();
    shown_ = false;
  }
  return said;
}

}  // namespace candide::gui
