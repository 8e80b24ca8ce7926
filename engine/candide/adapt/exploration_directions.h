#pragma once
// The directions the exhaustive exploration (§5.1) sweeps, one per parameter of b.
//
// The paper sweeps the parameters themselves (the identity). Under weak perspective a small
// pitch moves the whole mesh up or down nearly as a vertical translation does, and a small
// yaw sideways nearly as a horizontal one does, so the error's valley lies diagonally in
// (θx, ty) and (θy, tx): a move along one parameter climbs its wall, and a one-parameter-
// at-a-time search stops short of the minimum. The decorrelated directions pair each
// rotation with the translation and scale change that cancels, in the least-squares sense
// over the projected vertices, the image motion it shares with them: "turn the head in
// place". Sweeping those, a step along θx no longer drags the mesh off the face.
#include <Eigen/Core>

#include "candide/model/shape_basis.h"

namespace candide {

enum class ExplorationBasis {
  parameters,    // the paper's: column i is e_i
  decorrelated,  // rotations compensated by tx, ty and s; the other columns e_i
};

// Column i: the change of b that one unit of "parameter i" makes at b (a rotation column
// changes its angle by 1° and the translation/scale by the compensation). dim(b) columns.
Eigen::MatrixXd exploration_directions(ExplorationBasis kind, const Eigen::VectorXd& b, const ShapeBasis& basis);

}  // namespace candide
