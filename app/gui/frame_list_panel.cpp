#include "gui/frame_list_panel.h"

#include <imgui.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "gui/gui_style.h"
#include "gui/run_comparison.h"
#include "gui/session.h"
#include "gui/widget_registry.h"
#include "candide/render/overlay_style.h"
#include "candide/track/review_check.h"

namespace candide::gui {

namespace {
// Status order, ascending: what needs a look first (lost, re-detected), what a person made last.
int status_order(FrameStatus s) {
  switch (s) {
    case FrameStatus::lost: return 0;
    case FrameStatus::redetected: return 1;
    case FrameStatus::propagated: return 2;
    case FrameStatus::adapted: return 3;
    case FrameStatus::key: return 4;
    case FrameStatus::none: return 5;
  }
  return 5;
}

// FNV-1a over the bytes of each value.
struct Signature {
  uint64_t h = 1469598103934665603ull;
  template <class T>
  void add(const T& v) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
  }
};

double sort_value(const FrameRecord& r, FrameListColumn c) {
  return c == FrameListColumn::error ? relative_error(r) : r.review;
}

// A click on the row at `pos` of the order: Shift extends from the anchor (in the order shown),
// Ctrl adds or removes one row, a plain click selects only this one.
void click_row(FrameListState& s, int pos, bool shift, bool ctrl) {
  const int f = s.order[size_t(pos)];
  if (shift && s.anchor >= 0) {
    const auto it = std::find(s.order.begin(), s.order.end(), s.anchor);
    if (it != s.order.end()) {
      if (!ctrl) s.clear_selection();
      const int a = int(it - s.order.begin());
      for (int p = std::min(a, pos); p <= std::max(a, pos); ++p) s.selected[size_t(s.order[size_t(p)])] = 1;
      return;
    }
  }
  if (ctrl) {
    s.selected[size_t(f)] ^= 1;
  } else {
    s.clear_selection();
    s.selected[size_t(f)] = 1;
  }
  s.anchor = f;
}

void draw_row(const FrameRecord& r, const FitChange* change) {
  ImGui::TableSetColumnIndex(1);
  ImGui::TextColored(status_text_colour(r.status), "%s", to_string(r.status));
  if (r.source != RecordSource::none) {
    ImGui::SameLine(0, 4);
    ImGui::TextDisabled("%s", to_string(r.source));
  }
  ImGui::TableSetColumnIndex(2);
  const double rel = relative_error(r);
  if (std::isfinite(rel)) {
    // 1 = lost, as the timeline's red line.
    if (rel >= 1.0) ImGui::TextColored(status_text_colour(FrameStatus::lost), "%.3f", rel);
    else ImGui::Text("%.3f", rel);
  } else if (std::isfinite(r.error)) {
    ImGui::TextDisabled("(%.1f)", r.error);  // Eq. 4 without a lost threshold: not comparable
  } else {
    ImGui::TextDisabled("-");
  }
  ImGui::TableSetColumnIndex(3);
  if (std::isfinite(r.review)) {
    if (flagged_for_review(r)) ImGui::TextColored(ImVec4(0.16f, 0.92f, 0.78f, 1.0f), "%.3f !", r.review);
    else ImGui::Text("%.3f", r.review);
  } else {
    ImGui::TextDisabled("-");
  }
  ImGui::TableSetColumnIndex(4);
  if (!change) {
    ImGui::TextDisabled("-");
  } else if (change->kept_earlier || change->moved_px == 0) {
    ImGui::TextDisabled("kept");
  } else {
    const bool compared = std::isfinite(change->before) && std::isfinite(change->after);
    const ImVec4 colour = !compared ? ImGui::GetStyleColorVec4(ImGuiCol_Text)
                          : change->better() ? ImVec4(0.45f, 0.85f, 0.45f, 1.0f)
                                             : ImVec4(0.95f, 0.45f, 0.40f, 1.0f);
    ImGui::TextColored(colour, "%.1f", change->moved_px);
    if (compared && ImGui::IsItemHovered())
      ImGui::SetTooltip("moved %.1f px; error %.3f → %.3f of lost on the last run's scale", change->moved_px, change->before,
                        change->after);
  }
}

void draw_actions(FrameListState& state, bool busy, Requests& out) {
  if (tracked_button("Fit panel")) state.shown = false;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Back to the Fit panel (Ctrl+L)");
  ImGui::SameLine();
  ImGui::Checkbox("fitted only", &state.fitted_only);
  widgets().note("fitted only");
  ImGui::SameLine();
  const int selected = int(std::count(state.selected.begin(), state.selected.end(), char(1)));
  ImGui::TextDisabled("%d selected", selected);
  ImGui::BeginDisabled(busy || selected == 0);
  if (tracked_button("Accept as key")) out.push_back(request::AcceptFrames{state.selection()});
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Mark the selected fits key frames (approved, as K does); one undo step");
  ImGui::SameLine();
  if (tracked_button("Delete fits")) out.push_back(request::DeleteFits{state.selection()});
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Remove the selected frames' fits; one undo step (Ctrl+Z brings them back)");
  ImGui::SameLine();
  if (tracked_button("Re-propagate")) out.push_back(request::Repropagate{state.selection()});
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Run the selected adapter from the first selected frame's fit to the last selected frame");
  ImGui::EndDisabled();
}

void read_sort(FrameListState& state) {
  ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs();
  if (!specs || !specs->SpecsDirty) return;
  if (specs->SpecsCount > 0) {
    state.sort = static_cast<FrameListColumn>(specs->Specs[0].ColumnUserID);
    state.descending = specs->Specs[0].SortDirection == ImGuiSortDirection_Descending;
  }
  specs->SpecsDirty = false;
}

// The table, its columns and their headers (drawn by hand, so a script can click one by
// name: "frames: error"); false when the table is not shown.
bool begin_table(FrameListState& state) {
  const ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("frames", 5, flags, ImVec2(0, ImGui::GetContentRegionAvail().y))) return false;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("frame", ImGuiTableColumnFlags_DefaultSort | ImGuiTableColumnFlags_WidthFixed, 58,
                          ImGuiID(FrameListColumn::frame));
  ImGui::TableSetupColumn("status", ImGuiTableColumnFlags_WidthStretch, 0, ImGuiID(FrameListColumn::status));
  ImGui::TableSetupColumn("error", ImGuiTableColumnFlags_PreferSortDescending | ImGuiTableColumnFlags_WidthFixed, 52,
                          ImGuiID(FrameListColumn::error));
  ImGui::TableSetupColumn("review", ImGuiTableColumnFlags_PreferSortDescending | ImGuiTableColumnFlags_WidthFixed, 56,
                          ImGuiID(FrameListColumn::review));
  // Px the last run moved the fit; the run's, so not a sort of the project's frames.
  ImGui::TableSetupColumn("moved", ImGuiTableColumnFlags_NoSort | ImGuiTableColumnFlags_WidthFixed, 46);
  read_sort(state);
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  for (int c = 0; c < 5; ++c) {
    ImGui::TableSetColumnIndex(c);
    const char* name = ImGui::TableGetColumnName(c);
    ImGui::TableHeader(name);
    widgets().note((std::string("frames: ") + name).c_str());
  }
  return true;
}

