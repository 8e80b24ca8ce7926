// The end of a vertex drag, and what a change of the shape units owes the key frames. σ is
// the person's, shared by every frame, so a shape change made on one frame would move the
// vertices of frames the person already approved; each such key frame gets the pose and
// AUs that bring its vertices back to where they were (fit/key_refit.h: the least largest
// vertex move), so approving a frame stays approving those vertex positions.
#include <algorithm>
#include <cstdio>

#include "candide/fit/key_refit.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/pose_edit.h"
#include "gui/studio_app.h"

namespace candide::gui {

void StudioApp::end_vertex_drag(int vertex) {
  const int f = session_->current;
  const FrameRecord& after = session_->record(f);
  if (!after.b.size()) return;
  const Eigen::VectorXd& sigma = session_->basis().shape_parameters();
  const bool fit_changed = drag_.before.b.size() != after.b.size() || drag_.before.b != after.b ||
                           drag_.before.status != after.status;
  const bool sigma_changed = drag_.sigma_before != sigma;
  if (!fit_changed && !sigma_changed) return drag_.basis.reset();  // a click on a vertex: nothing to undo
  UndoStep step{"drag vertex " + std::to_string(vertex), {}};
  if (fit_changed) step.changes.push_back(FrameChange{drag_.before, after});
  if (sigma_changed) {
    step.sigma_before = drag_.sigma_before;
    step.sigma_after = sigma;
    refit_other_keys(*drag_.basis, f, step);
  }
  if (session_->pins[f].insert(vertex).second) step.pins_added.emplace_back(f, vertex);
  session_->history.push(std::move(step));
  if (after.status != FrameStatus::key)
    set_status("Frame " + std::to_string(f) + "'s pose is beyond ±" + std::to_string(int(kMaxKeyTiltDeg)) +
               "° of pitch or yaw (a folded mesh), so it is not kept as a key frame.");
  drag_.basis.reset();
}

void StudioApp::push_sigma_step(const std::string& label, const Eigen::VectorXd& sigma_before) {
  UndoStep step{label, {}};
  step.sigma_before = sigma_before;
  step.sigma_after = session_->basis().shape_parameters();
  if (step.sigma_before == step.sigma_after) return;
  ShapeBasis old_basis = session_->basis();
  old_basis.set_shape_parameters(sigma_before);
  refit_other_keys(old_basis, session_->current, step);
  session_->history.push(std::move(step));
}

void StudioApp::refit_other_keys(const ShapeBasis& old_basis, int except, UndoStep& step) {
  int refitted = 0;
  double largest = 0;  // the largest vertex move left on any re-fitted key frame
  for (int g = 0; g < session_->frame_count(); ++g) {
    if (g == except || !session_->has_fit(g) || session_->record(g).status != FrameStatus::key) continue;
    const FrameRecord before = session_->record(g);
    const Eigen::Matrix2Xd approved = project_parameters(before.b, old_basis);
    const KeyRefitResult r = refit_key_to_vertices(session_->basis(), approved, before.b);
    largest = std::max(largest, r.largest_move);
    FrameChange c = session_->replace(g, session_->make_record(g, r.b, before.status, before.source, before.error));
    step.changes.push_back(std::move(c));
    ++refitted;
  }
  if (refitted) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "The shape is the whole video's: re-fitted the pose and AUs of %d other key frame%s to %s own vertices "
                  "(no vertex moved by more than %.2f px).",
                  refitted, refitted == 1 ? "" : "s", refitted == 1 ? "its" : "their", largest);
    set_status(text);
  }
}

}  // namespace candide::gui
