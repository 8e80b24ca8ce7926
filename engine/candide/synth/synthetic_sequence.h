#pragma once
// A synthetic sequence with ground truth (the paper's Figure 6 experiment, reproducible):
// the textured model, its texture taken from a real photo at that photo's fit, rendered
// along a known trajectory over a background. The folder it writes is a contract that
// `candide eval` reads:
//
//   DIR/frames/000000.png …  one PNG per frame; frame i is the i-th file in name order
//   DIR/truth.csv            the per-frame table (engine/README.md, "The frame table"): status
//                            key, source "synth", the true b and the projected vertices of
//                            every frame
//   DIR/synth.json           the settings; written last, so a folder without it is unfinished
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "candide/io/frame_table.h"
#include "candide/model/shape_basis.h"
#include "candide/synth/face_renderer.h"
#include "candide/synth/frame_degradation.h"
#include "candide/synth/motion_profile.h"

namespace candide {

struct SynthSettings {
  std::string image, fit;  // the photo and its fit, as the user named them (recorded)
  std::string background;  // an image, or empty for the blurred photo
  int frames = 250;
  uint64_t seed = 1;
  MotionKind motion = MotionKind::smooth;
  RotationRanges rotation;  // where the head turns (default: ±20°, ±30°, ±15° about frame 0)
  Degradation degradation;
};

// The default background: the photo blurred with σ = 4 % of its diagonal. It keeps the
// scene's colours and brightness but no detail a feature tracker or a texture error could
// hold on to, so only the rendered face is there to be tracked.
cv::Mat blurred_background(const cv::Mat& photo);
double blurred_background_sigma(cv::Size size);

// The truth table of a trajectory: one key row per frame, source "synth", no error (NaN,
// written empty) and the parameters; write_frame_table projects their vertices.
FrameTable truth_table(const std::vector<Eigen::VectorXd>& trajectory, const ShapeBasis& basis);

// The frame (before degradation) for parameters b.
void render_synthetic_frame(const Eigen::VectorXd& b, const ShapeBasis& basis, const cv::Mat& background,
                            FaceRenderer& renderer, cv::Mat& out);

// Time spent per stage, in milliseconds summed over the frames.
struct SequenceTimes {
  double render_ms = 0, degrade_ms = 0, write_ms = 0;
};

// Writes the folder above. `basis` carries the fit's σ; `start` is the fit as b (frame 0);
// `background` is 8-bit BGR of the photo's size; `settings_json` holds anything else the
// caller wants recorded and is merged into synth.json (the writer's keys win).
// Numbered PNGs left in DIR/frames by an earlier run are removed first. `progress(done,
// total)` is called after every frame. Throws InputError when a file cannot be written.
SequenceTimes write_synthetic_sequence(const std::string& dir, const SynthSettings& settings, const ShapeBasis& basis,
                                       const Eigen::VectorXd& start, const cv::Mat& background, FaceRenderer& renderer,
                                       const nlohmann::json& settings_json,
                                       const std::function<void(int, int)>& progress = {});

// The name of frame i's file inside DIR/frames.
std::string synthetic_frame_name(int frame);

}  // namespace candide
