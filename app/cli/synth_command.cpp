// `candide synth`: a synthetic sequence with ground truth (the paper's Figure 6 set-up). The
// textured model, its texture the photo FACE where FIT.json places the mesh on it, is
// rendered along a known trajectory (engine/candide/synth/motion_profile) over a background, by the
// GL scene renderer headless on OSMesa (the same textured-model draw `candide render` and
// the GUI use; --renderer cpu takes the CPU z-buffer renderer instead). Writes
// DIR/frames/*.png, DIR/truth.csv and DIR/synth.json (engine/candide/synth/synthetic_sequence.h).
// With --truth-pose the fit only textures the mesh, and frame 0's truth is placed on its own
// (engine/candide/synth/independent_truth.h); --truth-au-schedule changes the expression at set
// frames (synth/au_schedule.h); --occlude and --black-frames put a box over the lower face or
// black out spans of frames (synth/span_degradation.h, which says what the truth means there).
// Everything is drawn from --seed and --truth-shape: the same command makes the same frames.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "candide/io/output_guard.h"
#include "candide/adapt/ibug68_start.h"
#include "candide/geometry/fit.h"
#include "candide/io/codecs_module.h"
#include "candide/io/fit_json.h"
#include "candide/io/wfm_reader.h"
#include "candide/render/osmesa_context.h"
#include "candide/render/scene_renderer.h"
#include "candide/synth/independent_truth.h"
#include "candide/synth/synthetic_sequence.h"
#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide::cli {

namespace {

// The face drawn by SceneRenderer::draw_textured_model into an off-screen target. The
// photo is uploaded once; a frame is one background upload, one draw and one read-back.
class GlFaceRenderer final : public FaceRenderer {
 public:
  GlFaceRenderer(const Model& model, const cv::Mat& photo, Eigen::Matrix2Xd photo_points)
      : scene_(model), photo_points_(std::move(photo_points)) {
    photo_texture_.upload(photo);
    description_ = "GL scene renderer (engine/candide/render/scene_renderer) on OSMesa: " + context_.describe();
  }
  void render(const Eigen::Matrix2Xd& target_points, const Eigen::VectorXd& depth, const cv::Mat& background,
              cv::Mat& out) override {
    scene_.begin_frame(background.size());
    scene_.draw_frame(background);
    scene_.draw_textured_model(photo_texture_, photo_points_, target_points, depth);
    scene_.read_back(out);
  }
  std::string description() const override { return description_; }

 private:
  OsmesaContext context_;  // first: everything below needs it current
  SceneRenderer scene_;
  GlTexture photo_texture_;
  Eigen::Matrix2Xd photo_points_;
  std::string description_;
};

cv::Mat read_colour_image(const std::string& path, const char* what) {
  std::error_code ec;
  // Checked first, so OpenCV does not print its own warning about a missing file.
  if (std::filesystem::is_directory(path, ec))
    throw InputError(std::string("The ") + what + " '" + path + "' is a folder, not an image file.");
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(std::string("The ") + what + " '" + path + "' does not exist.");
  const cv::Mat image = codecs_module().read_image(path, cv::IMREAD_COLOR);
  if (image.empty()) throw InputError(std::string("Cannot read the ") + what + " '" + path + "' (missing, or not an image).");
  return image;
}

// A person's σ for a synthetic sequence: every unit non-zero, |σ_j| in [0.05, 0.3], the sign
// random too; the range of faces the Candide units describe without folding the mesh.
Eigen::VectorXd random_shape(const Model& model, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> size(0.05, 0.3);
  std::bernoulli_distribution sign(0.5);
  Eigen::VectorXd sigma(static_cast<Eigen::Index>(model.shape_units.size()));
  for (Eigen::Index j = 0; j < sigma.size(); ++j) {
    const double v = size(rng);
    sigma[j] = sign(rng) ? v : -v;
  }
  return sigma;
}

// One sentence for a fit that reads as JSON but does not suit the model or the photo.
[[noreturn]] void unusable_fit(const std::string& path, const std::string& why) {
  std::string reason = why;
  if (!reason.empty()) reason[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(reason[0])));
  if (!reason.empty() && reason.back() == '.') reason.pop_back();
  throw InputError("The fit '" + path + "' cannot start a sequence: " + reason + ".");
}

