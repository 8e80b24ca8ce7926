#pragma once
// Undo / redo over per-frame fits. A step is every frame record one action changed, before
// and after: one drag, one slider edit, one auto-fit, one whole propagation run. Steps store
// only the frames they touched, so a 5000-frame project does not copy itself per step.
#include <string>
#include <vector>

#include "candide/io/frame_table.h"

namespace candide::gui {

struct FrameChange {
  FrameRecord before, after;
};

struct UndoStep {
  UndoStep() = default;
  explicit UndoStep(std::string label_, std::vector<FrameChange> changes_ = {})
      : label(std::move(label_)), changes(std::move(changes_)) {}

  std::string label;  // "drag vertex 7", "propagate 12→61"
  std::vector<FrameChange> changes;
  // The project-wide shape units before and after, when the step changed them (a shape
  // unit slider, a vertex drag with "shape" unlocked); empty otherwise. The caller applies
  // them (Session::set_sigma), since σ moves every frame's vertices.
  Eigen::VectorXd sigma_before, sigma_after;
  // Vertices the step pinned (frame, vertex): undo unpins them, redo pins them again.
  std::vector<std::pair<int, int>> pins_added;
  // Vertices the step unpinned (the pins of a fit it deleted): undo pins them again.
  std::vector<std::pair<int, int>> pins_removed;
};

class UndoHistory {
 public:
  // Records a finished action; drops the redo branch. Empty steps are ignored.
  void push(UndoStep step);
  bool can_undo() const { return next_ > 0; }
  bool can_redo() const { return next_ < steps_.size(); }
  // Writes the step's "before" (undo) or "after" (redo) records into `frames`; returns the
  // step's label, or nothing when there is nothing to undo / redo.
  const UndoStep* undo(std::vector<FrameRecord>& frames);
  const UndoStep* redo(std::vector<FrameRecord>& frames);
  size_t size() const { return steps_.size(); }

 private:
  std::vector<UndoStep> steps_;
  size_t next_ = 0;  // steps_[0, next_) are applied
  static constexpr size_t kMaxSteps = 500;
};

}  // namespace candide::gui
