#pragma once
// A synthetic sequence's truth placed independently of any start under test (`synth
// --truth-pose`, issue 23). A photo's fit made by a detector-based start is that start's own
// reading; a sequence whose truth is that fit measures the start against itself. Here the
// photo's fit only textures the mesh (the photo sampled at the fit's projected vertices);
// the truth has its own pose, expression and person:
//   - the rotation is set: upright (pitch, yaw and roll 0) or a given pitch and yaw, roll 0;
//   - the animation units are 0 (mouth closed: jaw drop 0) but those asked for;
//   - σ is drawn from the prior the landmark start assumes (adapt/ibug68_start.h);
//   - the face's place and size (tx, ty, s) are the photo fit's, so the face sits where the
//     photo's face was, over the photo's blurred background, at about its size.
// What the texture registration means for such a truth: each true vertex shows the photo's
// colour at that vertex of the photo's fit. Where the fit's vertices sit on the features the
// detector saw (eye corners, nose, lips, brows), the frame shows those features at the true
// vertices, up to the fit's residual there; the photo's own proportions are replaced by the
// truth's (the Candide mean shape with σ). Elsewhere (forehead, cheeks, the outline) the frame
// shows whatever the fit's mesh covered in the photo (hair, the neck, the background near the
// jaw), still at the true vertices. So every frame is what its truth says, vertex by vertex,
// but a face the Candide shape does not describe cannot be made this way: a start's error here
// is its error on Candide-shaped faces, not the model's misfit to real proportions.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>

#include "candide/geometry/pose.h"
#include "candide/model/shape_basis.h"

namespace candide {

struct IndependentTruth {
  double pitch = 0, yaw = 0;         // degrees, frame 0; roll is 0
  std::map<std::string, double> au;  // frame-0 values of free units (code or name); every other unit 0
  uint64_t shape_seed = 1;           // σ from the prior with this seed; 0: the mean shape (σ = 0)
};

// σ drawn from the landmark start's prior: each shape unit independently normal about 0 with
// spread kShapeUnitSpread, drawn again when beyond two spreads (a Candide unit folds the mesh
// not far past that). The same seed gives the same σ on every machine. Seed 0: all zero.
Eigen::VectorXd prior_shape(const Model& model, uint64_t seed);

// Frame 0's b under `basis` (its σ already set): rotation (pitch, yaw, 0), tx, ty, s of
// `photo_pose`, the units of `truth.au` and 0 for the others. Throws InputError, naming
// --truth-au, for a unit that is unknown, not free or outside its range.
Eigen::VectorXd independent_truth_start(const IndependentTruth& truth, const Pose& photo_pose, const ShapeBasis& basis);

}  // namespace candide
