#include "candide/eval/sequence_evaluation.h"

#include <algorithm>
#include <cstdio>

#include "candide/geometry/fit.h"
#include "candide/geometry/record_vertices.h"
#include "candide/texture/gray_image.h"
#include "candide/track/video_track.h"
#include "candide/util/input_error.h"

namespace candide {

namespace {

TrackerSettings tracker_settings(const GroundTruthSequence& s, const EvaluationSettings& e) {
  TrackerSettings t = e.tracker;
  t.free_units = s.truth.au_codes;
  return t;
}

// The AAM's training frames: TrackingModels::train spreads at most this many evenly.
constexpr int kMaxGradientFrames = 40;

}  // namespace

std::string TrainingStatement::text() const {
  std::string t = "The texture model and the AAM gradient were trained on frames 0–" + std::to_string(frame_count - 1) +
                  " (" + std::to_string(frame_count) + " frames) at their true fits: ";
  char buf[200];
  std::snprintf(buf, sizeof buf, "PCA keeping %d mode%s (%.1f %% of the variance, asked for %.0f %%)", texture_modes,
                texture_modes == 1 ? "" : "s", 100 * variance_kept, 100 * variance_fraction);
  t += buf;
  if (texture_modes == 0) t += ", i.e. the mean texture alone (template matching)";
  t += "; the AAM gradient G by central differences on " + std::to_string(gradient_frames.size()) +
       " of them, displacing each parameter by ±1, 2, 4° (rotations), ±1, 2, 4 px (translations), "
       "±1, 2, 4 % (scale) and ±0.05, 0.1, 0.2 (AUs). The person's shape units σ: ";
  if (shape_unit_names.empty()) t += "all 0.";
  for (size_t i = 0; i < shape_unit_names.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s = %.4g%s", shape_unit_names[i].c_str(), shape_unit_values[i],
                  i + 1 == shape_unit_names.size() ? "." : ", ");
    t += buf;
  }
  return t;
}

SequenceEvaluation::SequenceEvaluation(const Model& model, const GroundTruthSequence& sequence, EvaluationSettings settings)
    : sequence_(sequence),
      settings_(std::move(settings)),
      models_(std::make_shared<TrackingModels>(model, tracker_settings(sequence, settings_))) {
  const int n = sequence.frame_count();
  const int k = settings_.train_frames;
  if (k < 1 || k > n)
    throw InputError("--train-frames " + std::to_string(k) + " is not within 1 and the " + std::to_string(n) +
                     " frames of the sequence '" + sequence.dir + "'.");
  source_ = open_frame_source(sequence.frames_dir);
  cv::Mat start_bgr;
  std::vector<cv::Mat> grays;
  std::vector<Eigen::VectorXd> fits;
  for (int f = 0; f < k; ++f) {
    cv::Mat bgr;
    if (!source_->read(f, bgr))
      throw InputError("Frame " + std::to_string(f) + " of '" + source_->path() + "' cannot be decoded.");
    if (f == 0) start_bgr = bgr;
    grays.push_back(to_gray(bgr));
    fits.push_back(sequence.truth.rows[f].b);
  }
  // The start by the start call `candide track` makes, from the mean shape (what a new user
  // starts from); the models trained at the true fits of frames 0 … K−1 under the start's σ,
  // as a user's models would be trained on fits made with it; a placement refined by them.
  EvaluationStart& start = settings_.start;
  // The truth is the sequence's own: a default EvaluationStart asks for it.
  if (start.kind == StartKind::truth) start = make_evaluation_start(StartKind::truth, sequence, model, "");
  TrackStart made;
  try {
    made = make_track_start(start.request, start_bgr, 0, *models_,
                            ModelSource::from_training_set(grays, fits, kMaxGradientFrames), source_.get());
  } catch (const NoFaceFound& e) {
    throw InputError("No face was found in frame 0 of '" + sequence.frames_dir + "' for --start " + to_string(start.kind) +
                     " (" + e.why + ").");
  }
  start_b_ = made.b;
  start.b = made.placed;
  start.refined = made.refined;
  if (start.kind != StartKind::truth) start.sigma = models_->basis.shape_parameters();  // the truth's is the sequence's
  if (start.kind == StartKind::detect || start.kind == StartKind::haar) start.detector = made.source;
  if (!made.shape_frames.empty()) start.shape_frames = static_cast<int>(made.shape_frames.size());

  training_.frame_count = k;
  training_.texture_modes = models_->texture.mode_count();
  training_.variance_fraction = models_->settings.variance_fraction;
  training_.variance_kept = models_->texture.variance_kept();
  const int m = std::min(k, kMaxGradientFrames);
  for (int j = 0; j < m; ++j) training_.gradient_frames.push_back(j * k / m);  // as TrackingModels::train picks them
  for (int i = 0; i < sequence.sigma.size(); ++i)
    if (sequence.sigma[i] != 0) {  // the person's true σ
      training_.shape_unit_names.push_back(model.shape_units[i].name);
      training_.shape_unit_values.push_back(sequence.sigma[i]);
    }
}

MethodRun SequenceEvaluation::run(Method method, const ProgressCallback& progress) {
  const int n = sequence_.frame_count();
  // A user's track with the evaluation's start and models (track/video_track.h); the checks
  // and the recovery are `candide track`'s defaults.
  TrackRequest q;
  q.model = &models_->basis.model();
  q.source = source_.get();
  q.start = 0;
  q.stop = n - 1;
  q.tracker = models_->settings;
  q.tracker.method = method;
  q.first.choice = StartChoice::given_fit;
  q.first.fit = parameters_to_fit(start_b_, models_->basis);
  q.first.source = record_source_of(settings_.start.kind);
  q.first.review = false;
  q.models = ModelSource::from_trained(models_);
  TrackCallbacks callbacks;
  callbacks.on_frame = [&](const FrameRecord&, const ShapeBasis&, const PropagationProgress& p) {
    if (progress) progress({p.frame, n - 1, p.frame, p.frames_per_second});
  };
  TrackResult track = track_video(q, callbacks);
  if (track.frames.back().status == FrameStatus::none)
    throw InputError("Tracking '" + sequence_.frames_dir + "' with " + to_string(method) + " stopped: " +
                     track.report.stop_reason + ".");
  if (progress) progress({n - 1, n - 1, n - 1, 0});

  MethodRun run;
  run.method = method;
  run.frames = std::move(track.frames);
  run.stops = {track.report.stop_reason};
  // The estimates' vertices under the run's σ, as the track projected them.
  for (int f = 0; f < n; ++f)
    run.errors.push_back(frame_errors(sequence_.truth.rows[f], sequence_.truth.vertices[f], run.frames[f],
                                      record_vertices(run.frames[f], models_->basis)));
  run.summary = summarize(run.errors);
  run.relative = relative_errors(sequence_.truth.vertices, run.errors);
  return run;
}

}  // namespace candide
