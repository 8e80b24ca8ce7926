// The error budget of the landmark start (`candide eval --start detect`) on synthetic
// sequences: where frame 0's error comes from, stage by stage, so that the largest term can
// be fixed at its root rather than hidden by tuning the last stage.
//
//   build/tests/candide_start_budget SEQ_DIR…
//   BUDGET_OVERLAY=DIR …   also writes DIR/NAME_frame0.png: the truth's 68 points green, dlib's red
//   BUDGET_POINTS=1 …      also prints each point's miss (dlib − truth) in d
//
// For each sequence (made by `candide synth`), on frame 0:
//   dlib points      dlib's 68 points against the truth's 68 mapped points (the true vertices
//                    through model/ibug68_mapping), mean distance per group of points;
//   photo points     dlib's 68 points on the photo the sequence was textured from (frame 0 has
//                    the photo's pose): how far what frame 0 shows is from what the photo shows;
//   the fits         the start's fit (adapt/ibug68_start.h) to the truth's mapped points
//                    (a perfect detector: the mapping, the weights and σ's observability alone),
//                    to dlib's points with the mean shape, with the true σ (and with every
//                    point weighted 1 instead of the start's weights), and with σ fitted
//                    (the start before refinement), then the exhaustive refinement as eval runs it.
// Each fit: mean vertex error over the 113 vertices in d (the eye-centre distance of the true
// frame 0, eval/face_relative_errors.h), the rotation errors, and σ's mean error.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "candide/adapt/ibug68_start.h"
#include "candide/adapt/landmark_detector.h"
#include "candide/eval/evaluation_start.h"
#include "candide/eval/face_relative_errors.h"
#include "candide/eval/ground_truth_sequence.h"
#include "candide/eval/sequence_evaluation.h"
#include "candide/model/ibug68_mapping.h"
#include "candide/geometry/fit.h"
#include "candide/io/wfm_reader.h"
#include "candide/track/frame_source.h"
#include "candide/util/input_error.h"

