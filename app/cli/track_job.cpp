#include "cli/track_job.h"

#include <cstdio>
#include <filesystem>
#include <iterator>
#include <optional>

#include "candide/adapt/detected_start.h"
#include "candide/adapt/landmark_detector.h"
#include "cli/commands.h"
#include "cli/track_project.h"
#include "candide/batch/resume_point.h"
#include "candide/geometry/record_vertices.h"
#include "candide/io/frame_table.h"
#include "candide/io/output_guard.h"
#include "candide/export/set_landmarks.h"
#include "candide/io/shape_sidecar.h"
#include "candide/track/prefetching_frame_source.h"
#include "candide/project/project_frames.h"
#include "candide/io/wfm_reader.h"
#include "candide/project/project_frames.h"
#include "candide/texture/gray_image.h"
#include "candide/track/checked_track.h"
#include "candide/track/frame_checks.h"
#include "candide/track/propagation.h"
#include "candide/track/recovering_track.h"
#include "candide/track/refined_start.h"
#include "candide/track/review_check.h"
#include "candide/track/tracking_setup.h"
#include "candide/track/video_shape_start.h"
#include "candide/util/input_error.h"

namespace candide::cli {

namespace {

// The 113 vertices of each fitted frame, by the export's one landmark writer (export/set_landmarks.h).
void write_pts_files(const std::string& dir, const std::vector<FrameRecord>& rows, const ShapeBasis& basis) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("Cannot create the folder '" + dir + "' (--pts-dir): " + ec.message() + ".");
  const PointSet vertices = make_point_set(basis.model(), PointSetKind::all);
  for (const auto& row : rows)
    if (row.b.size() > 0)
      write_set_landmarks(dir + "/" + frame_file_name(row.frame, ".pts"), vertices, record_vertices(row, basis), LandmarkFormat::pts);
}

// Puts the saved frames [first, last] (either order) of an earlier run into `frames`, as
// records over `basis`: the part of a resumed track that is not tracked again.
void seed_saved_frames(std::vector<FrameRecord>& frames, const std::vector<ProjectFrame>& saved, int first, int last,
                       const ShapeBasis& basis) {
  const int lo = std::min(first, last), hi = std::max(first, last);
  for (const ProjectFrame& pf : saved) {
    if (pf.frame < lo || pf.frame > hi || pf.frame >= static_cast<int>(frames.size())) continue;
    frames[pf.frame] = record_from_project_frame(pf, basis);  // the vertices derived from the fit
  }
}

void write_outputs(const TrackJob& job, std::vector<FrameRecord>& frames, int begin, const ShapeBasis& basis) {
  if (!job.csv.empty()) {
    FrameTable table;
    table.au_codes = basis.unit_codes();
    // Moved, not copied: a long video's records need not be held twice.
    table.rows.assign(std::make_move_iterator(frames.begin() + begin), std::make_move_iterator(frames.end()));
    frames = {};
    write_frame_table_with_shape(job.csv, table, basis);
    if (!job.pts_dir.empty()) write_pts_files(job.pts_dir, table.rows, basis);
  } else if (!job.pts_dir.empty()) {
    write_pts_files(job.pts_dir, {frames.begin() + begin, frames.end()}, basis);
  }
}

TrackReport report_of(const PropagationSummary& summary, const TrackingSetup& setup, const TrackingModels& models,
                      const FrameRange& range, int project_saves) {
  TrackReport report;
  report.tracked = summary.adapted + 1;
  report.range = range.end - range.begin;
  report.adapter = setup.adapter->name() + std::string(" (error ") + to_string(models.settings.error) + ")";
  report.stop_reason = summary.stop_reason;
  report.mean_ms = summary.mean_ms;
  report.mean_evaluations = summary.mean_evaluations;
  report.project_saves = project_saves;
  report.cancelled = summary.cancelled;
  return report;
}

// The track itself, fresh or resumed alike: the engine's checked track (the one the GUI's
// propagation runs too: track/checked_track.h), every fitted frame recorded in the project as
// it comes.
void run_checked_track(const TrackSettings& o, TrackingModels& models, TrackingSetup& setup, FrameSource& source,
                       std::vector<FrameRecord>& frames, int from, int stop, std::optional<TrackProject>& project,
                       bool show_progress, const CancelToken* cancel, CheckedTrack& out) {
  CheckedTrackSettings settings;
  settings.review_every = o.review_every;
  settings.stop_on_lost = o.stop_on_lost;
  settings.skip_unreadable = o.skip_unreadable;
  settings.detector = detector_choice_from_string(o.init.detector);
  ProgressBar bar(show_progress ? "tracking" : "");
  out = candide::run_checked_track(
      settings, models, setup, source, frames, from, stop,
      [&](const PropagationProgress& p) {
        if (show_progress) bar.update(p.done, p.total, p.frames_per_second);
        if (project) project->record(frames[p.frame], models.basis);
      },
      cancel);
  if (project) project->save();
}

}  // namespace

