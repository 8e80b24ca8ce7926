// What the buttons and keys do: navigation, auto-fit, key frames, propagation runs, undo,
// saving. Every change to the fits goes through an undo step here.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "candide/geometry/pose_edit.h"
#include "gui/studio_app.h"
#include "candide/project/project_frames.h"
#include "candide/track/review_check.h"
#include "candide/util/input_error.h"

namespace candide::gui {

namespace fs = std::filesystem;

void StudioApp::go_to(int frame) {
  const int to = std::clamp(frame, 0, session_->frame_count() - 1);
  // Every move a person makes comes here (timeline, keys, frame field, jumps). While the view
  // follows a run, the next result would pull the view back and the move would look ignored:
  // the person's move wins, following stops, and the status line says how to resume it.
  if (jobs_.job && jobs_.follow && to != session_->current) {
    jobs_.follow = false;
    set_status("Stopped following the run to show frame " + std::to_string(to) +
               "; tick \"View follows the run\" to follow it again.");
  }
  session_->current = to;
}

void StudioApp::set_fit(const Eigen::VectorXd& b) {
  // The person's fit is a key frame, unless its pose folds the mesh.
  const int f = session_->current;
  const FrameStatus status = is_plausible_key_pose(pose_of(b)) ? FrameStatus::key : FrameStatus::adapted;
  session_->replace(f, session_->make_record(f, b, status, RecordSource::person));
}

void StudioApp::push_step(const std::string& label, const FrameRecord& before, const Eigen::VectorXd* sigma_before) {
  const int f = before.frame;
  const FrameRecord& after = session_->record(f);
  const bool same = before.status == after.status && before.b.size() == after.b.size() &&
                    (before.b.size() == 0 || before.b == after.b);
  const Eigen::VectorXd& sigma = session_->basis().shape_parameters();
  const bool same_sigma = !sigma_before || *sigma_before == sigma;
  if (same && same_sigma) return;
  UndoStep step{label, {}};
  if (!same) step.changes.push_back(FrameChange{before, after});
  if (!same_sigma) step.sigma_before = *sigma_before, step.sigma_after = sigma;
  session_->history.push(std::move(step));
}

bool StudioApp::refused_during_run(const char* action) {
  if (!jobs_.job) return false;
  // Said, not silently dropped: a key pressed as a run ends looked lost. Not queued either:
  // the run may change the very fit the action was meant for, so it is refused, in words
  // that say so. The run's own closing line repeats it (frame()), since the run's progress
  // overwrites this one.
  std::string what = action;
  what[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(what[0])));
  set_status("A run is in progress, so " + what + " was not done: do it again when the run ends (Esc cancels the run).");
  jobs_.refused = action;
  return true;
}

void StudioApp::auto_fit() {
  if (refused_during_run("Auto-fit")) return;
  // The detector runs on the worker: a cascade over a whole frame would stall the UI.
  const int f = session_->current;
  JobRequest req = job_request(JobKind::detect);
  req.from = req.to = f;
  // The start of a track fits σ; once other frames have fits under it, it is the person's and
  // kept, so an Auto-fit never moves the other frames' meshes.
  for (const FrameRecord& r : session_->frames()) req.keep_sigma = req.keep_sigma || (r.frame != f && r.b.size() > 0);
  jobs_.start(std::make_unique<BackgroundJob>(std::move(req)), UndoStep{"auto-fit frame " + std::to_string(f), {}});
  set_status("Looking for a face on frame " + std::to_string(f) + "…");
}

void StudioApp::mark_key(bool key) {
  if (refused_during_run("Marking the key frame")) return;
  const int f = session_->current;
  if (!session_->has_fit(f)) return set_status("Frame " + std::to_string(f) + " has no fit to accept.");
  const FrameRecord before = session_->record(f);
  if ((before.status == FrameStatus::key) == key)
    return set_status(key ? "Frame " + std::to_string(f) + " is a key frame already (Shift+K unmarks it)."
                          : "Frame " + std::to_string(f) + " is not a key frame.");
  if (key && !is_plausible_key_pose(pose_of(before.b)))
    return set_status("Frame " + std::to_string(f) + "'s pitch or yaw is beyond ±" + std::to_string(int(kMaxKeyTiltDeg)) +
                      "° (a folded mesh): fix the fit before marking it key.");
  FrameRecord r = before;
  r.status = key ? FrameStatus::key : FrameStatus::adapted;
  session_->replace(f, r);
  push_step(key ? "mark key" : "unmark key", before);
}

