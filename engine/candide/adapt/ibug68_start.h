#pragma once
// A start fit from the 68 iBUG points a landmark detector found: the pose and the animation
// units (and, asked to, the shape units σ) whose mesh, through model/ibug68_mapping, comes
// closest to the points, each point weighted by how well it sits on the Candide mesh.
#include <Eigen/Core>
#include <vector>

#include "candide/geometry/fit.h"
#include "candide/fit/landmark_fit.h"
#include "candide/model/shape_basis.h"

namespace candide {

// One weight per iBUG point. The eye corners and the nose base are model vertices at the
// same flesh points iBUG marks (1.0); the eyelids, nose ridge and outer lips are vertices too
// but move with AUs the detector's points do not always agree on (0.7); the brows, the inner
// lips (a closed mouth puts upper and lower on one place) and the jaw contour lie partly on
// mesh edges, and the jaw is the silhouette rather than fixed flesh points under any yaw, so
// they count least (0.5, 0.4, 0.25).
const std::vector<double>& ibug68_fit_weights();

// The same with the jaw contour at 0: the weights the start's pitch and yaw are read with. The
// contour is where the cheek and jaw turn away from the camera, so under a turn it slides over
// the flesh while the Candide vertices it is mapped to do not: with the contour, the pitch and
// yaw of rendered heads turned by a known amount (synth --truth-pose, 292 frames) were read
// 0.53 and 0.67 of the way, without it 0.62 and 0.89; the contour also moved the pitch of
// upright video faces by 8° (candide_start_terms stages/turned, "jaw w" rows).
const std::vector<double>& ibug68_rotation_weights();

// The weight μ of the shape prior μ‖σ‖² when σ is fitted to a detector's 68 points: the
// maximum a posteriori weight (noise/spread)², with a weight-1 point off by kIbug68PointNoise
// model units per image axis (the residual of the start's fit on real photos, about 0.04 of
// the eye-centre distance as a mean distance, the eye-centre distance being about 0.62 model
// units) and a person's units spread by kShapeUnitSpread about the mean shape. In pixels²
// per unit² it grows with the face's scale s (pixels per model unit): μ = (0.025 s / 0.25)².
// A σ unit moves its points by a few hundredths of a model unit, so a weaker prior (the
// landmark fit's 1 px²) lets each point's detector bias into σ: σ came out 0.38–0.52 off on
// average over four rendered faces, further from the truth than the mean shape.
inline constexpr double kIbug68PointNoise = 0.025;
inline constexpr double kShapeUnitSpread = 0.25;
double ibug68_shape_pull(double scale);

// The start's prior on the pose and the AUs (fit/landmark_fit.h, LandmarkPrior), the same
// maximum a posteriori weight as σ's: μ = (noise / spread)² with the point noise above, a pitch
// spread of kIbug68PitchSpread degrees about the upright view and an AU spread of
// kIbug68UnitSpread about the neutral face. One view cannot tell a short nose or chin from a
// head tipped back, nor a short chin from a closed jaw: without them closed mouths opened and
// units went to their bounds. No yaw prior: the 2D points pin the yaw without the jaw contour
// (slope 0.89).
// The pitch spread was 7°, the widest that read the calibration stills of model/ibug68_mapping.cpp
// upright; but 11 of those 14 stills are franck, who (as the sample videos) is truly seen from
// below by about 10–25° (issue 23: ears low against the eye line, his points against dlib's 300-W
// mean face, rigid fits, renders of a known pitch), so 7° was tuned to read tipped-back faces
// upright. Re-chosen by a rule fixed before the figures: of 7, 10, 14, 20 and none, the least
// median frame-0 worst rotation error on 16 rendered heads of known pose
// (tests/bench/independent_truth_starts.py --frames 20 --starts detect, 4 portraits × upright,
// 15,0, −20,0, 0,20; medians within 0.5° tie, the smaller worst wins), with held-out portraits
// upright and the 2D distance to dlib's points no worse. Median / max: 7° 5.9 / 13.2°,
// 10° 4.8 / 12.7°, 14° 5.2 / 12.5°, 20° 5.5 / 12.3°, none 4.85 / 12.1°. None, first by the
// rule, opened obama4's closed mouth (jaw drop 0.108, UprightStart), so 14°: heads at a true
// pitch of −20° read 7–10° off (12–13° under 7°); held-out portraits (obama4, Justin-Bieber2,
// walter2, queen20, kim1) median −1.5° (−1.1° under 7°), none beyond ±12°, no unit on its bound;
// the 68 mapped points to dlib's on franck.mp4 0:400 1.963 px (2.004 px under 7°).
inline constexpr double kIbug68PitchSpread = 14.0;
inline constexpr double kIbug68UnitSpread = 0.5;
LandmarkPrior ibug68_start_prior(double scale);

// How closely the start's second fit (every point, the jaw contour too) holds the pitch and yaw
// the first (without the contour) found, as a prior spread in degrees.
inline constexpr double kIbug68HeldRotation = 0.1;

// Fits 2×68 points: pose and AUs first, then (with `solve_shape`) σ with them, from there,
// under the priors above. `shape`: also solve σ (see ShapeUnitSolve); the result's σ is then set
// on nothing — the caller applies result.sigma (or parameters_to_fit's su) to its basis.
LandmarkFitResult fit_ibug68(const ShapeBasis& basis, const Eigen::Matrix2Xd& points, bool solve_shape);
// The same through another 68×n blend than model/ibug68_mapping's (a candidate mapping measured
// by tests/bench/start_terms).
LandmarkFitResult fit_ibug68(const ShapeBasis& basis, const Eigen::MatrixXd& blend, const Eigen::Matrix2Xd& points,
                             bool solve_shape);

// fit_ibug68 as a Fit: its su holds the solved σ when `solve_shape`, else the basis' σ.
Fit fit_from_ibug68(const ShapeBasis& basis, const Eigen::Matrix2Xd& points, bool solve_shape);

}  // namespace candide
