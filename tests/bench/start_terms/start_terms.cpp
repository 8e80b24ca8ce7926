// The landmark start's terms on real faces (issue 23): where an upright frontal face's pitch,
// jaw drop and units on their bounds come from, stage by stage, and what each remedy does.
// A measuring tool, not a test. The faces are dlib's 68 points, found once and kept in a text
// file (one face a line: name, then x y for each point):
//   candide_start_terms detect OUT.txt INPUT…     INPUT: an image, VIDEO@F or VIDEO@A:B (a folder too)
//   candide_start_terms stages PTS [BLEND]        each variant of the fit (σ, weights, priors), medians
//                                                 of pitch, yaw and jaw drop, units on a bound, 2D residual
//   candide_start_terms cues PTS [BLEND]          pitch from the eyes with one other group of points at a time
//   candide_start_terms proportions PTS           the faces' proportions against the mean shape's
//   candide_start_terms calibrate PTS OUT_BLEND   dlib's mean face as the mapping's rows (model/ibug68_mapping.cpp)
//   candide_start_terms turned PTS TRUTH [BLEND]  the pitch and yaw read on frames of a known turn (candide synth);
//                                                 VARIANT=TEXT keeps the variants whose name holds TEXT
//   candide_start_terms depth PTS TRUTH PERSONS OUT_BLEND  each point's depth fitted so rendered frames of a
//                                                 known turn (PERSONS' frames, comma-separated name prefixes) read it;
//                                                 OUT_BLEND from the held fit, OUT_BLEND.read matched to the read turn
//   candide_start_terms twod PTS [BLEND]          the engine's start: 2D distance, pitch, jaw drop, bounds
//   candide_start_terms frames PTS                σ from several frames, with and without the frame prior
//   candide_start_terms views PTS [TRUTH_CSV]     σ from K frames of one sequence chosen evenly or by view
//   candide_start_terms views2d PTS STEP COUNT    the same starts' 2D distance to dlib's points
//   candide_start_terms cost VIDEO N              each extra frame's CPU: decoding, detection, predictor, fit
//   candide_start_terms show|sheet …              the images as PNG, to look at them
//   candide_start_terms predictor_mean OUT.txt    the shape predictor's initial shape (the mean face of its
//                                                 training set, 300-W) as a face line, 200 px to its unit box
//   candide_start_terms degrade OUT.txt IOD BLUR Q INPUT…  dlib's points after each input is resized so its
//                                                 outer eye corners lie IOD px apart (0: as is), blurred by a
//                                                 Gaussian of BLUR px (0: none) and JPEG-coded at quality Q (0: not)
// BLEND: a 68×113 text matrix (calibrate writes one); none: the engine's mapping.
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <algorithm>
#include <array>
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <map>
#include <numeric>
#include <optional>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "candide/adapt/ibug68_start.h"
#include "candide/adapt/landmark_cascade_cache.h"
#include "candide/adapt/landmark_detector.h"
#include "candide/model/ibug68_mapping.h"
#include "candide/fit/landmark_fit.h"
#include "candide/fit/shape_from_landmarks.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/io/wfm_reader.h"
#include "candide/model/shape_basis.h"
#include "candide/track/frame_source.h"
#include "candide/util/input_error.h"

using namespace candide;

struct Face {
  std::string name;
  Eigen::Matrix2Xd p;
};

static std::vector<Face> read_points(const std::string& path) {
  std::ifstream in(path);
  std::vector<Face> out;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    Face f;
    s >> f.name;
    f.p.resize(2, 68);
    for (int k = 0; k < 68; ++k) s >> f.p(0, k) >> f.p(1, k);
    if (s) out.push_back(f);
  }
  return out;
}

static int detect(const std::string& out_path, int argc, char** argv) {
  std::ofstream out(out_path);
  for (int i = 0; i < argc; ++i) {
    std::string in = argv[i];
    auto at = in.rfind('@');
    std::vector<std::pair<std::string, cv::Mat>> frames;
    if (at == std::string::npos) {
      frames.push_back({std::filesystem::path(in).stem().string(), read_image(in)});
    } else {
      const std::string media = in.substr(0, at), range = in.substr(at + 1);
      int a = 0, b = 0;
      if (auto c = range.find(':'); c != std::string::npos) { a = std::stoi(range.substr(0, c)); b = std::stoi(range.substr(c + 1)); }
      else { a = std::stoi(range); b = a + 1; }
      auto src = open_frame_source(media);
      for (int f = a; f < b; ++f) {
        cv::Mat m;
        if (!src->read(f, m)) break;
        frames.push_back({std::filesystem::path(media).stem().string() + "@" + std::to_string(f), m});
      }
    }
    for (auto& [name, m] : frames) {
      auto d = shared_landmark_detector().detect(m);
      if (!d) { std::fprintf(stderr, "%s: no face\n", name.c_str()); continue; }
      out << name;
      for (int k = 0; k < 68; ++k) out << ' ' << d->points(0, k) << ' ' << d->points(1, k);
      out << '\n';
    }
  }
  return 0;
}

// The points of each input again after it is made like a small, soft, compressed video frame:
// resized (INTER_AREA down, cubic up) so the outer eye corners found at its own size lie `iod`
// px apart, blurred, JPEG-coded. The lines name the input; the points are the degraded image's.
static int degrade(const std::string& out_path, double iod, double blur, int quality, int argc, char** argv) {
  std::ofstream out(out_path);
  for (int i = 0; i < argc; ++i) {
    std::string in = argv[i];
    cv::Mat m;
    std::string name = std::filesystem::path(in).stem().string();
    if (auto at = in.rfind('@'); at != std::string::npos) {
      open_frame_source(in.substr(0, at))->read(std::stoi(in.substr(at + 1)), m);
      name = std::filesystem::path(in.substr(0, at)).stem().string() + "@" + in.substr(at + 1);
    } else {
      m = read_image(in);
    }
    const auto first = shared_landmark_detector().detect(m);
    if (!first) { std::fprintf(stderr, "%s: no face\n", name.c_str()); continue; }
    if (iod > 0) {
      const double s = iod / outer_eye_corner_distance(first->points);
      cv::resize(m, m, cv::Size(), s, s, s < 1 ? cv::INTER_AREA : cv::INTER_CUBIC);
    }
    if (blur > 0) cv::GaussianBlur(m, m, cv::Size(), blur);
    if (quality > 0) {
      std::vector<uchar> buf;
      cv::imencode(".jpg", m, buf, {cv::IMWRITE_JPEG_QUALITY, quality});
      m = cv::imdecode(buf, cv::IMREAD_COLOR);
    }
    const auto d = shared_landmark_detector().detect(m);
    if (!d) { std::fprintf(stderr, "%s degraded: no face\n", name.c_str()); continue; }
    out << name;
    for (int k = 0; k < 68; ++k) out << ' ' << d->points(0, k) << ' ' << d->points(1, k);
    out << '\n';
  }
  return 0;
}

// The predictor's mean face: a population's reference for the proportions of a photographed
// face, made without any of our faces or the Candide model.
static int predictor_mean(const std::string& out_path) {
  std::string why;
  const auto cascade = cached_landmark_cascade(shape_predictor_path(), &why);
  if (!cascade) throw InputError(why);
  std::ofstream out(out_path);
  out << "dlib_mean";
  for (int k = 0; k < 68; ++k) out << ' ' << 200 * cascade->initial_shape()[2 * k] << ' ' << 200 * cascade->initial_shape()[2 * k + 1];
  out << '\n';
  return 0;
}

struct Result {
  Eigen::VectorXd b, sigma;
  double resid = 0;  // mean distance of the 68 mapped points to the targets / outer eye distance
  int at_bound = 0;
  std::string bound_names;
};

static Result evaluate(const ShapeBasis& mean, const Eigen::MatrixXd& blend, const Eigen::Matrix2Xd& pts,
                       const LandmarkFitResult& r) {
  Result out;
  out.b = r.b;
  out.sigma = r.sigma;
  ShapeBasis b = mean;
  if (r.sigma.size()) b.set_shape_parameters(r.sigma);
  const Eigen::Matrix2Xd v = project_parameters(r.b, b);
  const Eigen::Matrix2Xd l = v * blend.transpose();
  out.resid = (l - pts).colwise().norm().mean() / outer_eye_corner_distance(pts);
  for (int j = 0; j < mean.free_count(); ++j) {
    const double a = r.b[kPoseParams + j];
    if (a <= mean.range(j).lo + 1e-6 || a >= mean.range(j).hi - 1e-6) {
      ++out.at_bound;
      out.bound_names += mean.unit_codes()[j] + " ";
    }
  }
  for (int j = 0; j < r.sigma.size(); ++j)
    if (std::abs(r.sigma[j]) >= 1 - 1e-6) { ++out.at_bound; out.bound_names += "SU" + std::to_string(j) + " "; }
  return out;
}

struct Variant {
  std::string name;
  std::vector<double> w;
  bool shape = false;
  double pull_scale = 1;  // × ibug68_shape_pull
  bool pose_only = false;
  double pitch_sd = 0, yaw_sd = 0;  // degrees; 0: no prior. μ = (noise px / sd)²
  double au_sd = 0;                 // the AUs' spread; 0: no prior
  bool slide_jaw = false;           // the jaw contour as a silhouette: each jaw target slid along dlib's contour
  bool engine = false;              // the engine's start itself (fit_ibug68, σ fitted); the rest unused
};