double non_negative(double v, const char* option) {
  if (!std::isfinite(v) || v < 0) throw InputError(std::string(option) + " must be a number ≥ 0.");
  return v;
}

struct SynthOptions {
  std::string image, fit, background, output, model, motion = "smooth", renderer = "gl", units;
  std::string truth_pose, truth_au, rotation_range, au_schedule, black_frames, occlude;
  int frames = 250;
  uint64_t seed = 1;
  unsigned shape_seed = 0;
  uint64_t truth_shape = 1;
  bool truth_shape_given = false;
  double noise = 0, blur = 0, lighting = 0;
};

// A comma-separated list of numbers, each checked; `what` names the option in the sentence.
std::vector<double> numbers(const std::string& text, size_t count, const std::string& what) {
  std::vector<double> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto v = parse_double(trim(item));
    if (!v) throw InputError(what + " '" + text + "' is not " + std::to_string(count) + " comma-separated numbers.");
    out.push_back(*v);
  }
  if (out.size() != count || (!text.empty() && text.back() == ','))
    throw InputError(what + " '" + text + "' is not " + std::to_string(count) + " comma-separated numbers.");
  return out;
}

// --truth-pose upright | PITCH,YAW, --truth-au CODE=V,… and --truth-shape as the truth's
// placement; without --truth-pose, none (frame 0 is the photo's fit).
std::optional<IndependentTruth> independent_truth(const SynthOptions& o) {
  if (o.truth_pose.empty()) {
    if (!o.truth_au.empty() || o.truth_shape_given || !o.au_schedule.empty())
      throw InputError("--truth-au, --truth-au-schedule and --truth-shape place an independent truth: give --truth-pose "
                       "with them.");
    return std::nullopt;
  }
  if (o.shape_seed != 0)
    throw InputError("--random-shape draws σ for a sequence that starts at the photo's fit; with --truth-pose, "
                     "σ comes from --truth-shape.");
  IndependentTruth t;
  t.shape_seed = o.truth_shape;
  if (o.truth_pose != "upright") {
    const std::vector<double> py = numbers(o.truth_pose, 2, "--truth-pose (upright, or PITCH,YAW in degrees)");
    for (double v : py)
      if (std::abs(v) > 25)
        throw InputError("--truth-pose '" + o.truth_pose + "' sets a pitch or yaw beyond ±25°; the motion (--rotation-range) "
                         "turns the head further.");
    t.pitch = py[0];
    t.yaw = py[1];
  }
  std::stringstream in(o.truth_au);
  for (std::string item; std::getline(in, item, ',');) {
    const size_t eq = item.find('=');
    const auto v = eq == std::string::npos ? std::nullopt : parse_double(trim(item.substr(eq + 1)));
    if (!v) throw InputError("--truth-au '" + o.truth_au + "' is not a list of UNIT=VALUE (e.g. AUV11=0.3).");
    t.au[std::string(trim(item.substr(0, eq)))] = *v;
  }
  return t;
}

