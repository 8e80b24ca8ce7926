// The help overlay (help_overlay.h): every key, in one place, over the tool.
#include <imgui.h>

#include "gui/help_overlay.h"
#include "gui/widget_registry.h"

namespace candide::gui {

namespace {
struct KeyHelp {
  const char* keys;
  const char* what;
};
const KeyHelp kKeys[] = {
    {"← / →,  D / F", "previous / next frame"},
    {"Home / End", "first / last frame"},
    {"K / Shift+K", "mark the frame as key (accepted) / unmark it"},
    {"A", "adapt this frame with the selected adapter"},
    {"C / R", "check this frame against the landmarks / next frame to review"},
    {"Ctrl+B", "propagate forward from this frame"},
    {"Ctrl+Shift+B", "propagate backward from this frame"},
    {"Esc", "close what is on top (a prompt, a menu, this help); else cancel the run"},
    {"Ctrl+Z / Ctrl+Y", "undo / redo (one drag, one edit, one run)"},
    {"Ctrl+S", "save the project"},
    {"Ctrl+Q", "quit (asks first when there are unsaved changes)"},
    {"L", "mesh on / off"},
    {"Ctrl+L", "the frame list: sort by error, status or review; act on a range"},
    {"F1 or ?", "this help"},
    {"drag a vertex", "move it; the fit follows by least squares; it stays pinned"},
    {"drag the mesh", "move it;  Shift+drag, Ctrl+wheel or the ring's square scales it"},
    {"Ctrl+drag, the ring", "roll the mesh about its centre, by the angle swept"},
    {"\"Shape\" unlocked", "vertex drags also fit the shape units (whole video)"},
    {"wheel / right-drag", "zoom / pan the frame;  wheel on the timeline zooms it"},
    {"right-click a vertex", "unpin it (a drag pins the vertex it moves)"},
    {"Ctrl+click a slider", "type a value"},
};
}  // namespace

void draw_help_overlay(bool& shown) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(700, 0));
  ImGui::SetNextWindowFocus();
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings;
  if (!ImGui::Begin("Keys and mouse", &shown, flags)) return ImGui::End();
  ImGui::TextDisabled("Correct a fit on any frame, then let the adapters carry it forward.");
  ImGui::Spacing();
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed, 190);
    ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthStretch);
    for (const auto& k : kKeys) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextColored(ImVec4(0.55f, 0.8f, 1.0f, 1.0f), "%s", k.keys);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(k.what);
    }
    ImGui::EndTable();
  }
  ImGui::Spacing();
  ImGui::TextDisabled("Colours: key green, adapted blue, propagated yellow, lost red, redetected violet, none grey;");
  ImGui::TextDisabled("a teal mark over the timeline: flagged for review (the landmark detector disagrees).");
  if (tracked_button("Close")) shown = false;
  ImGui::End();
}

}  // namespace candide::gui
