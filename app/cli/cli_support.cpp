#include "cli/cli_support.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include "candide/adapt/exhaustive_search_names.h"
#include "candide/adapt/detected_start.h"
#include "candide/adapt/landmark_detector.h"
#include "candide/io/fit_json.h"
#include "candide/io/frame_table.h"
#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide::cli {

namespace {
// A frame number of --frames, read into 64 bits and refused when it does not fit the int
// every frame index is (4294967296 must not become frame 0, nor 2147483648 frame −2147483648).
std::optional<int> frame_number(std::string_view token, const std::string& text) {
  const auto v = parse_int(trim(token));
  if (!v) return std::nullopt;
  if (*v > std::numeric_limits<int>::max())
    throw InputError("--frames " + text + " names a frame beyond the largest frame number (" +
                     std::to_string(std::numeric_limits<int>::max()) + ").");
  return static_cast<int>(*v);
}
}  // namespace

FrameRange parse_frame_range(const std::string& text) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos) throw InputError("--frames wants A:B (frames A to B−1), got '" + text + "'.");
  FrameRange r;
  const auto a = frame_number(std::string_view(text).substr(0, colon), text);
  std::string_view rest = trim(std::string_view(text).substr(colon + 1));
  if (!a || *a < 0) throw InputError("--frames wants A:B with A ≥ 0, got '" + text + "'.");
  r.begin = *a;
  if (!rest.empty()) {
    const auto b = frame_number(rest, text);
    if (!b) throw InputError("--frames wants A:B, got '" + text + "'.");
    if (*b <= *a) throw InputError("--frames " + text + " is empty: B must be greater than A.");
    r.end = *b;
  }
  return r;
}

FrameRange clip(FrameRange r, int frame_count) {
  if (frame_count >= 0) {
    if (r.begin >= frame_count)
      throw InputError("--frames starts at " + std::to_string(r.begin) + ", but the media has " +
                       std::to_string(frame_count) + " frames.");
    if (r.end < 0 || r.end > frame_count) r.end = frame_count;
  }
  return r;
}

void check_fits_match_media(const FrameTable& table, const std::string& fits, int frame_count, const std::string& media) {
  if (frame_count < 0) return;  // unknown length: a row past the end shows when it is read
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const FrameRecord& row = table.rows[i];
    const bool vertices = i < table.vertices.size() && table.vertices[i].cols() > 0;
    if (row.frame >= frame_count && (row.b.size() > 0 || vertices))
      throw InputError("The fits '" + fits + "' have a row for frame " + std::to_string(row.frame) +
                       ", beyond the end of '" + media + "' (" + std::to_string(frame_count) + " frames).");
  }
}

void InitialFitOptions::add_to(CLI::App* cmd, bool detect_is_default) {
  auto* init = cmd->add_option("--init", fit_json, "Initial fit (JSON: rotation_deg, translation_px, scale, au, su)");
  auto* lm = cmd->add_option("--init-landmarks", landmarks,
                             "Initial fit from landmarks: a .pts or menpo .ljson of the 113 Candide vertices or of the 68 iBUG points");
  auto* det = cmd->add_flag("--detect", detect,
                            std::string("Initial fit from a face detector (see --detector)") + (detect_is_default ? " (default)" : ""));
  cmd->add_option("--shape", shape,
                  "With --init-landmarks or --detect: fit the person's shape units with the pose and AUs (fit), or keep the "
                  "current ones (fixed: the project's, else the mean shape). 113 vertices fit all 14 units; "
                  "68 iBUG points fit all but 'Cheeks z' (its vertices 27/60 are none of the 68), which keeps its "
                  "value, and see the depth unit 'Nose z-extension' only when the head is turned")
      ->check(CLI::IsMember({"fit", "fixed"}))
      ->capture_default_str();
  cmd->add_option("--detector", detector,
                  "landmarks: dlib's 68 points, fitted (the default when " + std::string(kShapePredictorFile) +
                      " is there); haar: the mean shape in OpenCV's Haar box")
      ->check(CLI::IsMember({"landmarks", "haar", "auto"}));
  init->excludes(lm)->excludes(det);
  lm->excludes(det);
  if (detect_is_default) detect = true;
}

