// The keys people expect from annotation tools (the help overlay lists them). Keys are
// GLFW key codes, which Dear ImGui 1.86 indexes io.KeysDown[] with in both the window and
// the headless script player. Ignored while a text field has the keyboard.
#include <GLFW/glfw3.h>
#include <imgui_internal.h>  // ClosePopupToLevel: Esc closes the topmost popup only

#include "gui/studio_app.h"

namespace candide::gui {

void StudioApp::handle_shortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
  auto pressed = [](int key, bool repeat = false) { return ImGui::IsKeyPressed(key, repeat); };
  const int f = session_->current;

  // A prompt on top takes the keys: Esc is its Cancel (draw_save_prompt, draw_save_as,
  // draw_autosave_offer),
  // and no other key may change the work behind it.
  if (files_.prompt.open || autosave_.offer || files_.save_as.open) return;
  // Esc closes the topmost thing open, one a press: a menu or popup, then the help overlay;
  // only when nothing else takes it does it cancel the run (it once cancelled a run under
  // the help overlay, which stayed up).
  if (pressed(GLFW_KEY_ESCAPE)) {
    const ImGuiContext& g = *ImGui::GetCurrentContext();
    if (export_.take_escape()) {}  // the Export dialog first: its run cancelled, else it closes
    else if (!g.OpenPopupStack.empty()) ImGui::ClosePopupToLevel(g.OpenPopupStack.Size - 1, true);
    else if (show_help_) show_help_ = false;
    else if (jobs_.job) jobs_.job->cancel(), set_status("Cancelling the run…");
  }
  bool question = false;
  for (ImWchar c : io.InputQueueCharacters) question |= c == '?';
  if (pressed(GLFW_KEY_F1) || question) show_help_ = !show_help_;

  if (ctrl) {
    if (pressed(GLFW_KEY_S)) save();
    if (pressed(GLFW_KEY_Z)) shift ? redo() : undo();
    if (pressed(GLFW_KEY_Y)) redo();
    if (pressed(GLFW_KEY_B)) start_propagation(!shift);
    if (pressed(GLFW_KEY_L)) frame_list_.shown = !frame_list_.shown;
    return;
  }
  if (pressed(GLFW_KEY_LEFT, true) || pressed(GLFW_KEY_D, true)) go_to(f - 1);
  if (pressed(GLFW_KEY_RIGHT, true) || pressed(GLFW_KEY_F, true)) go_to(f + 1);
  if (pressed(GLFW_KEY_HOME)) go_to(0);
  if (pressed(GLFW_KEY_END)) go_to(session_->frame_count() - 1);
  if (pressed(GLFW_KEY_K)) mark_key(!shift);
  if (pressed(GLFW_KEY_A)) adapt_frame();
  if (pressed(GLFW_KEY_C)) check_frame();
  if (pressed(GLFW_KEY_R)) next_frame_to_review();
  if (pressed(GLFW_KEY_L)) view_.show_mesh = !view_.show_mesh;
}

}  // namespace candide::gui
