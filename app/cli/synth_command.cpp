// `candide synth`: a synthetic sequence with ground truth (the paper's Figure 6 set-up). The
// textured model, its texture the photo FACE where FIT.json places the mesh on it, is
// rendered along a known trajectory (engine/candide/synth/motion_profile) over a background, by the
// GL scene renderer headless on OSMesa (the same textured-model draw `candide render` and
// the GUI use; --renderer cpu takes the CPU z-buffer renderer instead). Writes
// DIR/frames/*.png, DIR/truth.csv and DIR/synth.json (engine/candide/synth/synthetic_sequence.h).
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "candide/io/output_guard.h"
#include "candide/geometry/fit.h"
#include "candide/io/fit_json.h"
#include "candide/io/wfm_reader.h"
#include "candide/render/osmesa_context.h"
#include "candide/render/scene_renderer.h"
#include "candide/synth/synthetic_sequence.h"
#include "candide/util/input_error.h"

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
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
  }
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
  int frames = 250;
  uint64_t seed = 1;
  unsigned shape_seed = 0;
  double noise = 0, blur = 0, lighting = 0;
};

// The options as the sequence's settings, each checked with one sentence naming it.
SynthSettings synth_settings(const SynthOptions& o) {
  SynthSettings s;
  s.image = o.image;
  s.fit = o.fit;
  s.background = o.background;
  s.seed = o.seed;
  s.motion = motion_kind_from_string(o.motion);
  if (o.frames < 1 || o.frames > 1000000)
    throw InputError("--frames " + std::to_string(o.frames) + " is not a frame count from 1 to 1000000.");
  s.frames = o.frames;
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
// --random-shape), and the mesh on the photo the texture comes from; a fit whose AUs leave
// their ranges under the motion, or that puts most of the mesh outside the photo, cannot
// start a sequence.
SequenceStart sequence_start(const SynthOptions& o, const Fit& fit, const cv::Mat& photo, MotionKind motion,
                             ShapeBasis& basis) {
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
    basis.set_shape_parameters(o.shape_seed ? random_shape(model, o.shape_seed) : shape_parameters_of(fit, model));
    start.b = fit_to_parameters(fit, basis);
    (void)motion_ranges(motion, start.b, basis, photo.size());  // the AUs must lie in their ranges
  } catch (const InputError& e) {
    unusable_fit(o.fit, e.what());
  }
  const Eigen::Matrix2Xd& photo_points = start.photo_points;
  int inside = 0;
  for (int i = 0; i < photo_points.cols(); ++i)
    inside += photo_points(0, i) >= 0 && photo_points(0, i) < photo.cols && photo_points(1, i) >= 0 &&
              photo_points(1, i) < photo.rows;
  if (2 * inside < photo_points.cols()) unusable_fit(o.fit, "it puts most of the mesh outside the image '" + o.image + "'");
  return start;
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
                              const Eigen::VectorXd& start, const cv::Mat& background, FaceRenderer& renderer) {
  const auto t0 = std::chrono::steady_clock::now();
  SequenceTimes times;
  {
    ProgressBar bar("synth");
    times = write_synthetic_sequence(output, s, basis, start, background, renderer, nlohmann::json::object(),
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
  cmd->add_option("--fit", o->fit, "The photo's fit (JSON); frame 0 is this fit")->required();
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
  cmd->add_option("--au", o->units, "Free animation units, comma-separated (default: the paper's six)");
  cmd->add_option("--model", o->model, "Candide-3 .wfm file (default: $CANDIDE_MODEL or assets/candide3.wfm)");
  cmd->add_option("-o,--output", o->output, "Folder to write")->required();
  return [o]() {
    const SynthSettings s = synth_settings(*o);
    const cv::Mat photo = read_colour_image(o->image, "image");
    const Fit fit = read_fit_file(o->fit);
    const std::string model_path = resolve_model_path(o->model);
    const Model model = read_model_file(model_path);
    check_output(o->output, {o->image, o->fit, o->background, model_path}, "-o", OutputKind::folder);
    TrackerOptions units;  // only for its parsing of --au
    units.units = o->units;
    ShapeBasis basis(model, units.settings().free_units);
    const SequenceStart start = sequence_start(*o, fit, photo, s.motion, basis);
    const cv::Mat background = sequence_background(*o, photo);
    const std::unique_ptr<FaceRenderer> renderer = face_renderer(o->renderer, model, photo, start.photo_points);
    write_sequence_reporting(o->output, s, basis, start.b, background, *renderer);
    return 0;
  };
}

}  // namespace candide::cli
