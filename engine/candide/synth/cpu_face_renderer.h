#pragma once
// A CPU renderer of the textured Candide mesh: each triangle of the target mesh is filled,
// nearest-to-viewer first by a z-buffer, with the texture found at the same barycentric
// position in a source image. It makes frames with a known fit for tests and is the
// baseline the GL renderer is measured against.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "candide/model/model.h"

namespace candide {

// Draws into `canvas` (CV_8UC1 or CV_8UC3, same channels as `source`). `source_points` are
// the mesh's vertices in the source image (2×n); `target_points` where they go in the
// canvas; `target_depth` their depth (n, larger = nearer the viewer). Triangles facing
// away from the viewer (by their winding in the target) are not drawn.
void render_textured_mesh(const Model& model, const cv::Mat& source, const Eigen::Matrix2Xd& source_points,
                          const Eigen::Matrix2Xd& target_points, const Eigen::VectorXd& target_depth,
                          cv::Mat& canvas);

// Depth of every vertex of shape g under the rotation of pose (the z of R·P).
Eigen::VectorXd vertex_depths(const struct Pose& pose, const Eigen::VectorXd& g);

// A smooth random texture (blurred noise, contrast-stretched): a stand-in face skin with
// detail at every scale a tracker needs, reproducible from a seed.
cv::Mat random_texture(cv::Size size, int seed, double blur_sigma = 2.0);

}  // namespace candide
