// The accuracy test of the paper's Figure 6 experiment: a short synthetic sequence with known
// parameters (60 frames of the smooth motion profile, rendered by the synth engine from a real
// photo, the franck still, at its detected fit), tracked by each adapter exactly as `candide eval`
// does, with bounds on the mean absolute errors. The bounds are shown to discriminate: a frozen
// pose (frame 0's fit kept for every frame) and an exhaustive search that cannot move (no
// exploration step allowed) both exceed them on the same sequence.
#include <gtest/gtest.h>

#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "candide/adapt/face_detector.h"
#include "candide/eval/ground_truth_sequence.h"
#include "candide/eval/sequence_evaluation.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/synth/synthetic_sequence.h"
#include "test_support.h"

using namespace candide;

namespace {

constexpr int kFrames = 60;

// Made once for all the tests here: rendering and tracking are the expensive part.
struct AccuracySequence {
  std::string dir;
  GroundTruthSequence sequence;
  AccuracySequence() {
    const Model& model = test::real_model();
    dir = test::temp_dir("eval_accuracy");
    cv::Mat photo = cv::imread(std::string(CANDIDE_ASSETS_DIR) + "/media/franck_02045.jpg", cv::IMREAD_COLOR);
    if (photo.empty()) throw std::runtime_error("the franck still is missing: run `bash .ci/setup test`");
    // Half size (360×288, the sample video's): the face is still ~130 px wide.
    cv::resize(photo, photo, {}, 0.5, 0.5, cv::INTER_AREA);
    auto face = detect_face(photo);
    if (!face) throw std::runtime_error("no face detected in the franck still");
    const Fit fit = initial_fit_from_detection(model, *face);
    ShapeBasis basis(model, default_animation_units());
    basis.set_shape_parameters(shape_parameters_of(fit, model));
    const Eigen::VectorXd start = fit_to_parameters(fit, basis);
    CpuFaceRenderer renderer(model, photo, project_parameters(start, basis));
    SynthSettings s;
    s.frames = kFrames;
    s.seed = 3;
    s.motion = MotionKind::smooth;
    write_synthetic_sequence(dir, s, basis, start, blurred_background(photo), renderer, nlohmann::json::object());
    sequence = read_ground_truth_sequence(dir, model);
  }
};

const AccuracySequence& accuracy_sequence() {
  static const AccuracySequence s;
  return s;
}

// Trained on the first 20 frames, as `candide eval` does by default.
MethodSummary evaluate(Method method, const TrackerSettings& tracker = {}) {
  EvaluationSettings settings;
  settings.methods = {method};
  settings.tracker = tracker;
  SequenceEvaluation evaluation(test::real_model(), accuracy_sequence().sequence, settings);
  const MethodSummary m = evaluation.run(method).summary;
  // The measured figures, in the test log: what a change to an adapter moved.
  std::printf("%s: mean |error| rx %.3f ry %.3f rz %.3f deg, tx %.3f ty %.3f px, AUs", to_string(method), m.parameters[0].mean,
              m.parameters[1].mean, m.parameters[2].mean, m.parameters[3].mean, m.parameters[4].mean);
  for (size_t j = 6; j < m.parameters.size(); ++j) std::printf(" %.3f", m.parameters[j].mean);
  std::printf(", vertices %.3f px, %zu lost\n", m.vertex_px.mean, m.lost_frames.size());
  return m;
}

// The bounds, per rotation (mean absolute error over frames 1-59). The project's targets on the
// 250-frame smooth profile (tests/bench/RESULTS.md, "The paper's Figure 6 experiment") are 1° for the
// exhaustive search and 1.5° for the decoupled one, and 0.05 per AU for the exhaustive search; each
// adapter is held to them here (measured on this sequence: exhaustive 0.39 / 0.51 / 0.28°, AUs up
// to 0.022, with its coarse-to-fine default; the paper's variant alone measured 1.33 / 1.14 /
// 0.81°, AUs up to 0.11; decoupled 0.35 / 0.43 / 0.23°; AAM 0.26 / 0.24 / 0.22°). A search that
// does not move fails them by far (15° here, see below).
constexpr double kExhaustiveRotationDeg = 1.0;
constexpr double kExhaustiveAu = 0.05;
constexpr double kDecoupledRotationDeg = 1.5;
constexpr double kAamRotationDeg = 1.0;
constexpr double kVertexPx = 1.5;

}  // namespace

