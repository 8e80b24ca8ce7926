#pragma once
// Vertex errors as a fraction of the face's size, so that faces of different sizes (and
// sequences of different people) compare: the distance between the two eye centres, each
// the mean of that eye's six contour vertices (the corners and the two points of each lid,
// the same vertices the iBUG eye points map to), in the true fit of the same frame.
#include <Eigen/Core>
#include <vector>

#include "candide/eval/tracking_errors.h"

namespace candide {

// The eye-centre distance of projected vertices (2×113), in pixels.
double eye_centre_distance(const Eigen::Matrix2Xd& vertices);

struct RelativeErrors {
  double frame0_px = 0, frame0_fraction = 0;  // the start's mean vertex error
  Statistics px, fraction;                    // over the frames tracked (1 … n−1) given a fit
  double threshold = 0.1;                     // a frame "above" has a mean vertex error > threshold · its eye distance
  double share_above = 0;                     // of the frames tracked
};

// The true projected vertices and `errors` per frame, frame 0 first (the start).
RelativeErrors relative_errors(const std::vector<Eigen::Matrix2Xd>& truth, const std::vector<FrameErrors>& errors,
                               double threshold = 0.1);

}  // namespace candide