// The options as the sequence's settings, each checked with one sentence naming it.
SynthSettings synth_settings(const SynthOptions& o) {
  SynthSettings s;
  s.image = o.image;
  s.fit = o.fit;
  s.background = o.background;
  s.seed = o.seed;
  s.motion = motion_kind_from_string(o.motion);
  if (!o.rotation_range.empty()) {
    const std::vector<double> half = numbers(o.rotation_range, 3, "--rotation-range (PITCH,YAW,ROLL half ranges in degrees)");
    for (double v : half)
      if (v < 0 || v > 90) throw InputError("--rotation-range '" + o.rotation_range + "' wants half ranges from 0 to 90°.");
    s.rotation.half = Eigen::Vector3d(half[0], half[1], half[2]);
  }
  if (!o.truth_pose.empty()) s.rotation.centre = Eigen::Vector3d::Zero();  // the upright head (independent_truth.h)
  if (o.frames < 1 || o.frames > 1000000)
    throw InputError("--frames " + std::to_string(o.frames) + " is not a frame count from 1 to 1000000.");
  s.frames = o.frames;
  if (!o.black_frames.empty()) s.spans.black = parse_frame_spans(o.black_frames, "--black-frames", o.frames);
  if (!o.occlude.empty()) s.spans.occluded = parse_frame_spans(o.occlude, "--occlude", o.frames);
  if (!o.au_schedule.empty()) s.au_schedule = parse_au_schedule(o.au_schedule, o.frames);
  if (o.renderer != "gl" && o.renderer != "cpu") throw InputError("--renderer '" + o.renderer + "' is not a renderer (gl, cpu).");
  s.degradation.noise_sigma = non_negative(o.noise, "--noise");
  s.degradation.blur_sigma = non_negative(o.blur, "--blur");
  // OpenCV sizes the kernel from σ; past a few hundred pixels it no longer fits an int.
  if (s.degradation.blur_sigma > 100) throw InputError("--blur must be a sigma from 0 to 100 pixels.");
  s.degradation.lighting_amplitude = non_negative(o.lighting, "--lighting");
  if (s.degradation.lighting_amplitude >= 1)
    throw InputError("--lighting must be below 1, or the gain 1 + A·sin would turn the frame black.");
  return s;
}

struct SequenceStart {
  Eigen::VectorXd b;             // frame 0, under the sequence's σ
  Eigen::Matrix2Xd photo_points;  // where the texture is taken from the photo
};

// Frame 0's b from the photo's fit, σ set in `basis` (the fit's, or drawn with
// --random-shape), or with `truth` placed on its own (σ from the prior), and the mesh on the
// photo the texture comes from; a fit whose AUs leave their ranges under the motion, or that
// puts most of the mesh outside the photo, cannot start a sequence.
SequenceStart sequence_start(const SynthOptions& o, const Fit& fit, const cv::Mat& photo, MotionKind motion,
                             const std::optional<IndependentTruth>& truth, ShapeBasis& basis) {
  const Model& model = basis.model();
  SequenceStart start;
  // The texture is the photo under its own fit (the fit's σ: where the photo's eyes, nose
  // and mouth are); the sequence's person is drawn with `basis`' σ. With --random-shape the
  // two differ, and the drawn face takes the random proportions: its eye-corner vertex
  // carries the photo's eye corner wherever the random σ puts it, so what a frame shows is
  // what its truth says. (Texturing from the random-σ mesh instead would give frame 0 the
  // photo's own face under a truth that no image shows.)
  try {
    ShapeBasis photo_basis = basis;
    photo_basis.set_shape_parameters(shape_parameters_of(fit, model));
    start.photo_points = project_parameters(fit_to_parameters(fit, photo_basis), photo_basis);
    if (!truth) {
      basis.set_shape_parameters(o.shape_seed ? random_shape(model, o.shape_seed) : shape_parameters_of(fit, model));
      start.b = fit_to_parameters(fit, basis);
      (void)motion_ranges(motion, start.b, basis, photo.size());  // the AUs must lie in their ranges
    }
  } catch (const InputError& e) {
    unusable_fit(o.fit, e.what());
  }
  if (truth) {  // the fit's pose, AUs and σ texture the mesh; the truth is placed on its own
    basis.set_shape_parameters(prior_shape(model, truth->shape_seed));
    start.b = independent_truth_start(*truth, fit.pose, basis);
  }
  const Eigen::Matrix2Xd& photo_points = start.photo_points;
  int inside = 0;
  for (int i = 0; i < photo_points.cols(); ++i)
    inside += photo_points(0, i) >= 0 && photo_points(0, i) < photo.cols && photo_points(1, i) >= 0 &&
              photo_points(1, i) < photo.rows;
  if (2 * inside < photo_points.cols()) unusable_fit(o.fit, "it puts most of the mesh outside the image '" + o.image + "'");
  return start;
}

