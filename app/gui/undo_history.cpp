#include "gui/undo_history.h"

namespace candide::gui {

void UndoHistory::push(UndoStep step) {
  if (step.changes.empty() && step.sigma_before.size() == 0) return;
  steps_.resize(next_);
  steps_.push_back(std::move(step));
  if (steps_.size() > kMaxSteps) steps_.erase(steps_.begin());
  next_ = steps_.size();
}

const UndoStep* UndoHistory::undo(std::vector<FrameRecord>& frames) {
  if (!can_undo()) return nullptr;
  const UndoStep& s = steps_[--next_];
  // Reverse order, so a step that touched one frame twice ends at its first "before".
  for (auto it = s.changes.rbegin(); it != s.changes.rend(); ++it)
    if (it->before.frame >= 0 && it->before.frame < static_cast<int>(frames.size())) frames[it->before.frame] = it->before;
  return &s;
}

const UndoStep* UndoHistory::redo(std::vector<FrameRecord>& frames) {
  if (!can_redo()) return nullptr;
  const UndoStep& s = steps_[next_++];
  for (const auto& c : s.changes)
    if (c.after.frame >= 0 && c.after.frame < static_cast<int>(frames.size())) frames[c.after.frame] = c.after;
  return &s;
}

}  // namespace candide::gui