TEST(EvalAccuracy, TheSequenceMovesEnoughForTheBoundsToMean) {
  // A frozen pose: frame 0's true fit kept for every frame.
  const GroundTruthSequence& s = accuracy_sequence().sequence;
  std::vector<FrameErrors> errors;
  for (size_t f = 0; f < s.truth.rows.size(); ++f) {
    const FrameRecord& truth = s.truth.rows[f];
    FrameRecord frozen = s.truth.rows[0];
    frozen.frame = truth.frame;
    frozen.status = truth.frame == 0 ? FrameStatus::key : FrameStatus::propagated;
    errors.push_back(frame_errors(truth, s.truth.vertices[f], frozen, s.truth.vertices[0]));
  }
  const MethodSummary m = summarize(errors);
  std::printf("frozen: mean |error| rx %.3f ry %.3f rz %.3f deg, vertices %.3f px\n", m.parameters[0].mean,
              m.parameters[1].mean, m.parameters[2].mean, m.vertex_px.mean);
  for (int i = 0; i < 3; ++i) EXPECT_GT(m.parameters[i].mean, 4 * kExhaustiveRotationDeg) << "rotation " << i;
  EXPECT_GT(m.vertex_px.mean, 3 * kVertexPx);
}

TEST(EvalAccuracy, ExhaustiveSearchMeetsItsBounds) {
  const MethodSummary m = evaluate(Method::exhaustive);
  EXPECT_EQ(m.frames, kFrames - 1);
  EXPECT_TRUE(m.lost_frames.empty()) << m.lost_frames.size() << " lost frames";
  for (int i = 0; i < 3; ++i) EXPECT_LT(m.parameters[i].mean, kExhaustiveRotationDeg) << "rotation " << i;
  EXPECT_LT(m.parameters[3].mean, 1.0);  // tx, px
  EXPECT_LT(m.parameters[4].mean, 1.0);  // ty, px
  for (size_t j = 6; j < m.parameters.size(); ++j) EXPECT_LT(m.parameters[j].mean, kExhaustiveAu) << "AU " << j - 6;
  EXPECT_LT(m.vertex_px.mean, kVertexPx);
  EXPECT_GT(m.evaluations_per_frame, 100);
}

TEST(EvalAccuracy, DecoupledAdapterMeetsItsBounds) {
  const MethodSummary m = evaluate(Method::decoupled);
  EXPECT_TRUE(m.lost_frames.empty()) << m.lost_frames.size() << " lost frames";
  for (int i = 0; i < 3; ++i) EXPECT_LT(m.parameters[i].mean, kDecoupledRotationDeg) << "rotation " << i;
  for (size_t j = 6; j < m.parameters.size(); ++j) EXPECT_LT(m.parameters[j].mean, 0.05) << "AU " << j - 6;
  EXPECT_LT(m.vertex_px.mean, kVertexPx);
}

TEST(EvalAccuracy, AamSearchMeetsItsBounds) {
  const MethodSummary m = evaluate(Method::aam);
  EXPECT_TRUE(m.lost_frames.empty()) << m.lost_frames.size() << " lost frames";
  for (int i = 0; i < 3; ++i) EXPECT_LT(m.parameters[i].mean, kAamRotationDeg) << "rotation " << i;
  EXPECT_LT(m.vertex_px.mean, kVertexPx);
}

TEST(EvalAccuracy, AnExhaustiveSearchThatCannotMoveFailsTheBounds) {
  TrackerSettings broken;
  broken.exhaustive.max_steps = 0;  // no exploration step: every frame keeps its start
  const MethodSummary m = evaluate(Method::exhaustive, broken);
  for (int i = 0; i < 3; ++i) EXPECT_GT(m.parameters[i].mean, kExhaustiveRotationDeg) << "rotation " << i;
  EXPECT_GT(m.vertex_px.mean, kVertexPx);
}