namespace {

using namespace candide;

struct Group {
  const char* name;
  int first, last;
};
constexpr Group kGroups[] = {{"jaw", 0, 16},   {"brows", 17, 26}, {"nose", 27, 35},
                             {"eyes", 36, 47}, {"lips", 48, 67},  {"all 68", 0, 67}};

double mean_distance(const Eigen::Matrix2Xd& a, const Eigen::Matrix2Xd& b, int first, int last) {
  double s = 0;
  for (int k = first; k <= last; ++k) s += (a.col(k) - b.col(k)).norm();
  return s / (last - first + 1);
}

struct Stage {
  std::string name;
  double vertex_d = 0;     // mean vertex error / d
  double drx = 0, dry = 0, drz = 0;
  double sigma_error = NAN;  // mean |σ − σ_true| over the 12 image-plane units, when σ was fitted
};

// The 12 units that move points in the image plane of a frontal view ("Cheeks z" and
// "Nose z-extension" move depth only, and no frontal start can see them).
double image_plane_sigma_error(const Model& model, const Eigen::VectorXd& sigma, const Eigen::VectorXd& truth) {
  double s = 0;
  int n = 0;
  for (int j = 0; j < sigma.size(); ++j) {
    const std::string& name = model.shape_units[j].name;
    if (name == "Cheeks z" || name == "Nose z-extension") continue;
    s += std::abs(sigma[j] - truth[j]);
    ++n;
  }
  return s / n;
}

Stage measure(const std::string& name, const Eigen::VectorXd& b, const Eigen::VectorXd& sigma,
              const GroundTruthSequence& seq, const Model& model) {
  ShapeBasis basis(model, seq.truth.au_codes);
  basis.set_shape_parameters(sigma);
  const Eigen::Matrix2Xd v = project_parameters(b, basis);
  const Eigen::Matrix2Xd& t = seq.truth.vertices[0];
  Stage s;
  s.name = name;
  s.vertex_d = (v - t).colwise().norm().mean() / eye_centre_distance(t);
  const Eigen::VectorXd& tb = seq.truth.rows[0].b;
  s.drx = std::abs(b[0] - tb[0]);
  s.dry = std::abs(b[1] - tb[1]);
  s.drz = std::abs(b[2] - tb[2]);
  return s;
}

Stage fitted(const std::string& name, const ShapeBasis& basis, const Eigen::Matrix2Xd& points, bool solve_shape,
             const GroundTruthSequence& seq, const Model& model) {
  const LandmarkFitResult r = fit_ibug68(basis, points, solve_shape);
  const Eigen::VectorXd sigma = solve_shape ? r.sigma : basis.shape_parameters();
  Stage s = measure(name, r.b, sigma, seq, model);
  if (solve_shape) s.sigma_error = image_plane_sigma_error(model, sigma, seq.sigma);
  return s;
}

void run(const std::string& dir, const Model& model) {
  const GroundTruthSequence seq = read_ground_truth_sequence(dir, model);
  const std::string face = std::filesystem::path(dir).filename().string();
  auto source = open_frame_source(seq.frames_dir);
  cv::Mat frame0;
  if (!source->read(0, frame0)) throw InputError("Frame 0 of '" + seq.frames_dir + "' cannot be decoded.");
  const Eigen::Matrix2Xd truth68 = ibug68_from_vertices(seq.truth.vertices[0]);
  const double d = eye_centre_distance(seq.truth.vertices[0]);
  std::string why;
  const auto found = shared_landmark_detector().detect(frame0, &why);
  if (!found) throw InputError("No face in frame 0 of '" + dir + "': " + why + ".");
  const Eigen::Matrix2Xd& dlib = found->points;

  // What the photo shows at the same pose (frame 0 is rendered at the photo's fit).
  std::optional<Eigen::Matrix2Xd> photo68;
  if (seq.settings.contains("image")) {
    const cv::Mat photo = cv::imread(seq.settings["image"].get<std::string>(), cv::IMREAD_COLOR);
    if (!photo.empty())
      if (auto p = shared_landmark_detector().detect(photo)) photo68 = p->points;
  }

  std::printf("\n### %s (d = %.1f px)\n\n| points compared | jaw | brows | nose | eyes | lips | all 68 |\n"
              "| --- | --- | --- | --- | --- | --- | --- |\n", face.c_str(), d);
  auto row = [&](const char* what, const Eigen::Matrix2Xd& a, const Eigen::Matrix2Xd& b) {
    std::printf("| %s |", what);
    for (const Group& g : kGroups) std::printf(" %.4f |", mean_distance(a, b, g.first, g.last) / d);
    std::printf("\n");
  };
  row("dlib on frame 0 − truth's mapped points", dlib, truth68);
  if (photo68) {
    row("dlib on frame 0 − dlib on the photo", dlib, *photo68);
    row("dlib on the photo − truth's mapped points", *photo68, truth68);
  }

  const ShapeBasis mean_shape(model, seq.truth.au_codes);
  ShapeBasis true_shape = mean_shape;
  true_shape.set_shape_parameters(seq.sigma);
  // How far the model can follow dlib's points at all: the residual of the start's fit (σ
  // fitted) on the photo and on frame 0, and with the true σ on frame 0.
  auto residual = [&](const ShapeBasis& basis, const Eigen::Matrix2Xd& points, bool solve_shape) {
    const LandmarkFitResult r = fit_ibug68(basis, points, solve_shape);
    ShapeBasis b = basis;
    if (solve_shape) b.set_shape_parameters(r.sigma);
    return Eigen::Matrix2Xd(points - ibug68_from_vertices(project_parameters(r.b, b)));
  };
  const Eigen::Matrix2Xd zero = Eigen::Matrix2Xd::Zero(2, kIbug68Count);
  if (photo68) row("residual of the fit to dlib on the photo, σ fitted", residual(mean_shape, *photo68, true), zero);
  row("residual of the fit to dlib on frame 0, σ fitted", residual(mean_shape, dlib, true), zero);
  row("residual of the fit to dlib on frame 0, true σ", residual(true_shape, dlib, false), zero);
  if (const char* overlay = std::getenv("BUDGET_OVERLAY")) {  // frame 0: truth's points green, dlib's red
    cv::Mat out = frame0.clone();
    for (int k = 0; k < kIbug68Count; ++k) {
      cv::circle(out, cv::Point2d(truth68(0, k), truth68(1, k)), 2, cv::Scalar(0, 255, 0), -1);
      cv::circle(out, cv::Point2d(dlib(0, k), dlib(1, k)), 2, cv::Scalar(0, 0, 255), -1);
    }
    cv::imwrite(std::string(overlay) + "/" + face + "_frame0.png", out);
  }
  if (std::getenv("BUDGET_POINTS")) {  // each point's miss, in d, in the image's axes
    const Eigen::Matrix2Xd miss = (dlib - truth68) / d;
    for (int k = 0; k < kIbug68Count; ++k) std::printf("point %d %.4f %.4f\n", k, miss(0, k), miss(1, k));
  }
  std::vector<Stage> stages;
  stages.push_back(fitted("fit to the truth's mapped points, σ fitted (a perfect detector)", mean_shape, truth68, true, seq, model));
  stages.push_back(fitted("fit to the truth's mapped points, true σ", true_shape, truth68, false, seq, model));
  stages.push_back(fitted("fit to dlib, mean shape (σ = 0)", mean_shape, dlib, false, seq, model));
  stages.push_back(fitted("fit to dlib, true σ", true_shape, dlib, false, seq, model));
  {  // the per-point weights' share: the same fit with every point weighted 1
    const std::vector<double> ones(kIbug68Count, 1.0);
    const LandmarkFitResult r = fit_blended_landmarks(true_shape, ibug68_blend_matrix(113), dlib, &ones);
    stages.push_back(measure("fit to dlib, true σ, every point weighted 1", r.b, seq.sigma, seq, model));
    std::vector<double> no_jaw = ibug68_fit_weights();
    for (int k = 0; k <= 16; ++k) no_jaw[k] = 0;
    const LandmarkFitResult j = fit_blended_landmarks(true_shape, ibug68_blend_matrix(113), dlib, &no_jaw);
    stages.push_back(measure("fit to dlib, true σ, the jaw left out", j.b, seq.sigma, seq, model));
  }
  stages.push_back(fitted("fit to dlib, σ fitted (the start before refinement)", mean_shape, dlib, true, seq, model));
  {
    EvaluationSettings settings;
    settings.methods = {Method::exhaustive};
    settings.start = make_evaluation_start(StartKind::detect, seq, model, (std::filesystem::temp_directory_path() / "start_budget").string());
    SequenceEvaluation evaluation(model, seq, settings);
    Stage s = measure("+ exhaustive refinement, Eq. 4 (eval --start detect's frame 0)", evaluation.start_b(),
                      evaluation.start_sigma(), seq, model);
    s.sigma_error = image_plane_sigma_error(model, evaluation.start_sigma(), seq.sigma);
    stages.push_back(s);
  }
  std::printf("\n| stage | vertex error (d) | Δrx ° | Δry ° | Δrz ° | σ error (12 image-plane units) |\n"
              "| --- | --- | --- | --- | --- | --- |\n");
  for (const Stage& s : stages) {
    std::printf("| %s | %.4f | %.2f | %.2f | %.2f |", s.name.c_str(), s.vertex_d, s.drx, s.dry, s.drz);
    if (std::isnan(s.sigma_error)) std::printf("  |\n");
    else std::printf(" %.3f |\n", s.sigma_error);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SEQ_DIR… (folders made by candide synth)\n", argv[0]);
    return 2;
  }
  try {
    const Model model = read_model_file(CANDIDE_MODEL_FILE);
    for (int i = 1; i < argc; ++i) run(argv[i], model);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "candide_start_budget: %s\n", e.what());
    return 1;
  }
  return 0;
}
