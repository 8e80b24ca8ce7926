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
//
// Work for a tracker and an annotator (issue 27), each reproducible from the seeds: the fast
// motion profile and wide --rotation-range (synth/motion_profile.h), a change of expression
// (synth/au_schedule.h), occluded and black spans (synth/span_degradation.h: the truth stays the
// head's on them), the camera's lighting, blur and noise (synth/frame_degradation.h).
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "candide/io/frame_table.h"
#include "candide/model/shape_basis.h"
#include "candide/synth/au_schedule.h"
#include "candide/synth/face_renderer.h"
#include "candide/synth/frame_degradation.h"
#include "candide/synth/motion_profile.h"
#include "candide/synth/span_degradation.h"

namespace candide {

struct SynthSettings {
  std::string image, fit;  // the photo and its fit, as the user named them (recorded)
  std::string background;  // an image, or empty for the blurred photo
  int frames = 250;
  uint64_t seed = 1;
  MotionKind motion = MotionKind::smooth;
  RotationRanges rotation;  // where the head turns (default: ±20°, ±30°, ±15° about frame 0)
  Degradation degradation;
  SpanDegradation spans;  // occluded and black frames (synth/span_degradation.h)
  AuSchedule au_schedule;  // empty: the units follow the motion profile (synth/au_schedule.h)
};

// The default background: the photo blurred with σ = 4 % of its diagonal. It keeps the
// scene's colours and brightness but no detail a feature tracker or a texture error could
// hold on to, so only the rendered face is there to be tracked.
cv::Mat blurred_background(const cv::Mat& photo);
double blurred_background_sigma(cv::Size size);

// The truth table of a trajectory: one key row per frame, source "synth", no error (NaN,
// written empty) and the parameters; write_frame_table projects their vertices.
FrameTable truth_table(const std::vector<Eigen::VectorXd>& trajectory, const ShapeBasis& basis);

// The trajectory the sequence shows: the motion profile from `start`, its units replaced by
// the AU schedule when there is one. InputError for a schedule that does not suit it.
std::vector<Eigen::VectorXd> sequence_trajectory(const SynthSettings& settings, const ShapeBasis& basis,
                                                 const Eigen::VectorXd& start, cv::Size image_size);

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
