// The toolbar and the status bar (toolbar.h).
#include "gui/toolbar.h"

#include "gui/gui_layout.h"
#include "gui/widget_registry.h"
#include "candide/util/text.h"

namespace candide::gui {

namespace {

// A toolbar button with its tooltip; pushes `request` when clicked.
void button(const char* label, const char* tooltip, Request request, Requests& asked) {
  if (tracked_button(label)) asked.push_back(std::move(request));
  if (tooltip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
}

void draw_fit_buttons(Requests& asked) {
  button("Auto-fit", "Detect the face on this frame and place the mean mesh on it", request::AutoFit{}, asked);
  ImGui::SameLine();
  button("Adapt (A)", "Adapt this frame: run the selected adapter from this frame's fit (or the nearest fitted one's)",
         request::AdaptFrame{}, asked);
  ImGui::SameLine();
  button("Key (K)", "Accept this frame's fit as a key frame", request::MarkKey{true}, asked);
  ImGui::SameLine();
  button("Unkey (Shift+K)", nullptr, request::MarkKey{false}, asked);
  ImGui::SameLine();
  button("Train", "Train the texture model and the AAM from the accepted (key) frames", request::Train{}, asked);
}

void draw_frame_buttons(const Session& session, Requests& asked) {
  button("|<", nullptr, request::GoTo{0}, asked);
  ImGui::SameLine();
  button("<", nullptr, request::GoTo{session.current - 1}, asked);
  ImGui::SameLine();
  button(">", nullptr, request::GoTo{session.current + 1}, asked);
  ImGui::SameLine();
  button(">|", nullptr, request::GoTo{session.frame_count() - 1}, asked);
  ImGui::SameLine();
  int frame = session.current;
  ImGui::SetNextItemWidth(90);
  if (ImGui::InputInt("##frame", &frame, 0, 0, ImGuiInputTextFlags_EnterReturnsTrue)) asked.push_back(request::GoTo{frame});
  widgets().note("frame number");
}

}  // namespace

Requests draw_toolbar(int& rows, const Session& session, const BackgroundJob* job) {
  Requests asked;
  const bool busy = job != nullptr;
  // The toolbar is groups of buttons; a group that does not fit on the row goes to the next,
  // so at 800 px Save and the frame field stay on screen (the layout grows the toolbar).
  rows = 1;
  const float right_edge = ImGui::GetWindowContentRegionMax().x;
  const auto group = [&](float width, float gap) {
    ImGui::SameLine(0, gap);
    if (ImGui::GetCursorPosX() + width > right_edge) {
      ImGui::NewLine();
      ++rows;
    }
  };
  ImGui::BeginDisabled(busy);
  draw_fit_buttons(asked);
  group(buttons_width({"← Propagate", "Propagate →", "Cancel (Esc)"}), 18);
  button("← Propagate", nullptr, request::Propagate{false}, asked);
  ImGui::SameLine();
  button("Propagate →", nullptr, request::Propagate{true}, asked);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!busy);
  button("Cancel (Esc)", nullptr, request::CancelJob{}, asked);
  ImGui::EndDisabled();
  group(buttons_width({"Undo", "Redo", "Save"}, 18), 18);
  ImGui::BeginDisabled(busy || !session.history.can_undo());
  button("Undo", nullptr, request::Undo{}, asked);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(busy || !session.history.can_redo());
  button("Redo", nullptr, request::Redo{}, asked);
  ImGui::EndDisabled();
  ImGui::SameLine(0, 18);
  button("Save", nullptr, request::Save{}, asked);
  group(buttons_width({"|<", "<", ">", ">|"}, 90), 18);
  draw_frame_buttons(session, asked);
  // Help at the right end of the last row.
  const float help_width = buttons_width({"Help"});
  ImGui::SameLine();
  if (ImGui::GetCursorPosX() + help_width > right_edge) {
    ImGui::NewLine();
    ++rows;
  } else {
    ImGui::SameLine(right_edge - help_width + ImGui::GetStyle().ItemSpacing.x);
  }
  button("Help", nullptr, request::ToggleHelp{}, asked);
  return asked;
}

namespace {

// The running job's progress bar, as a sentence of what it does.
void draw_job_progress(const BackgroundJob& job) {
  const float fraction = job.total() > 0 ? float(job.done()) / float(job.total()) : 0.0f;
  char text[96];
  if (job.kind() == JobKind::propagate && job.scoring_previous())
    std::snprintf(text, sizeof text, "comparing with the earlier fits %d / %d", job.done(), job.total());
  else if (job.kind() == JobKind::propagate)
    std::snprintf(text, sizeof text, "propagating %d / %d  ·  %.1f frames/s", job.done(), job.total(),
                  job.frames_per_second());
  else if (job.kind() == JobKind::adapt)
    std::snprintf(text, sizeof text, "adapting frame %d", job.to());
  else if (job.kind() == JobKind::review)
    std::snprintf(text, sizeof text, "checking frame %d", job.to());
  else if (job.kind() == JobKind::detect)
    std::snprintf(text, sizeof text, "looking for a face on frame %d", job.to());
  else
    std::snprintf(text, sizeof text, "training: %d / %d key frames decoded", job.done(), job.total());
  ImGui::ProgressBar(fraction, ImVec2(360, 0), text);
  ImGui::SameLine();
}

}  // namespace

void draw_status_bar(const std::string& status, const FrameTimeStats& frame_time, const Session& session,
                     const BackgroundJob* job, const TrackingModels* trained) {
  if (job) draw_job_progress(*job);
  // The status sentence comes first: the model and cache figures on the right are drawn only
  // where the sentence leaves room for them (a long sentence once ran under them), and a
  // sentence wider than the bar shows whole in a tooltip.
  const std::string sentence = frame_time.shown ? frame_time.text() : status;
  const float sentence_left = ImGui::GetCursorPosX();
  ImGui::TextUnformatted(sentence.c_str());
  const float sentence_right = sentence_left + ImGui::GetItemRectSize().x;
  widgets().note_rect("status text", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  if (sentence_right > ImGui::GetWindowWidth() - 12 && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", sentence.c_str());
  char right[160];
  char model[80] = "texture model: template";
  if (trained)
    std::snprintf(model, sizeof model, "texture model: %s, %.1f%% variance", counted(trained->texture.mode_count(), "mode").c_str(),
                  100.0 * trained->texture.variance_kept());
  std::snprintf(right, sizeof right, "%s  ·  cache %d frames, %.0f MB", model, session.cache().cached_count(),
                session.cache().bytes() / 1048576.0);
  const float right_left = ImGui::GetWindowWidth() - ImGui::CalcTextSize(right).x - 12;
  if (right_left < sentence_right + 24) return;
  ImGui::SameLine(right_left);
  ImGui::TextDisabled("%s", right);
  widgets().note_rect("status info", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
}

}  // namespace candide::gui