// How frame 0's truth was placed, for synth.json.
nlohmann::json truth_placement_json(const std::optional<IndependentTruth>& truth) {
  nlohmann::json j = nlohmann::json::object();
  if (!truth) {
    j["truth_placement"] = "the photo's fit (its pose and AUs; σ the fit's or --random-shape's)";
    return j;
  }
  nlohmann::json au = nlohmann::json::object();
  for (const auto& [unit, value] : truth->au) au[unit] = value;
  j["truth_placement"] = {
      {"how", "independent of the fit (engine/candide/synth/independent_truth.h): the fit only textures the mesh"},
      {"pitch", truth->pitch},
      {"yaw", truth->yaw},
      {"roll", 0.0},
      {"au", au},
      {"other_au", 0.0},
      {"shape_seed", truth->shape_seed},
      {"shape_prior_spread", kShapeUnitSpread},
      {"place_and_size", "the fit's tx, ty and scale"}};
  return j;
}

// --background at the photo's size, or the photo heavily blurred.
cv::Mat sequence_background(const SynthOptions& o, const cv::Mat& photo) {
  if (o.background.empty()) return blurred_background(photo);
  cv::Mat background = read_colour_image(o.background, "background image");
  if (background.size() != photo.size()) cv::resize(background, background, photo.size(), 0, 0, cv::INTER_AREA);
  return background;
}

// The face renderer --renderer names, its texture the photo at `photo_points`.
std::unique_ptr<FaceRenderer> face_renderer(const std::string& name, const Model& model, const cv::Mat& photo,
                                            const Eigen::Matrix2Xd& photo_points) {
  if (name == "cpu") return std::make_unique<CpuFaceRenderer>(model, photo, photo_points);
  try {
    pin_deterministic_gl_driver();  // the same frames on every run
    return std::make_unique<GlFaceRenderer>(model, photo, photo_points);
  } catch (const RenderError& e) {
    throw InputError(std::string("Cannot render (try --renderer cpu): ") + e.what());
  }
}

// Writes the sequence with a progress bar and prints what it wrote and the time per frame.
void write_sequence_reporting(const std::string& output, const SynthSettings& s, const ShapeBasis& basis,
                              const Eigen::VectorXd& start, const cv::Mat& background, FaceRenderer& renderer,
                              const nlohmann::json& extra) {
  const auto t0 = std::chrono::steady_clock::now();
  SequenceTimes times;
  {
    ProgressBar bar("synth");
    times = write_synthetic_sequence(output, s, basis, start, background, renderer, extra,
                                     [&](int done, int total) {
                                       const double sec = std::chrono::duration<double>(
                                                              std::chrono::steady_clock::now() - t0).count();
                                       bar.update(done, total, done / std::max(sec, 1e-9));
                                     });
  }
  const double total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const double n = s.frames;
  std::printf("wrote %d frames, truth.csv and synth.json to %s in %.1f s (per frame: render %.2f ms, "
              "noise/blur/lighting %.2f ms, PNG %.2f ms)\n",
              s.frames, output.c_str(), total_ms / 1e3, times.render_ms / n, times.degrade_ms / n, times.write_ms / n);
}

}  // namespace

