#pragma once
// Where a vertex drag may send its vertex. The drag says "this vertex of the face is here, in
// the picture", so its target is a point of the picture: the cursor, brought back to the
// image's rectangle when the hand goes past the edge. Beyond the edge there is nothing to see
// a vertex against, and the least squares (fit/drag_fit.h) would stretch and turn the whole
// face to follow a target the picture cannot support (the chin dragged 400 px down on franck's
// frame 0 ended 346 px past the edge, at 3.27 times its scale, four units on their bounds).
//
// No margin beyond the edge: any margin would be a distance the face is pulled out of the
// picture for no evidence. The one exception is a vertex that is already outside (a face cut
// by the frame's edge, fitted there): its target may stay anywhere in the box spanning the
// image and its drag-start place, so grabbing it never snaps it into the picture, and no drag
// takes it farther out than it was.
#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace candide::gui {

// `cursor` and `start` (the vertex when the drag began) in image pixels, OpenCV's convention
// (integer values at pixel centres, so the picture's edges are at −0.5 and size − 0.5).
inline Eigen::Vector2d drag_target(const Eigen::Vector2d& cursor, const Eigen::Vector2d& start, cv::Size image) {
  const Eigen::Vector2d edge_lo(-0.5, -0.5), edge_hi(image.width - 0.5, image.height - 0.5);
  return cursor.cwiseMax(edge_lo.cwiseMin(start)).cwiseMin(edge_hi.cwiseMax(start));
}

}  // namespace candide::gui