static std::vector<double> weights_with(std::vector<std::pair<int, int>> zero_ranges) {
  std::vector<double> w = ibug68_fit_weights();
  for (auto [a, b] : zero_ranges)
    for (int k = a; k <= b; ++k) w[k] = 0;
  return w;
}

// The start's weights with the jaw contour (0–16) at weight `jaw`.
static std::vector<double> jaw_weighted(double jaw) {
  std::vector<double> w = ibug68_fit_weights();
  for (int k = 0; k <= 16; ++k) w[k] = jaw;
  return w;
}

// The jaw weight against the pitch prior: σ fitted, AU sd 0.5, each jaw weight and pitch sd.
static void add_jaw_sweep(std::vector<Variant>& variants) {
  for (double jaw : {0.1, 0.05, 0.0})
    for (double sd : {0.0, 7.0, 5.0, 3.0}) {
      char name[96];
      std::snprintf(name, sizeof name, "σ fitted, jaw w %.2f, pitch sd %.0f, AU sd 0.5", jaw, sd);
      variants.push_back({name, jaw_weighted(jaw), true, 1, false, sd, 0, 0.5});
    }
}

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

static Eigen::MatrixXd read_blend(const char* path) {
  if (!path) return ibug68_blend_matrix(113);
  std::ifstream in(path);
  Eigen::MatrixXd B(68, 113);
  for (int k = 0; k < 68; ++k)
    for (int i = 0; i < 113; ++i) in >> B(k, i);
  if (!in) throw InputError(std::string("bad blend file ") + path);
  return B;
}

static LandmarkFitResult fit_variant(const Variant& v, const ShapeBasis& basis, const Eigen::MatrixXd& blend,
                                     const Eigen::Matrix2Xd& p) {
  if (v.engine) return fit_ibug68(basis, blend, p, true);
  LandmarkFitResult r = fit_blended_landmarks(basis, blend, p, &v.w);
  LandmarkPrior prior;
  const double noise = kIbug68PointNoise * r.b[5];
  if (v.pitch_sd > 0) prior.pitch_pull = noise * noise / (v.pitch_sd * v.pitch_sd);
  if (v.yaw_sd > 0) prior.yaw_pull = noise * noise / (v.yaw_sd * v.yaw_sd);
  if (v.au_sd > 0) prior.unit_pull = noise * noise / (v.au_sd * v.au_sd);
  if (v.pitch_sd > 0 || v.yaw_sd > 0 || v.au_sd > 0) r = fit_blended_landmarks(basis, blend, p, &v.w, r.b, {}, prior);
  if (v.shape) {
    ShapeUnitSolve s;
    s.pull = ibug68_shape_pull(r.b[5]) * v.pull_scale;
    r = fit_blended_landmarks(basis, blend, p, &v.w, r.b, s, prior);
  }
  // The silhouette: each jaw point's target is the point of dlib's contour (0–16) nearest the
  // fit's mapped point, and the fit is solved again, until the targets settle (a point-to-curve
  // distance by iterated closest points).
  for (int it = 0; v.slide_jaw && it < 10; ++it) {
    ShapeBasis shaped = basis;
    if (r.sigma.size()) shaped.set_shape_parameters(r.sigma);
    const Eigen::Matrix2Xd l = project_parameters(r.b, shaped) * blend.transpose();
    Eigen::Matrix2Xd t = p;
    for (int k = 0; k <= 16; ++k) {
      double best = HUGE_VAL;
      for (int a = 0; a < 16; ++a) {
        const Eigen::Vector2d e = p.col(a + 1) - p.col(a);
        const double u = std::clamp((l.col(k) - p.col(a)).dot(e) / e.squaredNorm(), 0.0, 1.0);
        const Eigen::Vector2d q = p.col(a) + u * e;
        if ((q - l.col(k)).squaredNorm() < best) { best = (q - l.col(k)).squaredNorm(); t.col(k) = q; }
      }
    }
    std::optional<ShapeUnitSolve> s;
    if (v.shape) { s.emplace(); s->pull = ibug68_shape_pull(r.b[5]) * v.pull_scale; }
    r = fit_blended_landmarks(basis, blend, t, &v.w, r.b, s, prior);
  }
  return r;
}

static int stages(const std::string& pts_path, const char* blend_path) {
  const Model model = read_model_file(CANDIDE_MODEL_FILE);
  const std::vector<Face> faces = read_points(pts_path);
  ShapeBasis mean(model, default_animation_units());
  ShapeBasis rigid(model, {});
  const Eigen::MatrixXd blend = read_blend(blend_path);
  std::vector<Variant> variants = {
      {"the engine's start (fit_ibug68)", {}, true, 1, false, 0, 0, 0, false, true},
      {"σ=0", ibug68_fit_weights()},
      {"σ fitted (the start)", ibug68_fit_weights(), true},
      {"σ fitted, pull/100", ibug68_fit_weights(), true, 0.01},
      {"σ fitted, pitch sd 10°", ibug68_fit_weights(), true, 1, false, 10},
      {"σ fitted, pitch sd 5°", ibug68_fit_weights(), true, 1, false, 5},
      {"σ fitted, pitch sd 3°", ibug68_fit_weights(), true, 1, false, 3},
      {"σ fitted, pitch sd 2°", ibug68_fit_weights(), true, 1, false, 2},
      {"σ fitted, pitch sd 3°, yaw sd 3°", ibug68_fit_weights(), true, 1, false, 3, 3},
      {"σ fitted, AU sd 0.5", ibug68_fit_weights(), true, 1, false, 0, 0, 0.5},
      {"σ fitted, AU sd 0.25", ibug68_fit_weights(), true, 1, false, 0, 0, 0.25},
      {"σ fitted, pitch sd 5°, AU sd 0.5", ibug68_fit_weights(), true, 1, false, 5, 0, 0.5},
      {"σ fitted, pitch sd 5°, AU sd 0.25", ibug68_fit_weights(), true, 1, false, 5, 0, 0.25},
      {"σ fitted, pitch sd 3°, AU sd 0.5", ibug68_fit_weights(), true, 1, false, 3, 0, 0.5},
      {"σ fitted, pitch sd 3°, AU sd 0.25", ibug68_fit_weights(), true, 1, false, 3, 0, 0.25},
      {"σ fitted, pitch sd 1°", ibug68_fit_weights(), true, 1, false, 1},
      {"σ fitted, pitch sd 0.5°", ibug68_fit_weights(), true, 1, false, 0.5},
      {"σ fitted pull/10, pitch sd 1°", ibug68_fit_weights(), true, 0.1, false, 1},
      {"σ fitted pull/10, pitch sd 0.5°", ibug68_fit_weights(), true, 0.1, false, 0.5},
      {"σ=0, jaw out", weights_with({{0, 16}})},
      {"σ fitted, jaw slid", ibug68_fit_weights(), true, 1, false, 0, 0, 0, true},
      {"σ fitted, jaw slid, AU sd 0.5", ibug68_fit_weights(), true, 1, false, 0, 0, 0.5, true},
      {"σ fitted, jaw slid, pitch sd 3°, AU sd 0.5", ibug68_fit_weights(), true, 1, false, 3, 0, 0.5, true},
      {"σ fitted, jaw out", weights_with({{0, 16}}), true},
      {"σ fitted, jaw out, AU sd 0.5", weights_with({{0, 16}}), true, 1, false, 0, 0, 0.5},
      {"σ fitted, jaw out, pitch sd 5°, AU sd 0.5", weights_with({{0, 16}}), true, 1, false, 5, 0, 0.5},
      {"σ fitted, jaw out, pitch sd 3°, AU sd 0.5", weights_with({{0, 16}}), true, 1, false, 3, 0, 0.5},
      {"σ=0, inner lips out", weights_with({{60, 67}})},
      {"σ=0, brows out", weights_with({{17, 26}})},
      {"σ=0, nose ridge out", weights_with({{27, 29}})},
      {"σ=0, all w=1", std::vector<double>(68, 1.0)},
      {"σ=0, pose only (no AUs)", ibug68_fit_weights(), false, 1, true},
      {"σ=0, eyes+nose base+mouth corners", weights_with({{0, 29}, {37, 38}, {40, 41}, {43, 44}, {46, 47}, {49, 53}, {55, 67}})},
  };
  add_jaw_sweep(variants);
  std::printf("| variant | median rx | median |rx| | >12° | median ry | median jaw | bound | resid/d |\n|---|---|---|---|---|---|---|---|\n");
  for (const Variant& v : variants) {
    std::vector<double> rx, arx, ry, jaw, res;
    int beyond = 0, bound = 0;
    std::string per;
    for (const Face& f : faces) {
      const ShapeBasis& basis = v.pose_only ? rigid : mean;
      const LandmarkFitResult r = fit_variant(v, basis, blend, f.p);
      Result e = evaluate(basis, blend, f.p, r);
      rx.push_back(r.b[0]);
      arx.push_back(std::abs(r.b[0]));
      ry.push_back(r.b[1]);
      jaw.push_back(v.pose_only ? 0 : r.b[6]);
      res.push_back(e.resid);
      beyond += std::abs(r.b[0]) > 12;
      bound += e.at_bound > 0;
      char buf[256];
      std::snprintf(buf, sizeof buf, "  %-28s rx %6.1f ry %6.1f rz %6.1f jaw %5.2f res %.3f %s\n", f.name.c_str(), r.b[0], r.b[1],
                    r.b[2], v.pose_only ? 0.0 : r.b[6], e.resid, e.bound_names.c_str());
      per += buf;
    }
    std::printf("| %s | %.1f | %.1f | %d/%zu | %.1f | %.2f | %d | %.4f |\n", v.name.c_str(), median(rx), median(arx), beyond,
                faces.size(), median(ry), median(jaw), bound, median(res));
    if (std::getenv("PER_FACE")) std::printf("%s", per.c_str());
  }
  return 0;
}

