#pragma once
// Pieces several subcommands share: frame ranges, the initial fit options, a progress bar.
#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <memory>
#include <string>

#include "candide/geometry/fit.h"
#include "candide/io/frame_table.h"
#include "candide/track/tracking_models.h"
#include "candide/track/track_start.h"

namespace candide::cli {

// "A:B" → [A, B) clipped to the media's length; "A:" means to the end. Throws InputError
// for text that is not a range or an empty range ("--frames 10:5 is empty").
struct FrameRange {
  int begin = 0, end = -1;  // end = -1: to the end
};
FrameRange parse_frame_range(const std::string& text);
FrameRange clip(FrameRange r, int frame_count);

// The rule render and train share for a table of fits against its media: a fitted row for a
// frame past the media's end means the fits belong to other media (InputError, one sentence).
void check_fits_match_media(const FrameTable& table, const std::string& fits, int frame_count, const std::string& media);

// --init FIT.json | --init-landmarks F.pts|F.ljson (113 Candide vertices or 68 iBUG points) | --detect
// --shape fit|fixed: whether a landmark or detection start fits the person's shape units σ
// (the default) or keeps the project's.
// [--detector landmarks|haar]
struct InitialFitOptions {
  std::string fit_json, landmarks, shape = "fit";
  bool detect = false;
  std::string detector = "auto";  // --detector landmarks|haar (auto: landmarks when dlib's model is there)
  void add_to(CLI::App* cmd, bool detect_is_default);
  // The engine's start request these options name (track/track_start.h). A --init file is
  // read and checked here against `basis`' units, so its problems name the file.
  StartRequest request(const ShapeBasis& basis) const;
};

// The command line's sentence for a start that found no face: what the detector saw, and
// how else to start.
InputError no_face_at_start(const NoFaceFound& e);
// Prints the start's notice and warnings to stderr, as the commands say them.
void tell_start(const TrackStart& start);

// Options shared by fit and track: the model, the model folder, the exhaustive search and the
// free units (both); the adapter and its error and the decoupled adapter's settings (track).
struct TrackerOptions {
  std::string model, model_dir, method = "exhaustive", error = "previous", units;
  std::string search = "default";  // the exhaustive search: default | paper (§5.1 as written)
  DecoupledSettings decoupled;  // --features, --ransac-iterations, --ransac-threshold, --no-texture-term
  bool no_texture_term = false;
  void add_to(CLI::App* cmd);             // all of them
  void add_model_options(CLI::App* cmd);  // --model, --model-dir, --search, --au
  TrackerSettings settings() const;
};

// --search default|paper: the exhaustive search's settings it names (track and eval).
void add_search_option(CLI::App* cmd, std::string& search);

// A one-line progress bar on stderr, drawn only when stderr is a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  void update(int done, int total, double rate_per_second);

 private:
  std::string label_;
  bool tty_;
  bool drawn_ = false;
};

}  // namespace candide::cli
