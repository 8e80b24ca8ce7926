// File → "Import landmarks for this frame" and "Fit shape from key frames": the person's
// shape units σ from landmarks, by the same engine call as `--init-landmarks` and
// `candide fit-shape` (engine/candide/fit/landmark_start.h, fit/shape_from_landmarks.h). Each is one
// undo step holding σ before and after and every frame fit it changed.
#include <cstdio>

#include "candide/fit/landmark_start.h"
#include "gui/studio_app.h"
#include "candide/util/input_error.h"

namespace candide::gui {

void StudioApp::import_landmarks(const std::string& path) {
  if (refused_during_run("Importing landmarks")) return;
  const int f = session_->current;
  try {
    const LandmarkStart start = start_from_landmark_files(session_->basis(), {path}, ShapeMode::fit);
    const FrameRecord before = session_->record(f);
    const Eigen::VectorXd sigma_before = session_->basis().shape_parameters();
    session_->set_sigma(start.sigma);  // first, so the record is projected with the new σ
    session_->replace(f, session_->make_record(f, fit_to_parameters(start.fits.front(), session_->basis()), FrameStatus::key,
                                               RecordSource::landmarks));
    push_step("import landmarks " + path, before, &sigma_before);
    session_->mark_unsaved();
    char rms[64];
    std::snprintf(rms, sizeof rms, " (RMS %.2f px)", start.rms);
    set_status("Fitted frame " + std::to_string(f) + " and the shape units to " + path + rms +
               (start.warnings.empty() ? "." : ". " + start.warnings.front()));
  } catch (const InputError& e) {
    set_status(e.what());
  }
}

void StudioApp::fit_shape_from_key_frames() {
  if (refused_during_run("Fitting the shape")) return;
  // A key frame's vertices are the person's accepted fit; the vertices they placed (pins)
  // carry the evidence, so with four or more pins only those count, else the whole mesh.
  std::vector<int> keys;
  std::vector<LandmarkFrame> frames;
  for (const FrameRecord& r : session_->frames()) {
    if (r.status != FrameStatus::key || r.b.size() == 0) continue;
    LandmarkFrame lf;
    lf.points = session_->vertices(r.frame);
    lf.start = r.b;
    if (auto it = session_->pins.find(r.frame); it != session_->pins.end() && it->second.size() >= 4) {
      lf.weights.assign(lf.points.cols(), 0.0);
      for (int v : it->second) lf.weights[v] = 1.0;
    }
    keys.push_back(r.frame);
    frames.push_back(std::move(lf));
  }
  if (keys.empty()) return set_status("There is no key frame to fit the shape to: mark fitted frames with K first.");
  try {
    const ShapeFitResult r = fit_shape_to_frames(session_->basis(), frames);
    UndoStep step{"fit shape from " + std::to_string(keys.size()) + " key frames", {}};
    step.sigma_before = session_->basis().shape_parameters();
    std::vector<FrameRecord> before;
    for (int f : keys) before.push_back(session_->record(f));
    session_->set_sigma(r.sigma);
    for (size_t i = 0; i < keys.size(); ++i) {
      session_->replace(keys[i], session_->make_record(keys[i], r.b[i], FrameStatus::key, before[i].source));
      step.changes.push_back(FrameChange{before[i], session_->record(keys[i])});
    }
    step.sigma_after = r.sigma;
    session_->history.push(std::move(step));
    session_->mark_unsaved();
    char rms[64];
    std::snprintf(rms, sizeof rms, " (RMS %.2f px).", r.rms);
    set_status("Fitted the shape units to " + std::to_string(keys.size()) + " key frames" + rms);
  } catch (const InputError& e) {
    set_status(e.what());
  }
}

}  // namespace candide::gui