// An image as PNG, scaled to at most 400 px a side, with dlib's points (red) when in PTS.
static int show(const std::string& in, const std::string& out, const char* pts_path, const char* name) {
  cv::Mat m;
  if (auto at = in.rfind('@'); at != std::string::npos) {
    auto src = open_frame_source(in.substr(0, at));
    src->read(std::stoi(in.substr(at + 1)), m);
  } else {
    m = read_image(in);
  }
  if (pts_path)
    for (const Face& f : read_points(pts_path))
      if (f.name == name)
        for (int k = 0; k < 68; ++k) cv::circle(m, cv::Point2d(f.p(0, k), f.p(1, k)), 2, cv::Scalar(0, 0, 255), -1);
  const double s = 400.0 / std::max(m.cols, m.rows);
  if (s < 1) cv::resize(m, m, cv::Size(), s, s, cv::INTER_AREA);
  cv::imwrite(out, m);
  return 0;
}

// Images tiled 6 a row, 160 px cells, each named.
static int sheet(const std::string& out, int argc, char** argv) {
  const int cell = 160, cols = 6, rows = (argc + cols - 1) / cols;
  cv::Mat canvas(rows * (cell + 14), cols * cell, CV_8UC3, cv::Scalar(40, 40, 40));
  for (int i = 0; i < argc; ++i) {
    cv::Mat m = read_image(argv[i]);
    const double s = double(cell) / std::max(m.cols, m.rows);
    cv::resize(m, m, cv::Size(), s, s, cv::INTER_AREA);
    const int x = (i % cols) * cell, y = (i / cols) * (cell + 14);
    m.copyTo(canvas(cv::Rect(x, y, m.cols, m.rows)));
    cv::putText(canvas, std::filesystem::path(argv[i]).stem().string().substr(0, 22), cv::Point(x + 2, y + cell + 11),
                cv::FONT_HERSHEY_PLAIN, 0.8, cv::Scalar(255, 255, 255));
  }
  cv::imwrite(out, canvas);
  return 0;
}