// The place in the order shown of the current frame's row when the current frame changed
// since the list was last drawn (so its row is to be brought into view), else -1. Only on a
// change: between changes the person scrolls the list freely. The first list drawn (for this
// media) opens at its top, where the sorted-by column's first rows are.
int row_to_reveal(FrameListState& state, const Session& session) {
  const int listed = state.listed_current;
  state.listed_current = session.current;
  if (session.current == listed || listed < 0) return -1;
  const auto it = std::find(state.order.begin(), state.order.end(), session.current);
  return it == state.order.end() ? -1 : int(it - state.order.begin());  // not listed: unfitted, filtered out
}

// True when the last item lies wholly inside the list's visible rows (below the frozen header).
bool last_row_in_view() {
  const ImDrawList* draw = ImGui::GetWindowDrawList();
  return ImGui::GetItemRectMin().y >= draw->GetClipRectMin().y && ImGui::GetItemRectMax().y <= draw->GetClipRectMax().y;
}

// The rows on screen only (ImGuiListClipper), in the order shown, and the current frame's row
// when it is to be revealed.
void draw_rows(FrameListState& state, const Session& session, const RunComparison& last_run, Requests& out) {
  const bool shift = ImGui::GetIO().KeyShift, ctrl = ImGui::GetIO().KeyCtrl;
  const int reveal = row_to_reveal(state, session);
  ImGuiListClipper clipper;
  clipper.Begin(int(state.order.size()));
  // The clipper skips rows off screen; the row to reveal is laid out wherever it is, so the
  // scroll can be aimed at it.
  if (reveal >= 0) clipper.ForceDisplayRangeByIndices(reveal, reveal + 1);
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const int f = state.order[size_t(i)];
      const FrameRecord& r = session.record(f);
      ImGui::TableNextRow();
      if (f == session.current)
        ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, ImGui::GetColorU32(ImVec4(0.35f, 0.35f, 0.20f, 0.65f)));
      ImGui::TableSetColumnIndex(0);
      char label[32];
      std::snprintf(label, sizeof label, "%d##row", f);
      const bool clicked = ImGui::Selectable(label, state.selected[size_t(f)] != 0, ImGuiSelectableFlags_SpanAllColumns);
      // The modifiers held when the button went down count, not those at its release.
      if (ImGui::IsItemActivated()) state.press_shift = shift, state.press_ctrl = ctrl;
      if (clicked) {
        click_row(state, i, state.press_shift, state.press_ctrl);
        out.push_back(request::GoTo{f});
        state.listed_current = f;  // the person's own click: the row is where they clicked it
      }
      // Centred when out of view; a row already in view stays put, so stepping with the arrow
      // keys does not make the list jump at every frame.
      if (i == reveal && !last_row_in_view()) ImGui::SetScrollHereY(0.5f);
      // For scripts: by its place in the order shown, and by its frame.
      widgets().note(("frames: row " + std::to_string(i)).c_str());
      widgets().note(("frames: frame " + std::to_string(f)).c_str());
      draw_row(r, last_run.of(session, f));
    }
  }
}

}  // namespace