void StudioApp::start_propagation(bool forward) {
  if (refused_during_run("Propagating")) return;
  const int f = session_->current, n = session_->frame_count();
  if (!session_->has_fit(f))
    return set_status("Frame " + std::to_string(f) + " has no fit to propagate: auto-fit it or drag the mesh on.");
  using Range = Session::Range;
  const int span = session_->range_frames;
  int to = forward ? n - 1 : 0;  // Range::end
  if (session_->range == Range::frames) to = forward ? std::min(n - 1, f + span) : std::max(0, f - span);
  if (session_->range == Range::next_key) {
    // Up to, not onto, the next key frame in that direction (the person's fit stays).
    const int step = forward ? 1 : -1;
    for (int g = f + step; g >= 0 && g < n; g += step)
      if (session_->record(g).status == FrameStatus::key && session_->has_fit(g)) {
        to = g - step;
        break;
      }
  }
  if (to == f) return set_status("There are no frames to propagate to in that direction.");
  start_run(f, to);
}

void StudioApp::start_run(int from, int to) {
  JobRequest req = job_request(JobKind::propagate);
  req.from = from;
  req.to = to;
  req.start = session_->record(from);
  // The range's earlier fits, to be scored on the run's scale when it ends (run_comparison.h).
  for (int f = std::min(from, to); f <= std::max(from, to); ++f)
    if (f != from && session_->has_fit(f) && session_->record(f).status != FrameStatus::key)
      req.previous.push_back(session_->record(f));
  jobs_.start(std::make_unique<BackgroundJob>(std::move(req)),
              UndoStep{"propagate " + std::to_string(from) + "→" + std::to_string(to), {}});
  set_status("Propagating from frame " + std::to_string(from) + " toward " + std::to_string(to) + " (Esc cancels).");
}

JobRequest StudioApp::job_request(JobKind kind) const {
  JobRequest req;
  req.kind = kind;
  req.media_path = session_->media_path();
  req.model = &session_->model();
  req.settings = session_->settings();
  req.sigma = session_->basis().shape_parameters();
  // Training, propagating and adapting read the key frames; a one-frame detection or check
  // does not, and a long video's copy of them would be wasted on every C or Auto-fit.
  if (kind != JobKind::detect && kind != JobKind::review)
    for (const FrameRecord& r : session_->frames())
      if (r.status == FrameStatus::key && r.b.size() > 0) req.key_frames.push_back(r);
  req.trained = trained_;
  req.stop_on_lost = session_->stop_on_lost;
  return req;
}

void StudioApp::check_frame() {
  if (refused_during_run("Checking this frame")) return;
  const int f = session_->current;
  if (!session_->has_fit(f)) return set_status("Frame " + std::to_string(f) + " has no fit to check.");
  JobRequest req = job_request(JobKind::review);
  req.from = req.to = f;
  req.start = session_->record(f);
  jobs_.start(std::make_unique<BackgroundJob>(std::move(req)));
  set_status("Checking frame " + std::to_string(f) + "'s fit against the landmark detector…");
}

void StudioApp::apply_review(const std::vector<FrameRecord>& results) {
  // The distance belongs to the fit it was measured on: kept only while the frame still has
  // that fit (the person may have edited it while the detector ran). Not an undo step: it
  // changes no fit, and a later check replaces it.
  for (const FrameRecord& r : results) {
    if (!session_->has_fit(r.frame) || session_->record(r.frame).b != r.b) continue;
    session_->mutable_frames()[r.frame].review = r.review;
    session_->mark_unsaved();
    char text[200];
    std::snprintf(text, sizeof text, "Frame %d: the fit is %.3f outer-eye-corner distances from the landmark detector's points%s.",
                  r.frame, r.review, flagged_for_review(r) ? ", flagged for review" : "");
    set_status(text);
  }
}

void StudioApp::next_frame_to_review() {
  const int n = session_->frame_count(), f = session_->current;
  for (int d = 1; d <= n; ++d) {
    const int g = (f + d) % n;
    if (flagged_for_review(session_->record(g))) {
      go_to(g);
      char text[160];
      std::snprintf(text, sizeof text, "Frame %d is flagged for review: the fit is %.3f outer-eye-corner distances from the "
                    "landmark detector's points.", g, session_->record(g).review);
      return set_status(text);
    }
  }
  char text[160];
  std::snprintf(text, sizeof text, "No frame is flagged for review (none has a review distance above %.2f).", kReviewFlag);
  set_status(text);
}

void StudioApp::adapt_frame() {
  if (refused_during_run("Adapting this frame")) return;
  const int f = session_->current, n = session_->frame_count();
  // From the frame's own fit, else from the nearest fitted neighbour's.
  int from = -1;
  for (int d = 0; d < n && from < 0; ++d)
    for (int g : {f - d, f + d})
      if (from < 0 && session_->has_fit(g)) from = g;
  if (from < 0) return set_status("No frame has a fit to adapt from: auto-fit this frame or drag the mesh on.");
  JobRequest req = job_request(JobKind::adapt);
  req.from = from;
  req.to = f;
  req.start = session_->record(from);
  jobs_.start(std::make_unique<BackgroundJob>(std::move(req)), UndoStep{"adapt frame " + std::to_string(f), {}});
  set_status("Adapting frame " + std::to_string(f) + " with " + std::string(to_string(session_->settings().method)) + " from frame " +
             std::to_string(from) + "'s fit…");
}