// Vertical positions below the eye-centre line, in eye-centre distances, of a face's 68
// points (rolled upright by the eye line): what the mean shape must match at pitch 0.
struct Proportions {
  double brow, nose_top, nose_tip, nose_base, mouth_corner, upper_lip, lower_lip, chin, jaw0, jaw3, jaw5, jaw7, width0, width3, width5, mouth_w, eye_w;
};
static Proportions proportions(const Eigen::Matrix2Xd& p) {
  auto c = [&](int a, int b) { Eigen::Vector2d m = Eigen::Vector2d::Zero(); for (int k = a; k <= b; ++k) m += p.col(k); return Eigen::Vector2d(m / (b - a + 1)); };
  const Eigen::Vector2d r = c(36, 41), l = c(42, 47), o = 0.5 * (r + l);
  const Eigen::Vector2d ex = (l - r).normalized(), ey(-ex.y(), ex.x());  // ey points down in the image
  const double d = (l - r).norm();
  auto down = [&](const Eigen::Vector2d& q) { return (q - o).dot(ey) / d; };
  auto across = [&](const Eigen::Vector2d& q) { return (q - o).dot(ex) / d; };
  auto pt = [&](int k) { return Eigen::Vector2d(p.col(k)); };
  Proportions s;
  s.brow = 0.5 * (down(pt(19)) + down(pt(24)));
  s.nose_top = down(pt(27));
  s.nose_tip = down(pt(30));
  s.nose_base = down(pt(33));
  s.mouth_corner = 0.5 * (down(pt(48)) + down(pt(54)));
  s.upper_lip = down(pt(51));
  s.lower_lip = down(pt(57));
  s.chin = down(pt(8));
  s.jaw0 = 0.5 * (down(pt(0)) + down(pt(16)));
  s.jaw3 = 0.5 * (down(pt(3)) + down(pt(13)));
  s.jaw5 = 0.5 * (down(pt(5)) + down(pt(11)));
  s.jaw7 = 0.5 * (down(pt(7)) + down(pt(9)));
  s.width0 = across(pt(16)) - across(pt(0));
  s.width3 = across(pt(13)) - across(pt(3));
  s.width5 = across(pt(11)) - across(pt(5));
  s.mouth_w = across(pt(54)) - across(pt(48));
  s.eye_w = 0.5 * (across(pt(39)) - across(pt(36)) + across(pt(45)) - across(pt(42)));
  return s;
}
static void print_proportions(const char* name, const Proportions& s) {
  std::printf("| %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", name, s.brow, s.nose_top,
              s.nose_tip, s.nose_base, s.upper_lip, s.mouth_corner, s.lower_lip, s.chin, s.jaw0, s.jaw3, s.jaw5, s.jaw7, s.width0, s.width3,
              s.width5, s.mouth_w, s.eye_w);
}
static int proportions_table(const std::string& pts_path) {
  const Model model = read_model_file(CANDIDE_MODEL_FILE);
  ShapeBasis mean(model, default_animation_units());
  Eigen::VectorXd b = Eigen::VectorXd::Zero(kPoseParams + mean.free_count());
  b[5] = 100;
  std::printf("| face | brow | nose top | nose tip | nose base | upper lip | mouth corner | lower lip | chin | jaw0 | jaw3 | jaw5 | jaw7 | width0 | width3 | width5 | mouth w | eye w |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  print_proportions("Candide mean, frontal", proportions(ibug68_from_vertices(project_parameters(b, mean))));
  // What a pitch alone does to them (negative: the head tipped back, the chin up).
  for (double pitch : {-10.0, -20.0}) {
    b[0] = pitch;
    print_proportions(("Candide mean, pitch " + std::to_string(int(pitch)) + "°").c_str(),
                      proportions(ibug68_from_vertices(project_parameters(b, mean))));
  }
  b[0] = 0;
  std::vector<Proportions> all;
  for (const Face& f : read_points(pts_path)) {
    all.push_back(proportions(f.p));
    if (std::getenv("PER_FACE")) print_proportions(f.name.c_str(), all.back());
  }
  Proportions m{};
  double* mp = &m.brow;
  for (const Proportions& p : all)
    for (int k = 0; k < 17; ++k) mp[k] += (&p.brow)[k] / all.size();
  print_proportions("mean of the faces", m);
  return 0;
}

constexpr int kMirror[68] = {16, 15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0, 26, 25, 24, 23, 22, 21, 20, 19, 18,
                              17, 27, 28, 29, 30, 35, 34, 33, 32, 31, 45, 44, 43, 42, 47, 46, 39, 38, 37, 36, 41, 40,
                              54, 53, 52, 51, 50, 49, 48, 59, 58, 57, 56, 55, 64, 63, 62, 61, 60, 67, 66, 65};

static std::string person_of(const std::string& name) {
  const auto cut = name.find_first_of("_@");
  return cut == std::string::npos ? name : name.substr(0, cut);
}

// The weighted similarity (scale·rotation, translation) taking model points X (2×m, y up) to
// image points Y (2×m, y down), and its inverse applied to Y: Y in the model's frame.
static Eigen::Matrix2Xd to_model_frame(const Eigen::Matrix2Xd& X, const Eigen::Matrix2Xd& Yimg, const std::vector<double>& w) {
  Eigen::Matrix2Xd Y = Yimg;
  Y.row(1) *= -1;
  const double W = std::accumulate(w.begin(), w.end(), 0.0);
  Eigen::Vector2d mx = Eigen::Vector2d::Zero(), my = Eigen::Vector2d::Zero();
  for (int k = 0; k < X.cols(); ++k) { mx += w[k] * X.col(k) / W; my += w[k] * Y.col(k) / W; }
  double a = 0, b = 0, xx = 0;
  for (int k = 0; k < X.cols(); ++k) {
    const Eigen::Vector2d x = X.col(k) - mx, y = Y.col(k) - my;
    a += w[k] * (x.dot(y));
    b += w[k] * (x.x() * y.y() - x.y() * y.x());
    xx += w[k] * x.squaredNorm();
  }
  // Y ≈ S X + t with S = [a −b; b a]/xx; invert.
  Eigen::Matrix2d S;
  S << a, -b, b, a;
  S /= xx;
  Eigen::Matrix2Xd out = S.inverse() * (Y.colwise() - my);
  out.colwise() += mx;
  return out;
}

static std::vector<std::vector<int>> neighbours(const Model& model) {
  std::vector<std::vector<int>> n(model.vertex_count());
  for (const auto& t : model.triangles)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (a != b && std::find(n[t[a]].begin(), n[t[a]].end(), t[b]) == n[t[a]].end()) n[t[a]].push_back(t[b]);
  return n;
}

// The mean dlib face, per person then over persons, in the mean shape's frontal frame (model
// units, y up), by generalised Procrustes against the mapped mean shape; mirrored pairs
// averaged, the inner lips met at jaw 0. Writes the calibrated blend: each point the
// minimum-norm change of its blend over its vertices and their mesh neighbours that puts it
// at the mean face's (x, y), at its old depth.
static int calibrate(const std::string& pts_path, const std::string& out_path) {
  const Model model = read_model_file(CANDIDE_MODEL_FILE);
  const std::vector<Face> faces = read_points(pts_path);
  const Eigen::MatrixXd B0 = ibug68_blend_matrix(113);
  const Eigen::Matrix3Xd V = Eigen::Map<const Eigen::Matrix3Xd>(model.mean.data(), 3, 113);
  const Eigen::Matrix3Xd P0 = V * B0.transpose();
  const Eigen::Matrix2Xd M = P0.topRows(2);
  Eigen::Matrix2Xd T = M;
  const std::vector<double>& fit_weights = ibug68_fit_weights();
  for (int it = 0; it < 20; ++it) {
    std::map<std::string, std::pair<Eigen::Matrix2Xd, int>> per;
    for (const Face& f : faces) {
      auto& e = per[person_of(f.name)];
      if (e.second == 0) e.first = Eigen::Matrix2Xd::Zero(2, 68);
      e.first += to_model_frame(T, f.p, fit_weights);
      ++e.second;
    }
    Eigen::Matrix2Xd mean_face = Eigen::Matrix2Xd::Zero(2, 68);
    for (auto& [name, e] : per) mean_face += e.first / e.second / per.size();
    Eigen::Matrix2Xd sym = mean_face;
    for (int k = 0; k < 68; ++k) {
      sym(0, k) = 0.5 * (mean_face(0, k) - mean_face(0, kMirror[k]));
      sym(1, k) = 0.5 * (mean_face(1, k) + mean_face(1, kMirror[k]));
    }
    for (auto [up, low] : {std::pair{61, 67}, {62, 66}, {63, 65}}) {
      const Eigen::Vector2d m = 0.5 * (sym.col(up) + sym.col(low));
      sym.col(up) = m;
      sym.col(low) = m;
    }
    // Keep the template's scale and place: align the mean face back onto the mean shape.
    std::vector<double> ones(68, 1.0);
    Eigen::Matrix2Xd img = sym;
    img.row(1) *= -1;
    T = to_model_frame(M, img, ones);
    if (std::getenv("VERBOSE")) std::printf("iteration %d: persons %zu, mean move %.5f\n", it, per.size(), (T - M).colwise().norm().mean());
  }
  const double ecd = 0.6;
  std::printf("| point | what | dx (ecd) | dy (ecd) |\n|---|---|---|---|\n");
  for (int k = 0; k < 68; ++k)
    std::printf("| %d | %s | %+.3f | %+.3f |\n", k, ibug68_points()[k].what, (T(0, k) - M(0, k)) / ecd, (T(1, k) - M(1, k)) / ecd);
  const auto nb = neighbours(model);
  // Each vertex's mirror image (−x, y, z) on the rest shape.
  // (Vertices of no triangle are left out: some sit on others, e.g. 38 on the nose tip 5.)
  std::vector<int> mirror(113, -1);
  const std::vector<int> unused = model.unused_vertices();
  auto used = [&](int v) { return std::find(unused.begin(), unused.end(), v) == unused.end(); };
  // Which vertices the jaw drop moves: a calibrated point moves with the jaw as its anchor does
  // (and a mirror image is of the same lip: 81 and 83 sit on one place, upper and lower).
  const Eigen::VectorXd& jaw = model.animation_units[*model.find_animation_unit("AUV11")].delta;
  auto jaw_moves = [&](int v) { return jaw.segment<3>(3 * v).norm() > 1e-9; };
  for (int i = 0; i < 113; ++i) {
    if (std::abs(V(0, i)) < 1e-9) { mirror[i] = i; continue; }
    for (int j = 0; j < 113; ++j)
      if (used(j) && jaw_moves(j) == jaw_moves(i) && (V.col(j) - Eigen::Vector3d(-V(0, i), V(1, i), V(2, i))).norm() < 1e-6)
        mirror[i] = j;
  }
  struct Entry { std::array<int, 3> v; std::array<double, 3> w; };
  std::vector<Entry> table(68);
  std::vector<bool> done(68, false);
  for (int k = 0; k < 68; ++k) {
    if (done[k]) continue;
    const Eigen::Vector2d t = T.col(k);
    // The anchor and the table's other vertices (weight, vertex), the anchor first.
    const Ibug68Point& now = ibug68_points()[k];
    std::vector<std::pair<double, int>> row{{now.w[0], now.v[0]}};
    for (int j = 1; j < 3; ++j)
      if (now.v[j] != now.v[0] && now.w[j] != 0) row.push_back({now.w[j], now.v[j]});
    std::sort(row.begin() + 1, row.end(), [](auto x, auto y) { return std::abs(x.first) > std::abs(y.first); });
    const int a = row[0].second;
    const bool midline = kMirror[k] == k;
    if (!midline && P0(0, k) > 0) continue;  // the left side is mirrored from the right below
    std::vector<int> cand;
    // Candidates: the anchors' neighbours and theirs, moved by the jaw as the anchor is, never
    // the cheek vertices 27/60 (which only "Cheeks z" moves: the 68 points keep it unseen).
    auto consider = [&](int j) {
      if (used(j) && j != 27 && j != 60 && jaw_moves(j) == jaw_moves(a) && std::find(cand.begin(), cand.end(), j) == cand.end())
        cand.push_back(j);
    };
    for (const auto& entry : row)
      for (int j : nb[entry.second]) {
        consider(j);
        for (int l : nb[j]) consider(l);
      }
    Entry best{};
    double best_cost = HUGE_VAL;
    if (midline) {
      // (1 − w)·(v_a + v_a′)/2 + w·v_c with c on the midline: moves the point up or down only.
      const int am = mirror[a];
      const double ya = V(1, a);
      for (int c : cand) {
        if (std::abs(V(0, c)) > 1e-9 || c == a || std::abs(V(1, c) - ya) < 1e-6) continue;
        const double wc = (t.y() - ya) / (V(1, c) - ya);
        if (std::abs(wc) < best_cost) {
          best_cost = std::abs(wc);
          best = am == a ? Entry{{a, c, c}, {1 - wc, wc, 0}} : Entry{{a, am, c}, {(1 - wc) / 2, (1 - wc) / 2, wc}};
        }
      }
    } else {
      // (1 − w1 − w2)·v_a + w1·v_b + w2·v_c = t in x and y, over pairs (b, c) of the anchors'
      // neighbours and the anchors' own second vertex; the pair nearest the old blend wins.
      std::vector<int> pool = cand;
      if (row.size() > 1 && std::find(pool.begin(), pool.end(), row[1].second) == pool.end()) pool.push_back(row[1].second);
      const double old_b = row.size() > 1 ? row[1].first : 0;
      for (int b : pool)
        for (int c : pool) {
          if (b == a || c == a || b >= c) continue;
          Eigen::Matrix2d E;
          E.col(0) = (V.col(b) - V.col(a)).head<2>();
          E.col(1) = (V.col(c) - V.col(a)).head<2>();
          // A thin triangle would need large weights, which AUs and σ would then amplify.
          if (std::abs(E.determinant()) < 0.1 * E.col(0).norm() * E.col(1).norm()) continue;
          const Eigen::Vector2d w = E.inverse() * (t - V.col(a).head<2>());
          const int second = row.size() > 1 ? row[1].second : -1;
          const double cost = std::abs(w[0]) + std::abs(w[1]) + std::abs(w[0] - (b == second ? old_b : 0)) + std::abs(w[1] - (c == second ? old_b : 0));
          if (cost < best_cost) {
            best_cost = cost;
            best = Entry{{a, b, c}, {1 - w[0] - w[1], w[0], w[1]}};
          }
        }
    }
    if (!(best_cost < HUGE_VAL)) throw InputError("no blend found for point " + std::to_string(k));
    table[k] = best;
    done[k] = true;
    if (!midline) {
      const int m = kMirror[k];
      table[m] = Entry{{mirror[best.v[0]], mirror[best.v[1]], mirror[best.v[2]]}, best.w};
      done[m] = true;
    }
  }
  // The C++ rows of the calibrated table (model/ibug68_mapping.cpp).
  for (int k = 0; k < 68; ++k) {
    const Entry& e = table[k];
    std::printf("    {{%d, %d, %d}, {%.6f, %.6f, %.6f}, \"%s\"},\n", e.v[0], e.v[1], e.v[2], e.w[0], e.w[1], e.w[2],
                ibug68_points()[k].what);
  }
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(68, 113);
  for (int k = 0; k < 68; ++k)
    for (int j = 0; j < 3; ++j) B(k, table[k].v[j]) += table[k].w[j];
  std::ofstream out(out_path);
  out.precision(10);
  for (int k = 0; k < 68; ++k) {
    for (int i = 0; i < 113; ++i) out << B(k, i) << (i + 1 < 113 ? ' ' : '\n');
  }
  return 0;
}

// Pitch from independent cues: the rigid mean shape (no AUs, σ = 0) fitted to the eyes and
// one other group at a time. A real pitch moves every group by its depth, so the readings
// agree; a proportion the mean shape lacks moves one group, so they disagree.
static int cues(const std::string& pts_path, const char* blend_path) {
  const Model model = read_model_file(CANDIDE_MODEL_FILE);
  ShapeBasis rigid(model, {});
  const Eigen::MatrixXd blend = read_blend(blend_path);
  struct Cue { const char* name; std::vector<std::pair<int, int>> ranges; };
  const std::vector<Cue> list = {{"eyes+jaw", {{36, 47}, {0, 16}}},
                                 {"eyes+brows", {{36, 47}, {17, 26}}},
                                 {"eyes+nose", {{36, 47}, {27, 35}}},
                                 {"eyes+mouth", {{36, 47}, {48, 59}}},
                                 {"all", {{0, 67}}}};
  std::printf("| face |");
  for (const Cue& c : list) std::printf(" %s |", c.name);
  std::printf("\n|---|---|---|---|---|---|\n");
  for (const Face& f : read_points(pts_path)) {
    std::printf("| %s |", f.name.c_str());
    for (const Cue& c : list) {
      std::vector<double> w(68, 0.0);
      for (auto [a, b] : c.ranges)
        for (int k = a; k <= b; ++k) w[k] = 1;
      const LandmarkFitResult r = fit_blended_landmarks(rigid, blend, f.p, &w);
      std::printf(" %.1f (%.1f) |", r.b[0], r.b[1]);
    }
    std::printf("\n");
  }
  return 0;
}

// The start against a known pose: PTS of rendered frames (candide synth) and TRUTH lines
// "name rx ry jaw". Per variant: the pitch and yaw errors, and the slope of the reading on
// the truth (1: the turn is read whole; a prior on the rotation lowers it).
static std::map<std::string, Eigen::Vector3d> read_truth(const std::string& truth_path) {
  std::map<std::string, Eigen::Vector3d> truth;
  std::ifstream in(truth_path);
  std::string name;
  double a, b, c;
  while (in >> name >> a >> b >> c) truth[name] = {a, b, c};
  return truth;
}

static int turned(const std::string& pts_path, const std::string& truth_path, const char* blend_path) {
  const Model model = read_model_file(CANDIDE_MODEL_FILE);
  ShapeBasis mean(model, default_animation_units());
  const Eigen::MatrixXd blend = read_blend(blend_path);
  const std::map<std::string, Eigen::Vector3d> truth = read_truth(truth_path);
  const std::vector<Face> faces = read_points(pts_path);
  std::vector<Variant> variants = {{"the engine's start (fit_ibug68)", {}, true, 1, false, 0, 0, 0, false, true}};
  for (double sd : {0.0, 10.0, 5.0, 3.0, 2.0, 1.0})
    variants.push_back({"σ fitted, pitch sd " + std::to_string(sd), ibug68_fit_weights(), true, 1, false, sd});
  variants.push_back({"σ fitted, pitch sd 3, AU sd 0.5 (the start)", ibug68_fit_weights(), true, 1, false, 3, 0, 0.5});
  variants.push_back({"σ fitted, pitch sd 3, yaw sd 3", ibug68_fit_weights(), true, 1, false, 3, 3});
  variants.push_back({"σ = 0", ibug68_fit_weights()});
  variants.push_back({"σ = 0, jaw out", weights_with({{0, 16}})});
  variants.push_back({"σ fitted, jaw slid", ibug68_fit_weights(), true, 1, false, 0, 0, 0, true});
  variants.push_back({"σ fitted, jaw slid, AU sd 0.5", ibug68_fit_weights(), true, 1, false, 0, 0, 0.5, true});
  variants.push_back({"σ fitted, jaw slid, pitch sd 3, AU sd 0.5", ibug68_fit_weights(), true, 1, false, 3, 0, 0.5, true});
  variants.push_back({"σ fitted, jaw out", weights_with({{0, 16}}), true});
  variants.push_back({"σ fitted, jaw out, AU sd 0.5", weights_with({{0, 16}}), true, 1, false, 0, 0, 0.5});
  variants.push_back({"σ fitted, jaw out, pitch sd 5, AU sd 0.5", weights_with({{0, 16}}), true, 1, false, 5, 0, 0.5});
  variants.push_back({"σ fitted, jaw out, pitch sd 3, AU sd 0.5", weights_with({{0, 16}}), true, 1, false, 3, 0, 0.5});
  variants.push_back({"σ = 0, all w 1", std::vector<double>(68, 1.0)});
  variants.push_back({"σ fitted, pull/100", ibug68_fit_weights(), true, 0.01});
  add_jaw_sweep(variants);
  if (const char* keep = std::getenv("VARIANT"))
    variants.erase(std::remove_if(variants.begin(), variants.end(), [&](const Variant& v) { return v.name.find(keep) == std::string::npos; }),
                   variants.end());
  std::printf("| variant | mean |Δrx| | mean |Δrx| where |rx| > 10° | slope rx | mean |Δry| | mean |Δry| where |ry| > 15° | slope ry | frames |\n|---|---|---|---|---|---|---|---|\n");
  for (const Variant& v : variants) {
    double ex = 0, ey = 0, exb = 0, eyb = 0;
    int n = 0, nxb = 0, nyb = 0;
    double sx = 0, sxx = 0, sxr = 0, sr = 0, sy = 0, syy = 0, syr = 0, sry = 0;
    for (const Face& f : faces) {
      auto t = truth.find(f.name);
      if (t == truth.end()) continue;
      const LandmarkFitResult r = fit_variant(v, mean, blend, f.p);
      if (std::getenv("PER_FACE") && v.pitch_sd == 0 && v.shape && v.pull_scale == 1)
        std::printf("  %s truth %.1f %.1f read %.1f %.1f jaw %.2f\n", f.name.c_str(), t->second[0], t->second[1], r.b[0], r.b[1], r.b[6]);
      const double tx = t->second[0], ty = t->second[1];
      ex += std::abs(r.b[0] - tx);
      ey += std::abs(r.b[1] - ty);
      if (std::abs(tx) > 10) { exb += std::abs(r.b[0] - tx); ++nxb; }
      if (std::abs(ty) > 15) { eyb += std::abs(r.b[1] - ty); ++nyb; }
      sx += tx; sxx += tx * tx; sxr += tx * r.b[0]; sr += r.b[0];
      sy += ty; syy += ty * ty; syr += ty * r.b[1]; sry += r.b[1];
      ++n;
    }
    const double slope_x = (sxr - sx * sr / n) / (sxx - sx * sx / n), slope_y = (syr - sy * sry / n) / (syy - sy * sy / n);
    std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %d |\n", v.name.c_str(), ex / n, exb / std::max(nxb, 1), slope_x, ey / n,
                eyb / std::max(nyb, 1), slope_y, n);
  }
  return 0;
}

