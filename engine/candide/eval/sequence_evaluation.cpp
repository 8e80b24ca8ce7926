#include "candide/eval/sequence_evaluation.h"

#include <algorithm>
#include <cstdio>

#include "candide/geometry/fit.h"
#include "candide/geometry/record_vertices.h"
#include "candide/texture/gray_image.h"
#include "candide/track/refined_start.h"
#include "candide/track/tracking_setup.h"
#include "candide/util/input_error.h"

namespace candide {

namespace {

TrackerSettings tracker_settings(const GroundTruthSequence& s, const EvaluationSettings& e) {
  TrackerSettings t = e.tracker;
  t.free_units = s.truth.au_codes;
  return t;
}

cv::Mat read_gray(FrameSource& source, int f) {
  cv::Mat bgr;
  if (!source.read(f, bgr)) throw InputError("Frame " + std::to_string(f) + " of '" + source.path() + "' cannot be decoded.");
  return to_gray(bgr);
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
    : sequence_(sequence), settings_(std::move(settings)), models_(model, tracker_settings(sequence, settings_)) {
  const int n = sequence.frame_count();
  const int k = settings_.train_frames;
  if (k < 1 || k > n)
    throw InputError("--train-frames " + std::to_string(k) + " is not within 1 and the " + std::to_string(n) +
                     " frames of the sequence '" + sequence.dir + "'.");
  // The track runs under the start's σ (a landmark start fits its own; detection has none);
  // the models are trained at the true fits of frames 0 … K−1 under that σ, as a user's
  // models would be trained on fits made with it.
  const EvaluationStart& start = settings_.start;
  models_.basis.set_shape_parameters(start.sigma.size() ? start.sigma : sequence.sigma);
  source_ = open_frame_source(sequence.frames_dir);

  std::vector<cv::Mat> grays;
  std::vector<Eigen::VectorXd> fits;
  for (int f = 0; f < k; ++f) {
    grays.push_back(read_gray(*source_, f));
    fits.push_back(sequence.truth.rows[f].b);
  }
  start_gray_ = grays.front();
  models_.train(grays, fits, kMaxGradientFrames);
  start_b_ = start.b.size() ? start.b : sequence.truth.rows[0].b;
  // As `candide track --detect --model-dir` refines a detection: the same function.
  if (start.refine) start_b_ = refine_start(models_, start_gray_, start_b_).b;

  training_.frame_count = k;
  training_.texture_modes = models_.texture.mode_count();
  training_.variance_fraction = models_.settings.variance_fraction;
  training_.variance_kept = models_.texture.variance_kept();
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
  models_.settings.method = method;
  // Set up as `candide track` does, from the true start fit.
  TrackingSetup setup(models_, start_gray_, start_b_);

  MethodRun run;
  run.method = method;
  run.frames.resize(n);
  for (int f = 0; f < n; ++f) run.frames[f].frame = f;
  FrameRecord& first = run.frames[0];
  setup.record_start(first);
  first.status = FrameStatus::key;
  first.source = record_source_of(settings_.start.kind);

  PropagationContext ctx = setup.context(*source_);
  int from = 0;
  while (from < n - 1) {
    const PropagationSummary s = propagate(ctx, run.frames, from, n - 1, [&](const PropagationProgress& p) {
      if (progress) progress({p.frame, n - 1, p.frame, p.frames_per_second});
    });
    run.stops.push_back(s.stop_reason);
    if (s.lost_frame < 0 && s.last_frame < n - 1)
      throw InputError("Tracking '" + sequence_.frames_dir + "' with " + to_string(method) + " stopped: " + s.stop_reason + ".");
    // A fit that is not a number cannot be measured or tracked from: the lost frame keeps
    // its predecessor's fit instead (still marked lost), so no NaN reaches the report.
    FrameRecord& last = run.frames[s.last_frame];
    if (!last.b.allFinite()) last.b = run.frames[s.last_frame - 1].b;
    from = s.last_frame;
  }
  if (progress) progress({n - 1, n - 1, n - 1, 0});
  // The estimates' vertices under the run's σ, as the track projected them.
  for (int f = 0; f < n; ++f)
    run.errors.push_back(frame_errors(sequence_.truth.rows[f], sequence_.truth.vertices[f], run.frames[f],
                                      record_vertices(run.frames[f], models_.basis)));
  run.summary = summarize(run.errors);
  run.relative = relative_errors(sequence_.truth.vertices, run.errors);
  return run;
}

}  // namespace candide
