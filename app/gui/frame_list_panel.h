#pragma once
// The frame list (View → Frame list, Ctrl+L): every frame in a table, sortable by frame, by
// status and provenance, by the error relative to the lost threshold (1 = lost, as the
// timeline draws it) and by the review distance, with how far the last run moved each
// earlier fit (green: better on the run's scale, red: worse); a click jumps to the frame, Shift+click
// selects the rows between, Ctrl+click adds or removes one; when the current frame changes by
// other means, the list scrolls to its row; the selection is accepted as key
// frames, its fits deleted, or the selected adapter re-run over it. Drawn ImGui-style: a free
// function of its own state and the session, returning what the person asked for; the app
// carries it out (frame_list_actions.cpp). Built for long videos: only the rows on screen are
// drawn (ImGuiListClipper) and the order is sorted again only when the sort or the frames'
// statuses, errors or review distances changed.
#include <cstdint>
#include <vector>

#include "gui/requests.h"

namespace candide::gui {

class Session;
struct RunComparison;

enum class FrameListColumn { frame, status, error, review };

struct FrameListState {
  bool shown = false;       // in the side panel's place
  bool fitted_only = true;  // hide frames without a fit
  FrameListColumn sort = FrameListColumn::frame;
  bool descending = false;
  // The frames in the order shown, and what it was computed from.
  std::vector<int> order;
  uint64_t order_of = 0;  // order_signature() of the data and sort the order was built for
  bool order_valid = false;
  std::vector<char> selected;  // per frame
  int anchor = -1;             // the frame a Shift+click extends from
  bool press_shift = false, press_ctrl = false;  // held when the row under the mouse was pressed
  // The current frame when the list was last drawn: when it changes by anything but a click
  // in the list (the timeline, a key, the frame field, a run the view follows), the list
  // scrolls its row into view once, and leaves the scrolling to the person otherwise.
  int listed_current = -1;  // -1: no list drawn yet

  // The selected frames, in frame order.
  std::vector<int> selection() const;
  void clear_selection();
  void forget() { selected.clear(), order.clear(), order_valid = false, anchor = -1, listed_current = -1; }  // another media opened
};

// `busy`: a job runs (the actions are off until it ends). `last_run`: what the last run did
// to the frames fitted before it (the "moved" column). Returns a jump to a clicked row and
// the actions on the selection; "Fit panel" closes the list itself (state.shown).
Requests draw_frame_list(FrameListState& state, const Session& session, bool busy, const RunComparison& last_run);

// What the order depends on: the frame count, each frame's fit presence, status, error, lost
// threshold and review distance, the filter and the sort. O(frames), with no allocation, so
// it is cheap to take every UI frame (the sort it guards is not).
uint64_t order_signature(const FrameListState& state, const Session& session);
// The frames to show, sorted (ties by frame number; unscored frames last in either direction).
std::vector<int> sorted_frames(const FrameListState& state, const Session& session);

}  // namespace candide::gui