// Each point's depth from rendered frames of a known turn (issue 23). A calibration on frontal
// faces fixes where a blended point lies in the image plane but not its depth, and a point at
// the wrong depth moves the wrong amount under a turn, so the fit reads a smaller (or larger)
// turn. On the frames of PERSONS (name prefixes), the start's fit is solved with the pitch and
// yaw held at the truth; each flesh point's (17–67) image residual is then taken along the way
// a depth change moves it, which gives the depth change in model units by least squares over
// the frames (mirrored pairs averaged, the inner lips met). Each row of the blend is changed by
// the minimum-norm weights over its vertices and their mesh neighbours that keep its rest (x, y)
// and its weight sum and move its depth so; repeated, since the held fit moves with the blend.
// A row may take every vertex near it, so the fitted depths are met exactly; the table's
// three-vertex rows could only fall short of them. Measured on the 292 rendered frames (4 faces, pitch
// within ±20°, yaw within ±30°), fitted on two faces, checked on the other two: the engine's pitch
// slope 0.47 → 0.52 and mean error 6.9 → 6.6° held out, but the yaw slope 0.91 → 1.12 and its
// error 3.5 → 4.4°, the video frame-0 pitch −8.3 → −10.4° (real faces read more pitched) and
// the 2D figure 2.004 → 2.021 px. Matched to the read rotations (OUT_BLEND.read): held out, the
// pitch slope 0.53 and error 6.3°, the yaw 0.95 and 3.3° (better on the renders), but the video
// frame-0 pitch −8.3 → −12.0° (median of three) and the 2D figure 2.034 px: rejected. The pitch is attenuated mostly by the pitch prior
// (slope 0.64 without it) and by σ (0.76 with σ = 0, jaw out), not by the points' depth. The
// renders' truth is independent in pose and σ, but their texture's features lie on the Candide
// surface of the photo's fit, so the depths learned here are partly Candide's own.
static int depth(const std::string& pts_path, const std::string& truth_path, const std::string& persons,
                 const std::string& out_path) {
  const Model model = read_model_file(CANDIDE_MODEL_FILE);
  const ShapeBasis mean(model, default_animation_units());
  const Eigen::Matrix3Xd V = Eigen::Map<const Eigen::Matrix3Xd>(model.mean.data(), 3, 113);
  const std::map<std::string, Eigen::Vector3d> truth = read_truth(truth_path);
  std::vector<std::string> keep;
  for (std::stringstream in(persons); in.good();) {
    std::string p;
    std::getline(in, p, ',');
    if (!p.empty()) keep.push_back(p + "_");
  }
  std::vector<std::pair<Face, Eigen::Vector3d>> frames;
  for (const Face& f : read_points(pts_path)) {
    auto t = truth.find(f.name);
    if (t != truth.end() && std::any_of(keep.begin(), keep.end(), [&](const std::string& k) { return f.name.rfind(k, 0) == 0; }))
      frames.push_back({f, t->second});
  }
  if (frames.empty()) throw InputError("no frame of " + persons + " has a truth");
  const auto nb = neighbours(model);
  const std::vector<int> unused = model.unused_vertices();
  const Eigen::VectorXd& jaw = model.animation_units[*model.find_animation_unit("AUV11")].delta;
  auto jaw_moves = [&](int v) { return jaw.segment<3>(3 * v).norm() > 1e-9; };
  // Row k of D: the minimum-norm change of blend row k over the row's vertices and their
  // neighbours, moved by the jaw as its anchor is, never the cheek vertices 27/60 (which only
  // "Cheeks z" moves), that keeps its weight sum and rest (x, y) and moves its depth by 1.
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(68, 113);
  for (int k = 17; k < 68; ++k) {
    const int a = ibug68_points()[k].v[0];
    std::vector<int> cand;
    auto consider = [&](int j) {
      if (std::find(unused.begin(), unused.end(), j) == unused.end() && j != 27 && j != 60 && jaw_moves(j) == jaw_moves(a) &&
          std::find(cand.begin(), cand.end(), j) == cand.end())
        cand.push_back(j);
    };
    for (int v : ibug68_points()[k].v) {
      consider(v);
      for (int j : nb[v]) consider(j);
    }
    Eigen::MatrixXd A(4, cand.size());
    for (size_t j = 0; j < cand.size(); ++j) A.col(j) << 1, V.col(cand[j]);
    const Eigen::VectorXd dw = A.transpose() * (A * A.transpose()).ldlt().solve(Eigen::Vector4d(0, 0, 0, 1));
    for (size_t j = 0; j < cand.size(); ++j) D(k, cand[j]) = dw[j];
  }
  Eigen::MatrixXd B = ibug68_blend_matrix(113);
  const std::vector<double>& w = ibug68_fit_weights();
  Eigen::VectorXd total = Eigen::VectorXd::Zero(68);
  for (int it = 0; it < 6; ++it) {
    Eigen::VectorXd num = Eigen::VectorXd::Zero(68), den = Eigen::VectorXd::Zero(68);
    double err = 0;
    for (const auto& [f, t] : frames) {
      const LandmarkFitResult first = fit_blended_landmarks(mean, B, f.p, &w);
      LandmarkPrior held = ibug68_start_prior(first.b[5]);
      const double noise = kIbug68PointNoise * first.b[5];
      held.pitch_pull = held.yaw_pull = noise * noise / (kIbug68HeldRotation * kIbug68HeldRotation);
      held.pitch_centre = t[0];
      held.yaw_centre = t[1];
      Eigen::VectorXd start = first.b;
      start[0] = t[0];
      start[1] = t[1];
      ShapeUnitSolve shape;
      shape.pull = ibug68_shape_pull(first.b[5]);
      const LandmarkFitResult r = fit_blended_landmarks(mean, B, f.p, &w, start, shape, held);
      ShapeBasis person = mean;
      person.set_shape_parameters(r.sigma);
      const Eigen::Matrix2Xd res = f.p - project_parameters(r.b, person) * B.transpose();
      const Eigen::Vector2d along = (project(pose_of(r.b), Eigen::Vector3d(0, 0, 1)) - project(pose_of(r.b), Eigen::Vector3d::Zero())).col(0);
      for (int k = 17; k < 68; ++k) {
        num[k] += along.dot(res.col(k));
        den[k] += along.squaredNorm();
        err += res.col(k).norm() / r.b[5];
      }
    }
    Eigen::VectorXd dz = Eigen::VectorXd::Zero(68);
    for (int k = 17; k < 68; ++k) dz[k] = 0.5 * (num[k] / den[k] + num[kMirror[k]] / den[kMirror[k]]);
    for (auto [up, low] : {std::pair{61, 67}, {62, 66}, {63, 65}}) dz[up] = dz[low] = 0.5 * (dz[up] + dz[low]);
    // A depth shared by every point moves the image as a translation does, so only the points'
    // depths relative to one another are seen: their mean change is kept 0.
    dz.segment(17, 51).array() -= dz.segment(17, 51).mean();
    B += dz.asDiagonal() * D;
    total += dz;
    std::printf("iteration %d: frames %zu, mean point residual %.4f model units, mean |Δz| %.4f\n", it, frames.size(),
                err / frames.size() / 51, dz.cwiseAbs().sum() / 51);
  }
  // Then the depths that make the engine's start read the known rotations themselves: Gauss–Newton
  // on the read pitch and yaw errors (degrees) over one depth per point group (mirrored pairs, the
  // meeting inner lips), the Jacobian by finite differences, the mean depth change kept 0.
  std::vector<int> group(68);
  std::iota(group.begin(), group.end(), 0);
  for (int pass = 0; pass < 3; ++pass)
    for (int k = 17; k < 68; ++k) {
      group[k] = group[kMirror[k]] = std::min(group[k], group[kMirror[k]]);
      for (auto [up, low] : {std::pair{61, 67}, {62, 66}, {63, 65}}) group[up] = group[low] = std::min(group[up], group[low]);
    }
  std::vector<int> reps;
  for (int k = 17; k < 68; ++k)
    if (group[k] == k) reps.push_back(k);
  auto errors = [&](const Eigen::MatrixXd& blend) {
    Eigen::VectorXd e(2 * frames.size());
    for (size_t i = 0; i < frames.size(); ++i) {
      const LandmarkFitResult r = fit_ibug68(mean, blend, frames[i].first.p, true);
      e[2 * i] = r.b[0] - frames[i].second[0];
      e[2 * i + 1] = r.b[1] - frames[i].second[1];
    }
    return e;
  };
  auto moved = [&](const Eigen::VectorXd& g) {
    Eigen::VectorXd dz = Eigen::VectorXd::Zero(68);
    for (int k = 17; k < 68; ++k) dz[k] = g[std::find(reps.begin(), reps.end(), group[k]) - reps.begin()];
    dz.segment(17, 51).array() -= dz.segment(17, 51).mean();
    return dz;
  };
  const Eigen::MatrixXd held_blend = B;
  Eigen::VectorXd g = Eigen::VectorXd::Zero(reps.size());
  Eigen::VectorXd e = errors(B);
  for (int it = 0; it < 4; ++it) {
    const double h = 0.005;
    Eigen::MatrixXd J(e.size(), reps.size());
    for (size_t j = 0; j < reps.size(); ++j) {
      Eigen::VectorXd gh = g;
      gh[j] += h;
      J.col(j) = (errors(held_blend + moved(gh).asDiagonal() * D) - e) / h;
    }
    const Eigen::MatrixXd H = J.transpose() * J;
    bool better = false;
    for (double damping = 0.1; damping < 1e4 && !better; damping *= 10) {
      const Eigen::VectorXd step =
          -(H + damping * H.diagonal().mean() * Eigen::MatrixXd::Identity(H.rows(), H.cols())).ldlt().solve(J.transpose() * e);
      const Eigen::VectorXd e_new = errors(held_blend + moved(g + step).asDiagonal() * D);
      std::printf("read iteration %d, damping %g: mean |error| %.2f° → %.2f°\n", it, damping, e.cwiseAbs().mean(), e_new.cwiseAbs().mean());
      if (e_new.squaredNorm() < e.squaredNorm()) {
        g += step;
        e = e_new;
        better = true;
      }
    }
    if (!better) break;
  }
  const Eigen::MatrixXd read_blend = held_blend + moved(g).asDiagonal() * D;
  total += moved(g);
  std::ofstream read_out(out_path + ".read");
  read_out.precision(10);
  for (int k = 0; k < 68; ++k)
    for (int i = 0; i < 113; ++i) read_out << read_blend(k, i) << (i + 1 < 113 ? ' ' : '\n');
  std::printf("| point | what | Δz (model units, the model's z) |\n|---|---|---|\n");
  for (int k = 17; k < 68; ++k) std::printf("| %d | %s | %+.3f |\n", k, ibug68_points()[k].what, total[k]);
  std::ofstream out(out_path);
  out.precision(10);
  for (int k = 0; k < 68; ++k)
    for (int i = 0; i < 113; ++i) out << B(k, i) << (i + 1 < 113 ? ' ' : '\n');
  return 0;
}

