// Keys are GLFW key codes, which Dear ImGui 1.86 indexes io.KeysDown[] with in both the window
// and the headless script player. Ignored while a text field has the keyboard.
#include "gui/shortcuts.h"

#include <GLFW/glfw3.h>
#include <imgui_internal.h>  // ClosePopupToLevel: Esc closes the topmost popup only

namespace candide::gui {

namespace {

bool pressed(int key, bool repeat = false) { return ImGui::IsKeyPressed(key, repeat); }

// Esc closes the topmost thing open, one a press: the Export dialog (its run cancelled, else
// it closes), a menu or popup, then the help overlay; only when nothing else takes it does it
// cancel the run (it once cancelled a run under the help overlay, which stayed up).
void read_escape(const ShortcutState& state, const ShortcutInfo& info, Requests& asked) {
  if (!pressed(GLFW_KEY_ESCAPE)) return;
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  if (state.export_dialog.take_escape()) return;
  if (!g.OpenPopupStack.empty()) ImGui::ClosePopupToLevel(g.OpenPopupStack.Size - 1, true);
  else if (info.help_shown) asked.push_back(request::ToggleHelp{});
  else if (info.job_running) asked.push_back(request::CancelJob{}), asked.push_back(request::Status{"Cancelling the run…"});
}

void read_ctrl_keys(const ShortcutState& state, bool shift, Requests& asked) {
  if (pressed(GLFW_KEY_S)) asked.push_back(request::Save{});
  if (pressed(GLFW_KEY_Q)) asked.push_back(request::Quit{});  // as File → Quit: asks first if unsaved
  if (pressed(GLFW_KEY_Z)) shift ? asked.push_back(request::Redo{}) : asked.push_back(request::Undo{});
  if (pressed(GLFW_KEY_Y)) asked.push_back(request::Redo{});
  if (pressed(GLFW_KEY_B)) asked.push_back(request::Propagate{!shift});
  if (pressed(GLFW_KEY_L)) state.frame_list_shown = !state.frame_list_shown;
}

}  // namespace

Requests read_shortcuts(const ShortcutState& state, const Session& session, const ShortcutInfo& info) {
  Requests asked;
  const ImGuiIO& io = ImGui::GetIO();
  // A prompt on top takes the keys: Esc is its Cancel (draw_save_prompt, draw_save_as,
  // draw_autosave_offer), and no other key may change the work behind it.
  if (io.WantTextInput || info.prompt_open) return asked;
  const bool shift = io.KeyShift;
  const int f = session.current;
  read_escape(state, info, asked);
  bool question = false;
  for (ImWchar c : io.InputQueueCharacters) question |= c == '?';
  if (pressed(GLFW_KEY_F1) || question) asked.push_back(request::ToggleHelp{});
  if (io.KeyCtrl) {
    read_ctrl_keys(state, shift, asked);
    return asked;
  }
  if (pressed(GLFW_KEY_LEFT, true) || pressed(GLFW_KEY_D, true)) asked.push_back(request::GoTo{f - 1});
  if (pressed(GLFW_KEY_RIGHT, true) || pressed(GLFW_KEY_F, true)) asked.push_back(request::GoTo{f + 1});
  if (pressed(GLFW_KEY_HOME)) asked.push_back(request::GoTo{0});
  if (pressed(GLFW_KEY_END)) asked.push_back(request::GoTo{session.frame_count() - 1});
  if (pressed(GLFW_KEY_K)) asked.push_back(request::MarkKey{!shift});
  if (pressed(GLFW_KEY_A)) asked.push_back(request::AdaptFrame{});
  if (pressed(GLFW_KEY_C)) asked.push_back(request::CheckFrame{});
  if (pressed(GLFW_KEY_R)) asked.push_back(request::NextToReview{});
  if (pressed(GLFW_KEY_L)) state.view.show_mesh = !state.view.show_mesh;
  return asked;
}

}  // namespace candide::gui