TrackReport run_track_job(const TrackJob& job, const TrackSettings& o, bool show_progress, const CancelToken* cancel) {
  std::unique_ptr<FrameSource> source = open_frame_source(job.media);
  // Forward, the next frames are decoded on their own thread while the tracker works
  // (backward, propagate() already decodes blocks ahead and hands them out in reverse).
  if (!o.backward) source = std::make_unique<PrefetchingFrameSource>(std::move(source));
  FrameRange range = clip(parse_frame_range(o.frames), source->frame_count());
  if (range.end < 0) throw InputError("The length of '" + job.media + "' is unknown; give --frames A:B.");
  const std::string model_path = resolve_model_path(o.tracker.model);
  const std::vector<std::string> inputs = {job.media, o.init.fit_json, o.init.landmarks, model_path};
  check_outputs({{job.csv, "-o"}, {job.project, "--project"}}, inputs);
  if (!job.pts_dir.empty()) check_output(job.pts_dir, inputs, "--pts-dir", OutputKind::folder);
  // Resuming without a project: the CSV, written once at the end (atomically), says done.
  if (o.resume && job.project.empty() && !job.csv.empty() && std::filesystem::exists(job.csv)) {
    TrackReport skipped;
    skipped.skipped = true;
    skipped.range = range.end - range.begin;
    return skipped;
  }
  const Model model = read_model_file(model_path);
  TrackingModels models(model, o.tracker.settings());
  const int start = o.backward ? range.end - 1 : range.begin;
  const int stop = o.backward ? range.begin : range.end - 1;
  cv::Mat bgr;
  if (!source->read(start, bgr)) throw InputError(frame_read_failure(*source, start));  // no fit to go on from
  const cv::Mat gray = to_gray(bgr);

  std::optional<TrackProject> project;
  if (!job.project.empty()) {
    project.emplace(job.project, job.media, source->frame_count(), model_path, models.settings, o.tracker.model_dir);
    project->save_every = o.save_every;
  }
  ResumePoint saved;
  if (o.resume && project) saved = resume_point(project->existing().frames, start, stop);
  if (saved.kind == ResumePoint::complete && (job.csv.empty() || std::filesystem::exists(job.csv))) {
    TrackReport skipped;
    skipped.skipped = true;
    skipped.range = range.end - range.begin;
    return skipped;
  }
  if (saved.kind != ResumePoint::fresh) {
    // The earlier run's start fit, σ and template, as it had them (its start frame's fit was
    // already refined when saved); then its saved frames, and on from the last one.
    models.basis.set_shape_parameters(shape_parameters_of(project->existing_sigma(), model, project->path()));
    Eigen::VectorXd b;
    for (const ProjectFrame& pf : project->existing().frames)
      if (pf.frame == start) b = fit_to_parameters(pf.fit, models.basis);
    const bool trained = !o.tracker.model_dir.empty();
    if (trained) models.load(o.tracker.model_dir);
    else models.train({gray}, {b});
    TrackingSetup setup(models, gray, b);
    std::vector<FrameRecord> frames(range.end);
    for (int f = range.begin; f < range.end; ++f) frames[f].frame = f;
    project->seed_key_frames(frames, models.basis);
    seed_saved_frames(frames, project->existing().frames, start, saved.frame, models.basis);
    PropagationSummary summary;
    summary.stop_reason = "the saved track was complete; its CSV was written from the project";
    CheckedTrack track;
    if (saved.kind == ResumePoint::resume && saved.frame != stop) {
      run_checked_track(o, models, setup, *source, frames, saved.frame, stop, project, show_progress, cancel, track);
      summary = track.recovery.last;
      summary.adapted = track.recovery.adapted;
    }
    write_outputs(job, frames, range.begin, models.basis);
    TrackReport report = report_of(summary, setup, models, range, project->saves());
    report.tracked = summary.adapted + std::abs(saved.frame - start) + 1;  // the saved frames count
    report.resumed_from = saved.kind == ResumePoint::resume ? saved.frame : -1;
    report.lost = track.recovery.lost;
    report.unreadable = track.recovery.skipped;
    report.redetected = track.recovery.redetected;
    report.reviewed = track.counts.reviewed;
    report.review_ms = track.counts.reviewed ? track.counts.review_ms / track.counts.reviewed : 0;
    return report;
  }

  // A key frame of the project at the start is a person's fit: the track starts from it.
  RecordSource origin = RecordSource::none;
  Fit fit;
  if (const ProjectFrame* key = project ? project->key_frame(start) : nullptr) {
    fit = key->fit;
    origin = RecordSource::person;
    models.basis.set_shape_parameters(shape_parameters_of(project->existing_sigma(), model, project->path()));
  } else {
    // A project's σ is the person's: a landmark start refits it from there (--shape fit) or
    // keeps it (--shape fixed). A detection measures σ afresh from the frame, from the mean
    // shape, so that a re-run onto a saved project fits frame 0 exactly as a fresh run does.
    const bool detection = o.init.fit_json.empty() && o.init.landmarks.empty();
    if (project && !project->existing_sigma().empty() && !detection)
      models.basis.set_shape_parameters(shape_parameters_of(project->existing_sigma(), model, project->path()));
    Eigen::Matrix2Xd detected;  // the start frame's 68 points, when the landmark detector made the fit
    fit = o.init.make(models.basis, bgr, origin, &detected);
    // σ from the landmarks of the first frames, not the start frame alone, when asked.
    if (auto shape = video_shape_start(models.basis, *source, start, detected, o.shape_frames, o.backward)) {
      models.basis.set_shape_parameters(shape->sigma);
      fit = parameters_to_fit(shape->start_b, models.basis);
    }
    models.basis.set_shape_parameters(shape_parameters_of(fit, model));
  }
  Eigen::VectorXd b = fit_to_parameters(fit, models.basis);
  const bool trained = !o.tracker.model_dir.empty();
  if (trained) models.load(o.tracker.model_dir);
  // With a trained texture model a detection or landmark fit, only a placement, is refined
  // (track/refined_start.h); a person's fit is kept.
  long start_evaluations = 0;
  if (trained && origin != RecordSource::person) {
    const AdaptResult refined = refine_start(models, gray, b);
    b = refined.b;
    start_evaluations = refined.evaluations;
  }

  std::vector<FrameRecord> frames(range.end);
  for (int f = range.begin; f < range.end; ++f) frames[f].frame = f;
  if (project) project->seed_key_frames(frames, models.basis);
  // Without trained models the accepted frames' textures are the template (the paper's
  // starting point for a new sequence: the start frame, and the person's key frames nearest
  // it), and the AAM gradient is learnt there; the lost rule learns from the same frames,
  // exactly as the GUI's propagation does.
  std::vector<FrameRecord> keys;
  for (const FrameRecord& r : frames)
    if (r.status == FrameStatus::key && r.b.size() > 0) keys.push_back(r);
  const AcceptedFrames accepted = gather_accepted_frames(*source, start, gray, b, keys);
  train_if_untrained(models, accepted);
  TrackingSetup setup(models, accepted);
  FrameRecord& first = frames[start];
  setup.record_start(first);
  first.status = origin == RecordSource::person ? FrameStatus::key : FrameStatus::adapted;
  first.source = origin;
  first.evaluations = start_evaluations;
  // The start frame's review distance before it is saved, so a resumed run's CSV has it too.
  if (shape_predictor_available() && first.b.size() > 0) {
    if (auto d = review_frame(gray, record_vertices(first, models.basis))) first.review = *d;
  }
  if (project) {
    project->record(first, models.basis);
    project->save();  // at once, so the GUI can open the project while the track runs
  }

  std::string notice;
  resolve_detector(detector_choice_from_string(o.init.detector), &notice);
  CheckedTrack track;
  run_checked_track(o, models, setup, *source, frames, start, stop, project, show_progress, cancel, track);
  const RecoverySummary& recovery = track.recovery;
  const PropagationSummary& summary = recovery.last;
  const FrameCheckCounts& check_counts = track.counts;
  int flagged = 0;
  for (int f = range.begin; f < range.end; ++f) flagged += flagged_for_review(frames[f], o.review_flag);

  write_outputs(job, frames, range.begin, models.basis);
  TrackReport report = report_of(summary, setup, models, range, project ? project->saves() : 0);
  report.tracked = recovery.adapted + 1;
  report.mean_ms = recovery.mean_ms;
  report.mean_evaluations = recovery.mean_evaluations;
  report.lost = recovery.lost;
  report.unreadable = recovery.skipped;
  report.redetected = recovery.redetected;
  report.flagged = flagged;
  report.reviewed = check_counts.reviewed;
  report.review_ms = check_counts.reviewed ? check_counts.review_ms / check_counts.reviewed : 0;
  report.detector_notice = notice;
  return report;
}

}  // namespace candide::cli
