// What a background job hands back, applied on the UI thread: each finished frame as it
// comes (a whole run is one undo step; a frame an earlier run fitted better keeps that fit),
// and when the job ends, its outcome in the status line and what follows from it (the
// trained models kept, the run compared with the fits it met, an autosave).
#include <cmath>
#include <cstdio>

#include "gui/studio_app.h"
#include "candide/track/better_fit.h"
#include "candide/util/text.h"

namespace candide::gui {

void StudioApp::poll_job() {
  if (!jobs_.job) return;
  const bool finished = jobs_.job->finished();  // read before taking, so no result is left behind
  std::vector<FrameRecord> results = jobs_.job->take_results();
  if (jobs_.job->kind() == JobKind::review) {
    apply_review(results);
    if (finished) finish_job();
    return;
  }
  const bool run = jobs_.job->kind() == JobKind::propagate;
  if (run) autosave_.run_frames_unsaved += static_cast<int>(results.size());
  // Auto-fit's σ (handed over with its record) first, so the record is drawn under the σ it
  // was fitted with; undone with it.
  if (jobs_.job->kind() == JobKind::detect) {
    const Eigen::VectorXd sigma = jobs_.job->take_sigma();
    if (sigma.size() > 0 && sigma != session_->basis().shape_parameters()) {
      jobs_.step.sigma_before = session_->basis().shape_parameters();
      jobs_.step.sigma_after = sigma;
      session_->set_sigma(sigma);
    }
  }
  for (FrameRecord& r : results) {
    const int f = r.frame;
    // A frame an earlier run fitted better keeps that fit (track/better_fit.h); the run goes
    // on from its own fit, and the status line counts the frames kept.
    if (run && !jobs_.change_of_frame.count(f) && keeps_existing_fit(session_->record(f), r)) {
      jobs_.kept_earlier.push_back(f);
      if (jobs_.follow) session_->current = f;
      continue;
    }
    FrameChange c = session_->replace(f, std::move(r));
    // One step per run: a frame changed twice keeps its first "before".
    auto it = jobs_.change_of_frame.find(f);
    if (it == jobs_.change_of_frame.end()) {
      jobs_.change_of_frame[f] = jobs_.step.changes.size();
      jobs_.step.changes.push_back(std::move(c));
    } else {
      jobs_.step.changes[it->second].after = std::move(c.after);
    }
    if (jobs_.follow) session_->current = f;
  }
  if (!finished) return maybe_autosave_during_run();
  finish_job();
}

void StudioApp::finish_job() {
  const JobOutcome ended = jobs_.job->outcome();
  const std::string& outcome = ended.text;
  const JobKind kind = jobs_.job->kind();
  if (kind == JobKind::review) {
    // A check that measured has said so (apply_review); else its outcome says why not.
    const std::string frame = std::to_string(jobs_.job->to());
    if (ended.kind == JobOutcome::Kind::no_face)
      set_status("Checking frame " + frame + ": the landmark detector found no face (" + outcome + ").");
    else if (ended.kind != JobOutcome::Kind::done) set_status("Checking frame " + frame + ": " + outcome + ".");
    jobs_.job.reset();
    return;
  }
  const int adapted = static_cast<int>(jobs_.step.changes.size());
  if (kind == JobKind::train) {
    if (auto t = jobs_.job->take_trained()) {
      trained_ = std::move(t);
      // The warning first: a status line wider than the window shows its start.
      const std::string warning = too_few_keys_warning(trained_->texture);
      set_status(warning + (warning.empty() ? "" : " ") + "Texture model " + outcome + "; adapts and propagations use it now.");
      keep_trained_models();  // its own status line when it cannot
    } else {
      set_status("Training " + outcome + ".");
    }
    jobs_.job.reset();
    return;
  }
  const int to = jobs_.job->to();
  if (kind == JobKind::propagate) compare_with_earlier_fits();
  session_->history.push(std::move(jobs_.step));
  jobs_.step = UndoStep{};
  jobs_.job.reset();
  if (kind == JobKind::detect) {
    if (adapted) set_status("Auto-fit " + outcome + " on frame " + std::to_string(to) + " and placed the mesh there.");
    else if (ended.kind == JobOutcome::Kind::no_face)
      set_status("No face found on frame " + std::to_string(to) + " (" + outcome + "); place the mesh by dragging it.");
    else set_status("Auto-fit " + outcome + ".");
    return;
  }
  if (kind == JobKind::adapt) {
    if (adapted) {
      const FrameRecord& r = session_->record(to);
      char text[200];
      std::snprintf(text, sizeof text, "Adapted frame %d with %s: error (Eq. 4) %.2f, %s.", to, to_string(r.source), r.error,
                    outcome.c_str());
      set_status(text);
      autosave();
    } else {
      set_status("Adapting frame " + std::to_string(to) + " " + outcome + ".");
    }
    return;
  }
  std::string kept;
  const int n_kept = static_cast<int>(jobs_.kept_earlier.size());
  if (n_kept > 0) kept = "; " + counted(n_kept, "frame") + " kept an earlier run's better fit";
  jobs_.kept_earlier.clear();
  set_status("Propagation " + std::string(adapted ? "fitted " + counted(adapted, "frame") : "fitted nothing") +
             kept + ": " + outcome + last_run_.summary() + ".");
  if (adapted) autosave();
}

std::string too_few_keys_warning(const TextureModel& texture) {
  // PCA of n key frames gives at most n − 1 modes. A model that needed every one of them to
  // reach its variance target (2 keys: 1 mode, "100% variance") holds the appearance of
  // those frames and nothing between them: more key frames are what it lacks.
  const int n = texture.training_size();
  if (texture.mode_count() < n - 1) return {};
  return "Too few key frames to be useful: " + counted(texture.mode_count(), "texture mode") + " from " +
         counted(n, "frame") + ", all the model could take from them; mark more key frames, of other poses and expressions, "
         "and train again.";
}

std::string StudioApp::describe_worst(int f) const {
  const FrameRecord& r = session_->record(f);
  char text[200];
  if (std::isfinite(relative_error(r)))
    std::snprintf(text, sizeof text, "Frame %d has the worst error of the tracked frames: %.3f of lost (Eq. 4 %.2f over its run's lost threshold %.2f).",
                  f, relative_error(r), r.error, r.lost_threshold);
  else std::snprintf(text, sizeof text, "Frame %d has the worst error of the tracked frames: Eq. 4 %.2f (scored without a lost threshold).", f, r.error);
  return text;
}

void StudioApp::compare_with_earlier_fits() {
  last_run_ = compare_run(*session_, jobs_.step, jobs_.kept_earlier, jobs_.job->take_previous_scores());
  // The frames that kept an earlier fit take its error on this run's scale, so every frame
  // the run went over is scored on one scale (not an undo step: the fits stay as they are).
  for (int f : jobs_.kept_earlier) {
    const FitChange& c = last_run_.frames.at(f);
    if (!std::isfinite(c.after)) continue;
    FrameRecord& r = session_->mutable_frames()[f];
    r.lost_threshold = last_run_.lost_threshold;
    r.error = c.after * last_run_.lost_threshold;
    session_->mark_unsaved();
  }
}

}  // namespace candide::gui