Runner add_synth_command(CLI::App& app) {
  auto o = std::make_shared<SynthOptions>();
  CLI::App* cmd = app.add_subcommand(
      "synth", "Render a synthetic sequence with known pose and AUs from a photo and its fit (frames, truth.csv, synth.json).");
  cmd->add_option("--image", o->image, "Photo whose face textures the model")->required();
  cmd->add_option("--fit", o->fit, "The photo's fit (JSON): the texture is the photo at its mesh; frame 0 is this fit "
                                   "unless --truth-pose places the truth on its own")
      ->required();
  cmd->add_option("--frames", o->frames, "Number of frames")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the trajectory and the noise")->capture_default_str();
  // Checked by us, not by CLI11, so a wrong word is one sentence and exit 1 like other bad input.
  cmd->add_option("--motion", o->motion, "smooth (yaw ±30°, pitch ±20°, roll ±15°, drift) or fast (up to 5° per frame)")
      ->capture_default_str();
  cmd->add_option("--background", o->background, "Background image (default: the photo, heavily blurred)");
  cmd->add_option("--noise", o->noise, "Gaussian noise sigma, grey levels")->capture_default_str();
  cmd->add_option("--blur", o->blur, "Gaussian blur sigma, pixels")->capture_default_str();
  cmd->add_option("--lighting", o->lighting, "Amplitude A of the lighting gain 1 + A·sin(2πf/120), below 1")
      ->capture_default_str();
  cmd->add_option("--renderer", o->renderer, "gl (the scene renderer, OSMesa) or cpu")->capture_default_str();
  cmd->add_option("--random-shape", o->shape_seed,
                  "Give the person shape units of their own: each of the 14 drawn uniformly from ±[0.05, 0.3] with "
                  "this seed, replacing the fit's (0: keep the fit's); the face is textured from the photo under the fit's own "
                  "shape and drawn with these proportions")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--truth-pose", o->truth_pose,
                  "Place frame 0's truth independently of the fit: 'upright' (pitch, yaw, roll 0) or PITCH,YAW within "
                  "±25° (roll 0), the AUs 0 (mouth closed) but --truth-au's, σ from the start's prior (--truth-shape), "
                  "the fit's place and size; the head then turns about the upright pose (--rotation-range)");
  cmd->add_option("--truth-au", o->truth_au, "With --truth-pose: frame 0's value of some free units, e.g. AUV11=0.3,AUV2=-0.1");
  cmd->add_option("--truth-shape", o->truth_shape,
                  "With --truth-pose: the seed of σ, each unit drawn normal with the start's prior spread 0.25, within "
                  "two spreads (0: the mean shape)")
      ->capture_default_str();
  cmd->add_option("--rotation-range", o->rotation_range,
                  "Half ranges PITCH,YAW,ROLL of the head's turns in degrees (default 20,30,15), about frame 0's "
                  "rotation, or about the upright pose with --truth-pose");
  cmd->add_option("--truth-au-schedule", o->au_schedule,
                  "With --truth-pose: a change of expression, UNIT=VALUE@A:B,… (e.g. AUV11=0.7@400:460): every free "
                  "unit holds its frame-0 value but over its spans, where it rises to VALUE over the span's first "
                  "quarter, holds and falls back over its last");
  cmd->add_option("--black-frames", o->black_frames, "Spans A:B,… (frames A to B−1) that are black (a cut to black)");
  cmd->add_option("--occlude", o->occlude,
                  "Spans A:B,… over which a grey box covers the lower face (mouth and chin), moving with the head");
  cmd->add_option("--au", o->units, "Free animation units, comma-separated (default: the paper's six)");
  cmd->add_option("--model", o->model, "Candide-3 .wfm file (default: $CANDIDE_MODEL or assets/candide3.wfm)");
  cmd->add_option("-o,--output", o->output, "Folder to write")->required();
  return [o, cmd]() {
    o->truth_shape_given = cmd->count("--truth-shape") > 0;
    const SynthSettings s = synth_settings(*o);
    const std::optional<IndependentTruth> truth = independent_truth(*o);
    const cv::Mat photo = read_colour_image(o->image, "image");
    const Fit fit = read_fit_file(o->fit);
    const std::string model_path = resolve_model_path(o->model);
    const Model model = read_model_file(model_path);
    check_output(o->output, {o->image, o->fit, o->background, model_path}, "-o", OutputKind::folder);
    TrackerOptions units;  // only for its parsing of --au
    units.units = o->units;
    ShapeBasis basis(model, units.settings().free_units);
    const SequenceStart start = sequence_start(*o, fit, photo, s.motion, truth, basis);
    const cv::Mat background = sequence_background(*o, photo);
    const std::unique_ptr<FaceRenderer> renderer = face_renderer(o->renderer, model, photo, start.photo_points);
    write_sequence_reporting(o->output, s, basis, start.b, background, *renderer, truth_placement_json(truth));
    return 0;
  };
}

}  // namespace candide::cli
