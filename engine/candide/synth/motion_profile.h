#pragma once
// Known trajectories of pose and animation units for synthetic sequences (the paper's
// Figure 6 experiment: a sequence whose every parameter is known). Each parameter follows
// its own smooth path that starts exactly at the given fit and stays inside a stated range:
//
//   v(t) = c + h · sin(θ(t)),  θ(t) = φ₁ + ω₁ t + β sin(ω₂ t + φ₂)
//
// a sinusoid whose phase is itself modulated, so the motion speeds up and slows down without
// repeating exactly, yet every cycle reaches both ends of [c − h, c + h] (θ only increases
// while β ω₂ < ω₁). The seed picks ω, β and φ₂; φ₁ is solved so v(0) is the fit's value,
// and the seed also picks which way each parameter sets off. |v'| ≤ h (ω₁ + β ω₂), which
// is how the fast profile keeps its per-frame step bound.
#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "candide/model/shape_basis.h"

namespace candide {

enum class MotionKind {
  smooth,  // yaw to ±30°, pitch ±20°, roll ±15° around the fit; slow drift of t and s
  fast,    // the same ranges at up to 5° per frame for each rotation
};
const char* to_string(MotionKind kind);
// Throws InputError: "--motion 'x' is not a motion profile (smooth, fast)."
MotionKind motion_kind_from_string(const std::string& word);

// Where the head turns: each rotation (pitch θx, yaw θy, roll θz, degrees) moves over
// centre ± half. Without a centre the start's own rotation is the centre (a sequence started
// at a photo's fit turns about that fit). With one (a truth placed at a set pose, synth
// --truth-pose: the upright head, 0 0 0), the head turns about it as a person looks about the
// camera, whatever pose it started in; a start outside centre ± half widens the range to
// reach it, so frame 0 is always in range (it then starts at one end).
struct RotationRanges {
  std::optional<Eigen::Vector3d> centre;
  Eigen::Vector3d half = Eigen::Vector3d(20, 30, 15);
};

// The range and speed limit of each parameter b = [θx θy θz tx ty s α…].
struct MotionRanges {
  Eigen::VectorXd lo, hi;      // every frame's value lies in [lo, hi]
  Eigen::VectorXd max_step;    // |b_j(f+1) − b_j(f)| ≤ max_step_j (infinite: no bound stated)
};

// Rotation ranges as `rotation` says (by default pitch θx ±20°, yaw θy ±30°, roll θz ±15°
// around the start); translation
// drift up to 8 % of the image size each way, less where the face would meet the border
// (never below 2 %); scale ±10 %; each free AU over its ShapeBasis range. `start` must lie
// in its AU ranges (InputError otherwise). The fast profile bounds steps to 5° for the
// rotations, 4 px for translations, 2 % of the start scale and 0.1 for an AU.
MotionRanges motion_ranges(MotionKind kind, const Eigen::VectorXd& start, const ShapeBasis& basis,
                           cv::Size image_size, const RotationRanges& rotation = {});

// One parameter's path (the formula at the top).
struct ParameterPath {
  double centre = 0, half_range = 0;
  double omega1 = 0, omega2 = 0, beta = 0, phi1 = 0, phi2 = 0;
  double at(double t) const;
  double peak_speed() const { return half_range * (omega1 + beta * omega2); }
};

// `frames` parameter vectors; frame 0 is `start`. The same (kind, start, ranges, seed)
// give the same trajectory on every machine (the random numbers are drawn from a fixed
// 64-bit generator, mapped to [0, 1) by hand rather than through std distributions).
std::vector<Eigen::VectorXd> make_trajectory(MotionKind kind, const Eigen::VectorXd& start, const MotionRanges& ranges,
                                             int frames, uint64_t seed);

}  // namespace candide