void StudioApp::train_from_keys() {
  if (refused_during_run("Training")) return;
  int keys = 0;
  for (const auto& r : session_->frames()) keys += r.status == FrameStatus::key && r.b.size() > 0;
  if (keys == 0) return set_status("No accepted frames to train from: mark good fits as key (K) first.");
  JobRequest req = job_request(JobKind::train);
  req.from = req.to = session_->current;
  jobs_.start(std::make_unique<BackgroundJob>(std::move(req)));
  set_status("Training the texture model and AAM on " + std::to_string(keys) + " key frames…");
}

void StudioApp::undo() {
  if (refused_during_run("Undo")) return;
  if (const UndoStep* s = session_->history.undo(session_->mutable_frames())) {
    if (s->sigma_before.size()) session_->set_sigma(s->sigma_before);
    for (const auto& [frame, vertex] : s->pins_added) session_->pins[frame].erase(vertex);
    for (const auto& [frame, vertex] : s->pins_removed) session_->pins[frame].insert(vertex);
    session_->mark_unsaved();
    set_status("Undid " + s->label + ".");
  }
}

void StudioApp::redo() {
  if (refused_during_run("Redo")) return;
  if (const UndoStep* s = session_->history.redo(session_->mutable_frames())) {
    if (s->sigma_after.size()) session_->set_sigma(s->sigma_after);
    for (const auto& [frame, vertex] : s->pins_added) session_->pins[frame].insert(vertex);
    for (const auto& [frame, vertex] : s->pins_removed) session_->pins[frame].erase(vertex);
    session_->mark_unsaved();
    set_status("Redid " + s->label + ".");
  }
}

void StudioApp::autosave() {
  // The UI thread only takes the snapshot; the writer's thread makes the JSON and writes it
  // (project_safekeeping.h: never over a fuller file from a session that began emptier).
  const auto start = std::chrono::steady_clock::now();
  autosave_.last = start;
  autosave_.run_frames_unsaved = 0;
  const std::string to = Session::autosave_path_for(session_->project_path);
  autosave_.writer.submit(to, session_->to_project(to),
                          autosave_.session_began_with);
  autosave_.last_took = std::chrono::steady_clock::now() - start;
}

void StudioApp::poll_autosave() {
  auto o = autosave_.writer.take_outcome();
  if (!o) return;
  if (!o->error.empty()) return set_status("Autosave failed: " + o->error);
  autosave_.written.insert(o->written);  // superseded by the next save (project_tidying.h)
  if (o->written != o->requested)
    set_status("Autosaved " + std::to_string(o->frames) + " frames to " + fs::path(o->written).filename().string() + ": " +
               fs::path(o->requested).filename().string() + " holds more fitted frames and is kept as it was.");
}

void StudioApp::maybe_autosave_during_run() {
  // The session holds exactly the frames poll_job has applied (the worker only ever writes to
  // its own copy and the results queue), so saving it here, on the UI thread between two
  // polls, writes a consistent prefix of the run without stopping or waiting for the worker.
  if (autosave_.run_frames_unsaved < AutosaveState::kRunFrames) return;
  if (std::chrono::steady_clock::now() - autosave_.last < AutosaveState::kRunSpacing * autosave_.last_took) return;
  autosave();
}

void StudioApp::maybe_autosave() {
  // Every minute while there is unsaved work; a crash then loses at most a minute.
  if (!session_->unsaved()) return;
  if (std::chrono::steady_clock::now() - autosave_.last >= std::chrono::duration<double>(options_.autosave_seconds))
    autosave();
}

bool StudioApp::needs_redraw() const {
  return jobs_.job != nullptr || export_.running() || view_.shown_frame != session_->current || !session_->cache().idle() || !autosave_.writer.idle() ||
         files_.prompt.settling();
}

double StudioApp::seconds_until_timer() const {
  if (!session_->unsaved()) return 60.0;
  const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - autosave_.last).count();
  const double left = options_.autosave_seconds - since;
  return std::clamp(left, 0.05, 60.0);
}

void StudioApp::tick() {
  maybe_autosave();
  poll_autosave();
}

int StudioApp::worst_frame() const {
  // By the error relative to being lost, which compares across runs; frames scored without a
  // lost threshold (older projects) rank by their raw error only when no frame has one.
  int best = -1, best_raw = -1;
  double worst = -1, worst_raw = -1;
  for (const auto& r : session_->frames()) {
    if (r.status == FrameStatus::key) continue;
    const double rel = relative_error(r);
    if (std::isfinite(rel) && rel > worst) worst = rel, best = r.frame;
    if (std::isfinite(r.error) && r.error > worst_raw) worst_raw = r.error, best_raw = r.frame;
  }
  return best >= 0 ? best : best_raw;
}

void StudioApp::shutdown() {
  if (jobs_.job) {
    jobs_.job->cancel();
    while (!jobs_.job->finished()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    poll_job();
  }
  if (session_->unsaved() && !files_.discarded) autosave();
  autosave_.writer.wait_idle();
}

}  // namespace candide::gui
