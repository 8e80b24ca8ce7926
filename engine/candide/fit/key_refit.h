#pragma once
// A key frame under a new σ. σ is the person's, one set for the whole video (Eq. 1's S σ),
// so a shape change made on one frame moves the vertices of every frame a person already
// approved. Only each frame's own pose and animation units can take that back, and they
// cannot always take it back exactly (six AUs do not span every shape unit: a mouth-width
// change moves inner-lip vertices no free AU moves the same way). The promise to a person
// is about the largest move ("no vertex of an approved frame moves by more than …"), so the
// re-fit minimises the largest vertex move, not a sum of squares: Lawson's iteration, a
// sequence of weighted least squares whose weights grow at the vertices that move most.
// Each round also gives an estimate of the floor, what any pose and AUs can reach: the
// weighted RMS of the moves at that round's optimum, below which no largest move can be.
// It is a true lower bound when the round's weighted fit has converged; each is capped at a
// few tens of Gauss–Newton steps, so read it as the model's floor to within that.
#include <Eigen/Core>

#include "candide/model/shape_basis.h"

namespace candide {

struct KeyRefitSettings {
  // Keep every AU inside basis.range(j), as every fit does. Off only to measure what the
  // ranges cost (the floor of pose and AUs with no range).
  bool keep_unit_ranges = true;
  int max_rounds = 80;          // Lawson rounds (the first is the plain least squares)
  double relative_gap = 0.005;  // stop once the largest move is within this of the floor
};

struct KeyRefitResult {
  Eigen::VectorXd b;              // [θx θy θz tx ty s α…] under the basis' (new) σ
  double largest_move = 0;        // px: the largest distance of a vertex from its approved place with b
  double least_squares_move = 0;  // px: the same for the plain least-squares re-fit (round 1)
  double floor = 0;               // px: the estimated floor (see above) of pose and AUs (in range, when kept)
  int rounds = 0;
};

// `approved`: the frame's 113 vertices as the person approved them (under the old σ);
// `start_b`: its fit then, where the re-fit starts; the result is never worse than it. The basis holds the new σ. Throws
// InputError for a wrong vertex count, non-finite vertices or a start that is not a pose.
KeyRefitResult refit_key_to_vertices(const ShapeBasis& basis, const Eigen::Matrix2Xd& approved,
                                     const Eigen::VectorXd& start_b, const KeyRefitSettings& settings = {});

}  // namespace candide