std::vector<int> FrameListState::selection() const {
  std::vector<int> out;
  for (size_t f = 0; f < selected.size(); ++f)
    if (selected[f]) out.push_back(int(f));
  return out;
}

void FrameListState::clear_selection() { std::fill(selected.begin(), selected.end(), char(0)); }

uint64_t order_signature(const FrameListState& state, const Session& session) {
  Signature s;
  s.add(session.frame_count());
  s.add(state.fitted_only);
  s.add(state.sort);
  s.add(state.descending);
  for (const FrameRecord& r : session.frames()) {
    s.add(r.b.size());
    s.add(r.status);
    s.add(r.error);
    s.add(r.lost_threshold);
    s.add(r.review);
  }
  return s.h;
}

std::vector<int> sorted_frames(const FrameListState& state, const Session& session) {
  std::vector<int> order;
  order.reserve(size_t(session.frame_count()));
  for (int f = 0; f < session.frame_count(); ++f)
    if (!state.fitted_only || session.has_fit(f)) order.push_back(f);
  const FrameListColumn c = state.sort;
  const bool down = state.descending;
  const auto& frames = session.frames();
  const auto by_frame = [down](int a, int b) { return down ? a > b : a < b; };
  if (c == FrameListColumn::frame) {
    std::sort(order.begin(), order.end(), by_frame);
  } else if (c == FrameListColumn::status) {
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      const int sa = status_order(frames[size_t(a)].status), sb = status_order(frames[size_t(b)].status);
      if (sa != sb) return down ? sa > sb : sa < sb;
      return a < b;
    });
  } else {
    // Unscored frames (NaN) last whichever way the column sorts.
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      const double va = sort_value(frames[size_t(a)], c), vb = sort_value(frames[size_t(b)], c);
      const bool fa = std::isfinite(va), fb = std::isfinite(vb);
      if (fa != fb) return fa;
      if (fa && va != vb) return down ? va > vb : va < vb;
      return a < b;
    });
  }
  return order;
}

Requests draw_frame_list(FrameListState& state, const Session& session, bool busy, const RunComparison& last_run) {
  Requests out;
  if (state.selected.size() != size_t(session.frame_count())) {
    state.selected.assign(size_t(session.frame_count()), 0);
    state.anchor = -1;
  }
  draw_actions(state, busy, out);
  if (!begin_table(state)) return out;
  // Sorted again only when what the order depends on changed.
  const uint64_t signature = order_signature(state, session);
  if (!state.order_valid || signature != state.order_of) {
    state.order = sorted_frames(state, session);
    state.order_of = signature;
    state.order_valid = true;
  }
  draw_rows(state, session, last_run, out);
  ImGui::EndTable();
  return out;
}

}  // namespace candide::gui