StartRequest InitialFitOptions::request(const ShapeBasis& basis) const {
  StartRequest r;
  r.shape = shape_mode_from_string(shape);
  if (!fit_json.empty()) {
    r.choice = StartChoice::given_fit;
    r.source = RecordSource::person;
    r.fit = read_fit_file(fit_json);
    try {  // a unit the model lacks: say which file names it
      check_given_units(r.fit, basis);
      fit_to_parameters(r.fit, basis);
      shape_parameters_of(r.fit, basis.model());
    } catch (const InputError& e) {
      std::string why = e.what();
      why[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(why[0])));
      throw InputError("In '" + fit_json + "', " + why);
    }
    return r;
  }
  if (!landmarks.empty()) {
    r.choice = StartChoice::landmark_files;
    r.landmark_files = {landmarks};
    return r;
  }
  if (!detect) throw InputError("Say where the first fit comes from: --init FIT.json, --init-landmarks F.pts or --detect.");
  r.choice = detector_choice_from_string(detector) == DetectorChoice::haar ? StartChoice::detect_haar : StartChoice::detect_landmarks;
  return r;
}

InputError no_face_at_start(const NoFaceFound& e) {
  return InputError("No face was found in the first frame (" + e.why + "); give a fit with --init or --init-landmarks.");
}

void tell_start(const TrackStart& start) {
  if (!start.notice.empty()) std::cerr << "candide: " << start.notice << "\n";
  for (const std::string& w : start.warnings) std::cerr << "candide: warning: " << w << "\n";
}

void TrackerOptions::add_model_options(CLI::App* cmd) {
  cmd->add_option("--model", model, "Candide-3 .wfm file (default: $CANDIDE_MODEL or assets/candide3.wfm)");
  add_search_option(cmd, search);
  cmd->add_option("--model-dir", model_dir, "Texture model and AAM trained by `candide train` (default: a template of the first frame)");
  cmd->add_option("--au", units, "Free animation units, comma-separated codes or names (default: the paper's six)");
}

void TrackerOptions::add_to(CLI::App* cmd) {
  add_model_options(cmd);
  cmd->add_option("--method", method, "Adapter: aam (§4), exhaustive (§5.1) or decoupled (§5.2)")
      ->check(CLI::IsMember(adapter_names()))
      ->capture_default_str();
  cmd->add_option("--error", error, "Error function: pca (Eq. 4) or previous (Eq. 7)")
      ->check(CLI::IsMember({"pca", "previous"}))
      ->capture_default_str();
  cmd->add_option("--features", decoupled.features, "decoupled: Shi–Tomasi corners tracked per frame")
      ->check(CLI::Range(4, 2000))->capture_default_str();
  cmd->add_option("--ransac-iterations", decoupled.ransac_iterations, "decoupled: RANSAC samples per frame")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--ransac-threshold", decoupled.threshold_px, "decoupled: RANSAC inlier distance in pixels")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_flag("--no-texture-term", no_texture_term, "decoupled: pose from RANSAC alone, without the Eq. 4 check (drifts)");
}

void add_search_option(CLI::App* cmd, std::string& search) {
  cmd->add_option("--search", search,
                  "exhaustive: default (§5.1, then three coarse-to-fine levels) or paper (§5.1 as written)")
      ->check(CLI::IsMember({"default", "paper"}))
      ->capture_default_str();
}

TrackerSettings TrackerOptions::settings() const {
  TrackerSettings s;
  s.method = method_from_string(method, "--method");
  s.error = error_kind_from_string(error);
  s.exhaustive = candide::exhaustive_settings_named(search);
  s.decoupled = decoupled;
  s.decoupled.texture_term = !no_texture_term;
  if (!units.empty()) {
    s.free_units.clear();
    std::stringstream in(units);
    std::string u;
    while (std::getline(in, u, ','))
      if (!trim(u).empty()) s.free_units.emplace_back(trim(u));
    if (s.free_units.empty())
      throw InputError("--au '" + units + "' names no animation unit; give codes or names separated by commas (e.g. AUV11,AUV2).");
  }
  return s;
}

ProgressBar::ProgressBar(std::string label) : label_(std::move(label)), tty_(::isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::cerr << "\n";
}

void ProgressBar::update(int done, int total, double rate) {
  if (!tty_ || total <= 0) return;
  const int width = 30, filled = std::min(width, done * width / total);
  char line[160];
  std::snprintf(line, sizeof line, "\r%s [%-*s] %d/%d  %.1f/s ", label_.c_str(), width,
                std::string(filled, '#').c_str(), done, total, rate);
  std::cerr << line << std::flush;
  drawn_ = true;
}

}  // namespace candide::cli
