#include "candide/synth/motion_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/synth/portable_random.h"
#include "candide/util/input_error.h"

namespace candide {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Per-parameter speed of the smooth profile, as the period (frames) of ω₁: the head turns
// in about 100–170 frames, the face moves and scales more slowly (drift), the units faster.
struct PeriodRange {
  double lo, hi;
};
PeriodRange smooth_period(int j) {
  if (j < 3) return {100, 170};
  if (j < kPoseParams) return {180, 320};
  return {60, 130};
}

}  // namespace

const char* to_string(MotionKind kind) { return kind == MotionKind::fast ? "fast" : "smooth"; }

MotionKind motion_kind_from_string(const std::string& word) {
  if (word == "smooth") return MotionKind::smooth;
  if (word == "fast") return MotionKind::fast;
  throw InputError("--motion '" + word + "' is not a motion profile (smooth, fast).");
}

MotionRanges motion_ranges(MotionKind kind, const Eigen::VectorXd& start, const ShapeBasis& basis, cv::Size image_size,
                           const RotationRanges& rotation) {
  const int k = basis.free_count();
  if (start.size() != kPoseParams + k)
    throw InputError("The start fit has " + std::to_string(start.size()) + " parameters; the model's free units need " +
                     std::to_string(kPoseParams + k) + ".");
  MotionRanges r;
  r.lo.resize(start.size());
  r.hi.resize(start.size());
  r.max_step = Eigen::VectorXd::Constant(start.size(), std::numeric_limits<double>::infinity());

  const Eigen::Vector3d centre = rotation.centre.value_or(Eigen::Vector3d(start.head<3>()));
  for (int j = 0; j < 3; ++j) {
    if (!(rotation.half[j] >= 0)) throw InputError("A rotation's half range must be a number ≥ 0.");
    r.lo[j] = std::min(centre[j] - rotation.half[j], start[j]);
    r.hi[j] = std::max(centre[j] + rotation.half[j], start[j]);
  }

  // Translation drift: up to 8 % of the image, but no further than the room between the
  // face (grown by the scale drift) and the border, so the face stays in view.
  constexpr double scale_half = 0.10;
  const Eigen::Matrix2Xd points = project_parameters(start, basis);
  const Eigen::Vector2d lo_pt = points.rowwise().minCoeff(), hi_pt = points.rowwise().maxCoeff();
  const double size[2] = {static_cast<double>(image_size.width), static_cast<double>(image_size.height)};
  for (int a = 0; a < 2; ++a) {
    const double half_extent = 0.5 * (hi_pt[a] - lo_pt[a]);
    const double room = std::min(lo_pt[a], size[a] - hi_pt[a]) - scale_half * half_extent;
    const double drift = std::clamp(room, 0.02 * size[a], 0.08 * size[a]);
    r.lo[3 + a] = start[3 + a] - drift;
    r.hi[3 + a] = start[3 + a] + drift;
  }
  r.lo[5] = start[5] * (1 - scale_half);
  r.hi[5] = start[5] * (1 + scale_half);

  const Model& model = basis.model();
  for (int j = 0; j < k; ++j) {
    const UnitRange u = basis.range(j);
    const double v = start[kPoseParams + j];
    if (v < u.lo || v > u.hi)
      throw InputError("The start fit's " + model.animation_units[basis.unit_indices()[j]].name + " (" +
                       std::to_string(v) + ") is outside its range [" + std::to_string(u.lo) + ", " +
                       std::to_string(u.hi) + "].");
    r.lo[kPoseParams + j] = u.lo;
    r.hi[kPoseParams + j] = u.hi;
  }

  if (kind == MotionKind::fast) {
    for (int j = 0; j < 3; ++j) r.max_step[j] = 5.0;
    r.max_step[3] = r.max_step[4] = 4.0;
    r.max_step[5] = 0.02 * start[5];
    for (int j = 0; j < k; ++j) r.max_step[kPoseParams + j] = 0.1;
  }
  return r;
}

double ParameterPath::at(double t) const {
  return centre + half_range * std::sin(phi1 + omega1 * t + beta * std::sin(omega2 * t + phi2));
}

std::vector<Eigen::VectorXd> make_trajectory(MotionKind kind, const Eigen::VectorXd& start, const MotionRanges& ranges,
                                             int frames, uint64_t seed) {
  if (frames < 1) throw InputError("A synthetic sequence needs at least one frame.");
  const int n = static_cast<int>(start.size());
  PortableRandom uniform(seed);
  std::vector<ParameterPath> paths(n);
  for (int j = 0; j < n; ++j) {
    ParameterPath& p = paths[j];
    p.centre = 0.5 * (ranges.lo[j] + ranges.hi[j]);
    p.half_range = 0.5 * (ranges.hi[j] - ranges.lo[j]);
    // Draw every number whatever the profile, so the two profiles share phases for a seed.
    const double period = [&] {
      const PeriodRange pr = smooth_period(j);
      return uniform(pr.lo, pr.hi);
    }();
    const double ratio = uniform(0.3, 0.7);  // ω₂/ω₁
    p.beta = uniform(0.3, 0.8);              // β ω₂ < ω₁: θ never turns back
    p.phi2 = uniform(0, 2 * kPi);
    const bool rising = uniform(0, 1) < 0.5;
    const double fast_share = uniform(0.85, 0.98);  // of the step bound, at the fastest
    if (kind == MotionKind::fast && p.half_range > 0 && std::isfinite(ranges.max_step[j]))
      p.omega1 = fast_share * ranges.max_step[j] / (p.half_range * (1 + p.beta * ratio));
    else
      p.omega1 = 2 * kPi / period;
    p.omega2 = ratio * p.omega1;
    // Solve θ(0) so v(0) = start: sin θ(0) = τ, on the rising or the falling side.
    const double tau = p.half_range > 0 ? std::clamp((start[j] - p.centre) / p.half_range, -1.0, 1.0) : 0.0;
    const double theta0 = rising ? std::asin(tau) : kPi - std::asin(tau);
    p.phi1 = theta0 - p.beta * std::sin(p.phi2);
  }
  std::vector<Eigen::VectorXd> out(frames, Eigen::VectorXd(n));
  out[0] = start;  // exactly the given fit, not its rounding through sin(asin(τ))
  for (int f = 1; f < frames; ++f)
    for (int j = 0; j < n; ++j) out[f][j] = paths[j].at(f);
  return out;
}

}  // namespace candide
