#include "cli/track_job.h"

#include <cstdio>
#include <filesystem>
#include <iterator>
#include <optional>

#include "adapt/exhaustive_search.h"
#include "adapt/landmark_detector.h"
#include "cli/commands.h"
#include "cli/track_project.h"
#include "io/frame_table.h"
#include "io/pts_file.h"
#include "io/wfm_reader.h"
#include "project/project_frames.h"
#include "texture/gray_image.h"
#include "track/frame_checks.h"
#include "track/propagation.h"
#include "track/recovering_track.h"
#include "track/review_check.h"
#include "track/tracking_setup.h"
#include "util/input_error.h"

namespace candide::cli {

namespace {

// The start frame's fit, refined by the exhaustive search with Eq. 4 when a trained texture
// model exists (a detection or landmark fit is only a placement); a person's fit is kept.
Eigen::VectorXd refine_start(TrackingModels& models, const cv::Mat& gray, const Eigen::VectorXd& b,
                             const std::string& source, bool have_trained_model, long& evaluations) {
  evaluations = 0;
  if (!have_trained_model || source == "person") return b;
  TextureError error(models.basis, models.image, models.texture);
  ExhaustiveSettings s = models.settings.exhaustive;
  s.error = ErrorKind::pca;
  ExhaustiveSearch search(error, s);
  AdaptInput in;
  in.gray = &gray;
  in.start = b;
  AdaptResult r = search.adapt(in);
  evaluations = r.evaluations;
  return r.b;
}

void write_pts_files(const std::string& dir, const std::vector<FrameRecord>& rows) {
  std::filesystem::create_directories(dir);
  for (const auto& row : rows)
    if (row.landmarks.cols() > 0) {
      write_pts(dir + "/" + frame_file_name(row.frame, ".pts"), row.landmarks);
    }
}

}  // namespace

TrackReport run_track_job(const TrackJob& job, const TrackSettings& o, bool show_progress, const CancelToken* cancel) {
  auto source = open_frame_source(job.media);
  FrameRange range = clip(parse_frame_range(o.frames), source->frame_count());
  if (range.end < 0) throw InputError("The length of '" + job.media + "' is unknown; give --frames A:B.");
  const std::string model_path = resolve_model_path(o.tracker.model);
  const Model model = read_model_file(model_path);
  TrackingModels models(model, o.tracker.settings());
  const int start = o.backward ? range.end - 1 : range.begin;
  const int stop = o.backward ? range.begin : range.end - 1;
  cv::Mat bgr;
  if (!source->read(start, bgr)) throw InputError("Frame " + std::to_string(start) + " of '" + job.media + "' cannot be decoded.");
  const cv::Mat gray = to_gray(bgr);

  std::optional<TrackProject> project;
  if (!job.project.empty()) {
    project.emplace(job.project, job.media, source->frame_count(), model_path, models.settings, o.tracker.model_dir);
    project->save_every = o.save_every;
  }

  // A key frame of the project at the start is a person's fit: the track starts from it.
  std::string origin;
  Fit fit;
  if (const ProjectFrame* key = project ? project->key_frame(start) : nullptr) {
    fit = key->fit;
    origin = "person";
    models.basis.set_shape_parameters(shape_parameters_of(project->existing_sigma(), model, project->path()));
  } else {
    fit = o.init.make(models.basis, bgr, origin);
    models.basis.set_shape_parameters(shape_parameters_of(fit, model));
  }
  Eigen::VectorXd b = fit_to_parameters(fit, models.basis);
  const bool trained = !o.tracker.model_dir.empty();
  if (trained) models.load(o.tracker.model_dir);
  long start_evaluations = 0;
  b = refine_start(models, gray, b, origin, trained, start_evaluations);
  // Without trained models the start frame's texture is the template (the paper's
  // starting point for a new sequence), and the AAM gradient is learnt there.
  if (!trained) models.train({gray}, {b});

  TrackingSetup setup(models, gray, b);

  std::vector<FrameRecord> frames(range.end);
  for (int f = range.begin; f < range.end; ++f) frames[f].frame = f;
  if (project) project->seed_key_frames(frames, models.basis);
  FrameRecord& first = frames[start];
  setup.record_start(first);
  first.status = origin == "person" ? FrameStatus::key : FrameStatus::adapted;
  first.source = origin;
  first.evaluations = start_evaluations;
  if (project) {
    project->record(first, models.basis);
    project->save();  // at once, so the GUI can open the project while the track runs
  }

  // The landmark detector gives the review check and the restarts when its model is there;
  // otherwise restarts use the Haar box and only the pose-change bound checks for runaways.
  std::string notice;
  const DetectorChoice detector = resolve_detector(detector_choice_from_string(o.init.detector), &notice);
  const bool landmarks_available = shape_predictor_available();
  FrameCheckSettings check_settings;
  check_settings.review_every = o.review_every;
  check_settings.landmarks = landmarks_available;
  FrameCheckCounts check_counts;
  const FrameCheck check = make_frame_check(check_settings, &check_counts);
  if (landmarks_available && first.b.size() > 0) {
    if (auto d = review_frame(gray, first.landmarks)) first.review = *d;
  }
  Redetector redetector(models, setup.lost, detector);

  RecoverySummary recovery;
  PropagationSummary& summary = recovery.last;
  {
    ProgressBar bar(show_progress ? "tracking" : "");
    PropagationContext ctx = setup.context(*source);
    ctx.check = &check;
    recovery = track_with_recovery(
        ctx, &redetector, o.stop_on_lost, frames, start, stop,
        [&](const PropagationProgress& p) {
          if (show_progress) bar.update(p.done, p.total, p.frames_per_second);
          if (project) project->record(frames[p.frame], models.basis);
        },
        cancel);
  }
  if (project) {
    if (summary.lost_frame >= 0) project->record(frames[summary.lost_frame], models.basis);
    project->save();
  }
  int flagged = 0;
  for (int f = range.begin; f < range.end; ++f) flagged += flagged_for_review(frames[f], o.review_flag);

  if (!job.csv.empty()) {
    FrameTable table;
    table.au_codes = models.basis.unit_codes();
    // Moved, not copied: a long video's records need not be held twice.
    table.rows.assign(std::make_move_iterator(frames.begin() + range.begin), std::make_move_iterator(frames.end()));
    frames = {};
    write_frame_table(job.csv, table);
    if (!job.pts_dir.empty()) write_pts_files(job.pts_dir, table.rows);
  } else if (!job.pts_dir.empty()) {
    write_pts_files(job.pts_dir, {frames.begin() + range.begin, frames.end()});
  }

  TrackReport report;
  report.tracked = recovery.adapted + 1;
  report.range = range.end - range.begin;
  report.adapter = setup.adapter->name() + std::string(" (error ") + to_string(models.settings.error) + ")";
  report.stop_reason = summary.stop_reason;
  report.mean_ms = recovery.mean_ms;
  report.mean_evaluations = recovery.mean_evaluations;
  report.lost = recovery.lost;
  report.redetected = recovery.redetected;
  report.flagged = flagged;
  report.reviewed = check_counts.reviewed;
  report.review_ms = check_counts.reviewed ? check_counts.review_ms / check_counts.reviewed : 0;
  report.detector_notice = notice;
  report.project_saves = project ? project->saves() : 0;
  report.cancelled = summary.cancelled;
  return report;
}

}  // namespace candide::cli
