#pragma once
// A start fit from the 68 iBUG points a landmark detector found: the pose and the animation
// units (and, asked to, the shape units σ) whose mesh, through io/ibug68_mapping, comes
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

// Fits 2×68 points. `shape`: also solve σ (see ShapeUnitSolve); the result's σ is then set
// on nothing — the caller applies result.sigma (or parameters_to_fit's su) to its basis.
LandmarkFitResult fit_ibug68(const ShapeBasis& basis, const Eigen::Matrix2Xd& points, bool solve_shape);

// fit_ibug68 as a Fit: its su holds the solved σ when `solve_shape`, else the basis' σ.
Fit fit_from_ibug68(const ShapeBasis& basis, const Eigen::Matrix2Xd& points, bool solve_shape);

}  // namespace candide