// The start as the engine runs it (fit_ibug68, σ fitted) on every face of PTS: the mean
// distance of its 68 mapped points to dlib's, in pixels and in outer-eye-corner distances,
// with its pitch and jaw drop: the 2D figure that must not get worse.
static int twod(const std::string& pts_path, const char* blend_path) {
  const Model model = read_model_file(CANDIDE_MODEL_FILE);
  const ShapeBasis mean(model, default_animation_units());
  const Eigen::MatrixXd blend = read_blend(blend_path);
  std::vector<double> px, rel, pitch, abs_pitch, jaw;
  int beyond = 0, bound = 0;
  for (const Face& f : read_points(pts_path)) {
    const LandmarkFitResult r = fit_ibug68(mean, blend, f.p, true);
    ShapeBasis person = mean;
    person.set_shape_parameters(r.sigma);
    const Eigen::VectorXd d = (project_parameters(r.b, person) * blend.transpose() - f.p).colwise().norm().transpose();
    const Result e = evaluate(mean, blend, f.p, r);
    px.push_back(d.mean());
    rel.push_back(d.mean() / outer_eye_corner_distance(f.p));
    pitch.push_back(r.b[0]);
    abs_pitch.push_back(std::abs(r.b[0]));
    jaw.push_back(r.b[6]);
    beyond += std::abs(r.b[0]) > 12;
    bound += e.at_bound > 0;
    if (std::getenv("PER_FACE"))
      std::printf("  %-28s pitch %6.1f yaw %6.1f jaw %5.2f 2D %.4f %s\n", f.name.c_str(), r.b[0], r.b[1], r.b[6], rel.back(),
                  e.bound_names.c_str());
  }
  auto mean_of = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); };
  std::printf("faces %zu: mean distance %.3f px (median %.3f), %.4f of the outer-eye-corner distance; pitch median %.1f° "
              "(|pitch| %.1f°), beyond ±12° %d, a unit on its bound %d; jaw drop median %.2f\n",
              px.size(), mean_of(px), median(px), mean_of(rel), median(pitch), median(abs_pitch), beyond, bound, median(jaw));
  return 0;
}

