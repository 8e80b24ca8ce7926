#pragma once
// The background job in progress (a propagation, an adapt, an auto-fit, a check, a training)
// and the undo step its results are gathered into: a whole run is one step.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gui/background_job.h"
#include "gui/undo_history.h"

namespace candide::gui {

struct RunState {
  std::unique_ptr<BackgroundJob> job;  // null when none runs
  UndoStep step;
  std::map<int, size_t> change_of_frame;  // frame → its change in `step` (a frame changed twice keeps one)
  std::vector<int> kept_earlier;  // frames of the running propagation that kept an earlier run's better fit
  bool follow = true;    // "View follows the run"
  std::string refused;   // an action refused while the run went on, named again when it ends

  // A new job, its results gathered into a step labelled `label` (none: not an undo step).
  void start(std::unique_ptr<BackgroundJob> j, UndoStep s = UndoStep{}) {
    step = std::move(s);
    change_of_frame.clear();
    kept_earlier.clear();
    refused.clear();
    job = std::move(j);
  }
};

}  // namespace candide::gui
