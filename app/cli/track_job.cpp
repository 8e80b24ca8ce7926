#include "cli/track_job.h"

#include <filesystem>
#include <iterator>
#include <optional>

#include "candide/adapt/detected_start.h"
#include "candide/batch/resume_point.h"
#include "candide/geometry/record_vertices.h"
#include "candide/io/frame_table.h"
#include "candide/io/output_guard.h"
#include "candide/export/set_landmarks.h"
#include "candide/io/shape_sidecar.h"
#include "candide/io/wfm_reader.h"
#include "candide/project/project_frames.h"
#include "candide/track/prefetching_frame_source.h"
#include "candide/util/input_error.h"
#include "cli/commands.h"
#include "cli/track_project.h"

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

TrackJobReport skipped_report(const FrameRange& range) {
  TrackJobReport skipped;
  skipped.skipped = true;
  skipped.range = range.end - range.begin;
  return skipped;
}

// What the project adds to the request: its σ (the person's), its key frames (a person's
// fits: the track stops at them and learns from the nearest), a key frame at the start as
// the start, and what a part-saved run of the same range had done. Returns whether the
// start is the project's (its key frame, or the saved run's start).
bool add_project(TrackRequest& q, const TrackProject& project, const ShapeBasis& basis, const TrackSettings& o) {
  const Model& model = basis.model();
  if (!project.existing_sigma().empty()) q.sigma = shape_parameters_of(project.existing_sigma(), model, project.path());
  ShapeBasis person = basis;
  if (q.sigma.size() > 0) person.set_shape_parameters(q.sigma);
  for (const ProjectFrame& pf : project.existing().frames)
    if (pf.status == FrameStatus::key) q.key_frames.push_back(record_from_project_frame(pf, person));
  const ProjectFrame* key = project.key_frame(q.start);
  if (key) {  // a person's fit: the track starts from it
    q.first.choice = StartChoice::given_fit;
    q.first.fit = parameters_to_fit(record_from_project_frame(*key, person).b, person);
    q.first.source = RecordSource::person;
  }
  if (!o.resume) return key;
  const ResumePoint saved = resume_point(project.existing().frames, q.start, q.stop, o.stop_on_lost);
  if (saved.kind == ResumePoint::fresh) return key;
  // The earlier run's frames from its start to its last save: kept, and tracked on from there.
  q.resume.frame = saved.frame;
  q.resume.complete = saved.kind == ResumePoint::complete;
  const int lo = std::min(q.start, saved.frame), hi = std::max(q.start, saved.frame);
  for (const ProjectFrame& pf : project.existing().frames)
    if (pf.frame >= lo && pf.frame <= hi) q.resume.records.push_back(record_from_project_frame(pf, person));
  return true;  // the saved start (track_video takes it from the records)
}

}  // namespace

TrackJobReport run_track_job(const TrackJob& job, const TrackSettings& o, bool show_progress, const CancelToken* cancel) {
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
  if (o.resume && job.project.empty() && !job.csv.empty() && std::filesystem::exists(job.csv)) return skipped_report(range);
  const Model model = read_model_file(model_path);

  TrackRequest q;
  q.model = &model;
  q.source = source.get();
  q.start = o.backward ? range.end - 1 : range.begin;
  q.stop = o.backward ? range.begin : range.end - 1;
  q.tracker = o.tracker.settings();
  ShapeBasis basis(model, q.tracker.free_units);
  if (!o.tracker.model_dir.empty()) q.models = ModelSource::from_folder(o.tracker.model_dir);
  q.checks.review_every = o.review_every;
  q.checks.stop_on_lost = o.stop_on_lost;
  q.checks.skip_unreadable = o.skip_unreadable;
  q.checks.detector = detector_choice_from_string(o.init.detector);
  q.review_flag = o.review_flag;

  std::optional<TrackProject> project;
  bool project_start = false;
  if (!job.project.empty()) {
    project.emplace(job.project, job.media, source->frame_count(), model_path, q.tracker, o.tracker.model_dir);
    project->save_every = o.save_every;
    project_start = add_project(q, *project, basis, o);
  }
  if (!project_start) {  // the options say where the start comes from
    q.first = o.init.request(basis);
    q.first.shape_frames = o.shape_frames;
    q.first.backward = o.backward;
  }
  if (q.resume.complete && (job.csv.empty() || std::filesystem::exists(job.csv))) return skipped_report(range);

  ProgressBar bar(show_progress ? "tracking" : "");
  TrackCallbacks callbacks;
  callbacks.on_start = [&](const FrameRecord& first, const TrackStart& start, const ShapeBasis& b) {
    tell_start(start);
    if (!project) return;
    project->record(first, b);
    project->save();  // at once, so the GUI can open the project while the track runs
  };
  callbacks.on_frame = [&](const FrameRecord& r, const ShapeBasis& b, const PropagationProgress& p) {
    if (show_progress) bar.update(p.done, p.total, p.frames_per_second);
    if (project) project->record(r, b);
  };
  TrackResult result;
  try {
    result = track_video(q, callbacks, cancel);
  } catch (const NoFaceFound& e) {
    throw no_face_at_start(e);
  }
  if (project) project->save();

  basis.set_shape_parameters(result.sigma);
  write_outputs(job, result.frames, range.begin, basis);
  TrackJobReport report;
  report.track = std::move(result.report);
  if (q.resume.complete) report.track.stop_reason += "; its CSV was written from the project";
  report.adapter = report.track.adapter + " (error " + to_string(q.tracker.error) + ")";
  report.range = range.end - range.begin;
  report.project_saves = project ? project->saves() : 0;
  report.resumed_from = q.resume.frame >= 0 && !q.resume.complete ? q.resume.frame : -1;
  return report;
}

}  // namespace candide::cli