// σ from several frames (fit_shape_to_frames, as track/video_shape_start does it) on the
// faces of PTS taken as frames of one person: frame 0's pitch, jaw drop and the units held
// on a bound, with and without the start's prior on every frame.
static int frames(const std::string& pts_path) {
  const Model model = read_model_file(CANDIDE_MODEL_FILE);
  ShapeBasis mean(model, default_animation_units());
  mean.set_shape_parameters(Eigen::VectorXd::Zero(model.shape_units.size()));
  std::vector<LandmarkFrame> lf;
  double scale = 0;
  for (const Face& f : read_points(pts_path)) {
    LandmarkFrame l;
    l.points = f.p;
    l.weights = ibug68_fit_weights();
    l.start = fit_ibug68(mean, f.p, false).b;
    scale += (*l.start)[5];
    lf.push_back(l);
  }
  scale /= lf.size();
  for (int with_prior = 0; with_prior < 2; ++with_prior) {
    ShapeFitSettings s;
    s.blend = ibug68_blend_matrix(113);
    s.prior = Eigen::VectorXd::Zero(model.shape_units.size());
    s.pull = ibug68_shape_pull(scale);
    if (with_prior) s.frame_prior = ibug68_start_prior(scale);
    const ShapeFitResult r = fit_shape_to_frames(mean, lf, s);
    std::vector<double> pitch;
    for (const auto& b : r.b) pitch.push_back(b[0]);
    std::printf("%s: frames %zu, frame 0 pitch %.1f° jaw %.2f, median pitch %.1f°, σ units on a bound %zu, rms %.2f px\n",
                with_prior ? "with the start's prior on every frame" : "without a frame prior", lf.size(), r.b[0][0], r.b[0][6],
                median(pitch), r.units_at_bound.size(), r.rms);
  }
  return 0;
}


// A sequence's truth from candide synth's truth.csv, one row a frame: rx ry rz, the jaw drop and
// the 113 projected vertices.
struct FrameTruth {
  Eigen::Vector3d rotation;
  double jaw = 0;
  Eigen::Matrix2Xd vertices;
};
static std::vector<FrameTruth> read_truth_rows(const std::string& path) {
  std::ifstream in(path);
  auto split = [](const std::string& l) {
    std::vector<std::string> v;
    std::stringstream s(l);
    for (std::string c; std::getline(s, c, ',');) v.push_back(c);
    return v;
  };
  std::string line;
  std::vector<FrameTruth> out;
  if (!std::getline(in, line)) return out;
  const std::vector<std::string> h = split(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> r = split(line);
    std::map<std::string, double> at;
    for (size_t i = 0; i < h.size() && i < r.size(); ++i) at[h[i]] = r[i].empty() ? NAN : std::atof(r[i].c_str());
    FrameTruth t;
    t.rotation = {at["rx"], at["ry"], at["rz"]};
    t.jaw = at["AUV11"];
    t.vertices.resize(2, 113);
    for (int i = 0; i < 113; ++i) t.vertices.col(i) << at["x" + std::to_string(i)], at["y" + std::to_string(i)];
    out.push_back(t);
  }
  return out;
}

// The mean vertex distance over the eye-centre distance (tests/bench/detect_start_figures.py).
static double vertex_error(const Eigen::Matrix2Xd& fit, const Eigen::Matrix2Xd& truth) {
  auto centre = [&](std::initializer_list<int> idx) {
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int i : idx) c += truth.col(i) / idx.size();
    return c;
  };
  const double d = (centre({53, 98, 106, 56, 108, 100}) - centre({23, 105, 97, 20, 99, 107})).norm();
  return (fit - truth).colwise().norm().mean() / d;
}

// A start from several frames of one sequence: the faces (frame numbers `index`, one-frame fits
// `one`, under the mean shape) from which frames are chosen after the start `s`, within
// `lookahead` frames: `K` evenly spread (track/video_shape_start's shape_sample_frames), or by
// view, each next frame the one whose one-frame pitch and yaw lie farthest from those chosen.
struct Sequence {
  std::vector<Face> faces;
  std::vector<int> index;
  std::vector<Eigen::VectorXd> one;
};
static std::vector<int> chosen_frames(const Sequence& q, int s, int K, int lookahead, bool by_view) {
  std::vector<int> cand;
  for (size_t i = s; i < q.faces.size(); ++i)
    if (q.index[i] - q.index[s] <= lookahead) cand.push_back(i);
  std::vector<int> out{s};
  while (int(out.size()) < K) {
    int best = -1;
    double score = -1e18;
    for (int i : cand) {
      if (std::find(out.begin(), out.end(), i) != out.end()) continue;
      double sc;
      if (by_view) {
        sc = 1e18;
        for (int j : out) sc = std::min(sc, std::hypot(q.one[i][0] - q.one[j][0], q.one[i][1] - q.one[j][1]));
      } else {
        const double want = q.index[s] + std::lround(double(out.size()) * lookahead / (K - 1));
        sc = -std::abs(q.index[i] - want);
      }
      if (sc > score) { score = sc; best = i; }
    }
    if (best < 0) break;
    out.push_back(best);
  }
  return out;
}
// The joint fit over `chosen` (fit_shape_to_frames as shape_from_first_frames calls it), each
// frame under the start's prior (`prior` 0), its AU prior alone (1) or none (2); the first
// frame's b and σ.
static std::pair<Eigen::VectorXd, Eigen::VectorXd> joint_start(const ShapeBasis& mean, const Sequence& q,
                                                               const std::vector<int>& chosen, int prior) {
  std::vector<LandmarkFrame> lf;
  double scale = 0;
  for (int i : chosen) {
    LandmarkFrame l;
    l.points = q.faces[i].p;
    l.weights = ibug68_rotation_weights();
    l.start = q.one[i];
    scale += q.one[i][5] / chosen.size();
    lf.push_back(l);
  }
  ShapeFitSettings st;
  st.blend = ibug68_blend_matrix(113);
  st.prior = Eigen::VectorXd::Zero(mean.model().shape_units.size());
  st.pull = ibug68_shape_pull(scale);
  st.frame_prior = ibug68_start_prior(scale);
  if (prior == 1) st.frame_prior->pitch_pull = 0;
  if (prior == 2) st.frame_prior.reset();
  const ShapeFitResult r = fit_shape_to_frames(mean, lf, st);
  return {r.b.front(), r.sigma};
}
static Sequence read_sequence(const ShapeBasis& mean, const std::string& pts_path) {
  Sequence q;
  q.faces = read_points(pts_path);
  for (const Face& f : q.faces) {
    q.index.push_back(std::stoi(f.name.substr(f.name.rfind('@') + 1)));
    q.one.push_back(fit_ibug68(mean, f.p, false).b);
  }
  if (q.faces.empty()) throw InputError("no faces in " + pts_path);
  return q;
}
static int env_int(const char* name, int fallback) { return std::getenv(name) ? std::atoi(std::getenv(name)) : fallback; }
static const char* const kPriorNames[] = {"start prior", "AU prior only", "no frame prior"};

