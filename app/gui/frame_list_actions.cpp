// What the frame list's buttons do to the selected frames (frame_list_panel.h). Each is one
// undo step over every frame it changed, as one drag or one run is.
#include <algorithm>

#include "candide/geometry/pose_edit.h"
#include "candide/util/text.h"
#include "gui/studio_app.h"

namespace candide::gui {

namespace {
std::string frames_text(int n) { return counted(n, "frame"); }
}  // namespace

void StudioApp::accept_frames(const std::vector<int>& frames) {
  if (refused_during_run("Accepting frames")) return;
  // As K on each frame: a fit becomes a key frame unless its pose folds the mesh.
  UndoStep step{"accept " + frames_text(int(frames.size())) + " as key", {}};
  int folded = 0, unfitted = 0;
  for (int f : frames) {
    if (!session_->has_fit(f)) {
      ++unfitted;
      continue;
    }
    const FrameRecord& before = session_->record(f);
    if (before.status == FrameStatus::key) continue;
    if (!is_plausible_key_pose(pose_of(before.b))) {
      ++folded;
      continue;
    }
    FrameRecord r = before;
    r.status = FrameStatus::key;
    step.changes.push_back(session_->replace(f, std::move(r)));
  }
  const int accepted = int(step.changes.size());
  if (accepted) session_->history.push(std::move(step));
  std::string text = "Accepted " + frames_text(accepted) + " as key frames";
  if (folded)
    text += "; " + frames_text(folded) + " kept back, their pitch or yaw beyond ±" + std::to_string(int(kMaxKeyTiltDeg)) +
            "° (a folded mesh)";
  if (unfitted) text += "; " + frames_text(unfitted) + " without a fit";
  set_status(text + ".");
}

void StudioApp::delete_fits(const std::vector<int>& frames) {
  if (refused_during_run("Deleting fits")) return;
  UndoStep step{"delete the fits of " + frames_text(int(frames.size())), {}};
  for (int f : frames) {
    if (!session_->has_fit(f)) continue;
    FrameRecord empty;
    empty.frame = f;
    step.changes.push_back(session_->replace(f, std::move(empty)));
    // A pin holds a vertex of this fit where the person put it; with the fit gone it would
    // anchor the next drag to a place nobody chose.
    if (auto it = session_->pins.find(f); it != session_->pins.end()) {
      for (int v : it->second) step.pins_removed.emplace_back(f, v);
      session_->pins.erase(it);
    }
  }
  const int deleted = int(step.changes.size());
  if (deleted) session_->history.push(std::move(step));
  set_status("Deleted the fits of " + frames_text(deleted) + (deleted ? " (Ctrl+Z brings them back)." : "."));
}

void StudioApp::repropagate(const std::vector<int>& frames) {
  if (refused_during_run("Re-propagating") || frames.empty()) return;
  // From the first selected frame's fit over the rest of the range, as Propagate would.
  const int from = frames.front(), to = frames.back();
  // A range picked while sorted by error is scattered frames: a run over the span between
  // them would replace fits nobody selected. Frames without a fit in the span are the hole
  // the run is meant to fill.
  for (int g = from + 1, k = 1; g < to; ++g) {
    const bool chosen = k < int(frames.size()) && frames[size_t(k)] == g;
    if (chosen) ++k;
    else if (session_->has_fit(g))
      return set_status("Re-propagate runs along the video and frame " + std::to_string(g) +
                        ", between the selected ones, is not selected: sort the list by frame to select a range.");
  }
  if (!session_->has_fit(from))
    return set_status("Frame " + std::to_string(from) + ", the first selected, has no fit to propagate from.");
  if (from == to) return set_status("Select more than one frame to re-propagate over.");
  go_to(from);
  start_run(from, to);
}

}  // namespace candide::gui