// σ from several frames of one sequence (PTS: its faces named NAME@FRAME, the first the
// start), K (env, default 5) frames chosen within LOOKAHEAD (default 50) frames evenly or by
// view; the start frame's pitch, yaw, jaw drop and, with the sequence's truth.csv, the errors
// against it. The joint fit's own b0, and b0 refitted by fit_ibug68 under the joint σ.
// Measured (tests/bench/view_choice_starts.py, K 5 within 50 frames): choosing the frames by view
// reads frame 0 as the even spread does (videos' pitch −5.9/−5.3/−7.2° against −5.8/−5.5/−7.5°,
// one frame −8.0/−8.3/−8.4°; independent truth worst rotation median 4.5° both, one frame 3.3°),
// and without the pitch prior on each frame the views read the upright videos −10 to −12°: the
// views do not say the face is upright, the prior does. The videos' heads turn by 3–7° of yaw in
// their first 2 s and ±15° only by 20 s; choosing over 500 frames reads no better either.
// With IDEAL=1 (the mapping's blend of the true vertices, 1 px noise) the same joint fit without
// the pitch prior reads frame 0 within 1.9° on all 12 sequences (one frame: 5.8°), so the views
// do resolve σ against the pitch when the points sit where the mapping puts them: on dlib's
// points the correspondence's bias, not one view's σ–pitch trade, is what is left.
static int views(const std::string& pts_path, const char* truth_path) {
  const Model model = read_model_file(CANDIDE_MODEL_FILE);
  ShapeBasis mean(model, default_animation_units());
  mean.set_shape_parameters(Eigen::VectorXd::Zero(model.shape_units.size()));
  Sequence q = read_sequence(mean, pts_path);
  const std::vector<FrameTruth> rows = truth_path ? read_truth_rows(truth_path) : std::vector<FrameTruth>{};
  const std::optional<FrameTruth> truth = rows.empty() ? std::nullopt : std::optional<FrameTruth>(rows.front());
  // IDEAL=NOISE: each face's points replaced by the mapping's blend of the true vertices, with
  // Gaussian noise of NOISE pixels: points exactly where the mapping puts them, as a control.
  if (const char* ideal = std::getenv("IDEAL"); ideal && !rows.empty()) {
    cv::RNG rng(1);
    const Eigen::MatrixXd blend = ibug68_blend_matrix(113);
    for (size_t i = 0; i < q.faces.size(); ++i) {
      q.faces[i].p = rows.at(q.index[i]).vertices * blend.transpose();
      for (int k = 0; k < 68; ++k) q.faces[i].p.col(k) += Eigen::Vector2d(rng.gaussian(1), rng.gaussian(1)) * std::atof(ideal);
      q.one[i] = fit_ibug68(mean, q.faces[i].p, false).b;
    }
  }
  const int lookahead = env_int("LOOKAHEAD", 50), K = env_int("K", 5);
  double plo = 1e9, phi = -1e9, ylo = 1e9, yhi = -1e9;
  for (size_t i = 0; i < q.faces.size(); ++i) {
    if (q.index[i] - q.index[0] > lookahead) continue;
    plo = std::min(plo, q.one[i][0]); phi = std::max(phi, q.one[i][0]);
    ylo = std::min(ylo, q.one[i][1]); yhi = std::max(yhi, q.one[i][1]);
    if (std::getenv("PER_FACE")) std::printf("    frame %d one-frame pitch %.1f yaw %.1f jaw %.2f\n", q.index[i], q.one[i][0], q.one[i][1], q.one[i][6]);
  }
  std::printf("%s: one-frame pitch %.1f..%.1f, yaw %.1f..%.1f over %d frames\n", pts_path.c_str(), plo, phi, ylo, yhi, lookahead);
  auto report = [&](const std::string& name, const Eigen::VectorXd& b, const Eigen::VectorXd& sigma) {
    std::printf("  %-34s pitch %6.1f yaw %6.1f jaw %5.2f", name.c_str(), b[0], b[1], b[6]);
    if (truth) {
      ShapeBasis person = mean;
      person.set_shape_parameters(sigma);
      std::printf("  Δrx %6.1f Δry %5.1f Δrz %5.1f  vert %.3f", b[0] - truth->rotation[0], b[1] - truth->rotation[1],
                  b[2] - truth->rotation[2], vertex_error(project_parameters(b, person), truth->vertices));
    }
    std::printf("\n");
  };
  const LandmarkFitResult start = fit_ibug68(mean, q.faces[0].p, true);
  report("one frame (the start)", start.b, start.sigma);
  for (bool by_view : {false, true}) {
    const std::vector<int> chosen = chosen_frames(q, 0, K, lookahead, by_view);
    std::string frames;
    for (int i : chosen) frames += " " + std::to_string(q.index[i]);
    std::printf("  %s frames:%s\n", by_view ? "spread" : "even", frames.c_str());
    for (int prior = 0; prior < 3; ++prior) {
      const auto [b0, sigma] = joint_start(mean, q, chosen, prior);
      report(std::string(kPriorNames[prior]) + ", joint b0", b0, sigma);
      ShapeBasis person = mean;
      person.set_shape_parameters(sigma);
      report(std::string(kPriorNames[prior]) + ", b0 refit", fit_ibug68(person, q.faces[0].p, false).b, sigma);
    }
  }
  return 0;
}

// The 2D figure of the starts made from several frames: starts at every STEP-th face of PTS
// (COUNT of them), each the K-frame joint fit (start prior) over the LOOKAHEAD frames after it,
// evenly or by view, against the one-frame start: the mean distance of the start frame's 68
// mapped points to dlib's, in pixels; also with the start frame refitted by fit_ibug68 under the
// joint σ (the jaw contour then counts, as in the one-frame start).
static int views_twod(const std::string& pts_path, int step, int count) {
  const Model model = read_model_file(CANDIDE_MODEL_FILE);
  ShapeBasis mean(model, default_animation_units());
  mean.set_shape_parameters(Eigen::VectorXd::Zero(model.shape_units.size()));
  const Eigen::MatrixXd blend = ibug68_blend_matrix(113);
  const Sequence q = read_sequence(mean, pts_path);
  const int lookahead = env_int("LOOKAHEAD", 50), K = env_int("K", 5);
  double d[5] = {0, 0, 0, 0, 0};
  int n = 0;
  auto distance = [&](const Eigen::VectorXd& b, const Eigen::VectorXd& sigma, const Eigen::Matrix2Xd& p) {
    ShapeBasis person = mean;
    person.set_shape_parameters(sigma);
    return (project_parameters(b, person) * blend.transpose() - p).colwise().norm().mean();
  };
  for (int s = 0; n < count && s < int(q.faces.size()); s += step, ++n) {
    const LandmarkFitResult one = fit_ibug68(mean, q.faces[s].p, true);
    d[0] += distance(one.b, one.sigma, q.faces[s].p);
    for (int by_view = 0; by_view < 2; ++by_view) {
      const auto [b0, sigma] = joint_start(mean, q, chosen_frames(q, s, K, lookahead, by_view), 0);
      d[1 + by_view] += distance(b0, sigma, q.faces[s].p);
      ShapeBasis person = mean;
      person.set_shape_parameters(sigma);
      d[3 + by_view] += distance(fit_ibug68(person, q.faces[s].p, false).b, sigma, q.faces[s].p);
    }
  }
  std::printf("%s, %d starts: 68 mapped points to dlib's, one frame %.3f px; %d frames even %.3f px, by view %.3f px; "
              "b0 refitted under their σ: even %.3f px, by view %.3f px\n",
              pts_path.c_str(), n, d[0] / n, K, d[1] / n, d[2] / n, d[3] / n, d[4] / n);
  return 0;
}

// What each extra frame of a σ over several frames costs, in CPU ms per frame over the first N
// frames of VIDEO: decoding them in order, dlib's HOG detection and the shape predictor, the
// predictor alone in the box of the previous frame's points (face_box_around), and the one-frame
// fit (mean shape, no σ) that gives the frame's pitch and yaw.
static int cost(const std::string& video, int n) {
  const Model model = read_model_file(CANDIDE_MODEL_FILE);
  ShapeBasis mean(model, default_animation_units());
  mean.set_shape_parameters(Eigen::VectorXd::Zero(model.shape_units.size()));
  const LandmarkDetector& det = shared_landmark_detector();
  auto src = open_frame_source(video);
  auto cpu_ms = [] { return 1000.0 * std::clock() / CLOCKS_PER_SEC; };
  std::vector<cv::Mat> frames(n);
  double t = cpu_ms();
  for (int f = 0; f < n; ++f) src->read(f, frames[f]);
  const double decode = (cpu_ms() - t) / n;
  t = cpu_ms();
  std::vector<Eigen::Matrix2Xd> hog;
  for (int f = 0; f < n; ++f) hog.push_back(det.detect(frames[f])->points);
  const double detect = (cpu_ms() - t) / n;
  t = cpu_ms();
  Eigen::Matrix2Xd p = hog[0];
  double moved = 0;
  for (int f = 1; f < n; ++f) {
    p = det.landmarks_in(frames[f], face_box_around(p));
    moved += (p - hog[f]).colwise().norm().mean() / outer_eye_corner_distance(hog[f]) / (n - 1);
  }
  const double predictor = (cpu_ms() - t) / (n - 1);
  t = cpu_ms();
  for (int f = 0; f < n; ++f) fit_ibug68(mean, hog[f], false);
  const double fit = (cpu_ms() - t) / n;
  std::printf("%s, %d frames: decode %.2f ms, HOG + predictor %.2f ms, predictor in the moved box %.2f ms (points %.4f eye "
              "distances from the HOG box's), one-frame fit %.2f ms\n", video.c_str(), n, decode, detect, predictor, moved, fit);
  return 0;
}

int main(int argc, char** argv) {
  try {
    if (argc == 5 && std::string(argv[1]) == "views2d") return views_twod(argv[2], std::atoi(argv[3]), std::atoi(argv[4]));
    if (argc == 4 && std::string(argv[1]) == "cost") return cost(argv[2], std::atoi(argv[3]));
    if ((argc == 3 || argc == 4) && std::string(argv[1]) == "views") return views(argv[2], argc == 4 ? argv[3] : nullptr);
    if (argc == 3 && std::string(argv[1]) == "frames") return frames(argv[2]);
    if ((argc == 3 || argc == 4) && std::string(argv[1]) == "twod") return twod(argv[2], argc == 4 ? argv[3] : nullptr);
    if (argc == 6 && std::string(argv[1]) == "depth") return depth(argv[2], argv[3], argv[4], argv[5]);
    if ((argc == 4 || argc == 5) && std::string(argv[1]) == "turned") return turned(argv[2], argv[3], argc == 5 ? argv[4] : nullptr);
    if ((argc == 3 || argc == 4) && std::string(argv[1]) == "cues") return cues(argv[2], argc == 4 ? argv[3] : nullptr);
    if (argc == 3 && std::string(argv[1]) == "proportions") return proportions_table(argv[2]);
    if (argc >= 3 && std::string(argv[1]) == "sheet") return sheet(argv[2], argc - 3, argv + 3);
    if (argc >= 4 && std::string(argv[1]) == "show") return show(argv[2], argv[3], argc > 5 ? argv[4] : nullptr, argc > 5 ? argv[5] : nullptr);
    if (argc >= 3 && std::string(argv[1]) == "detect") return detect(argv[2], argc - 3, argv + 3);
    if (argc == 3 && std::string(argv[1]) == "predictor_mean") return predictor_mean(argv[2]);
    if (argc >= 6 && std::string(argv[1]) == "degrade")
      return degrade(argv[2], std::atof(argv[3]), std::atof(argv[4]), std::atoi(argv[5]), argc - 6, argv + 6);
    if ((argc == 3 || argc == 4) && std::string(argv[1]) == "stages") return stages(argv[2], argc == 4 ? argv[3] : nullptr);
    if (argc == 4 && std::string(argv[1]) == "calibrate") return calibrate(argv[2], argv[3]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "usage: see the file\n");
  return 2;
}
