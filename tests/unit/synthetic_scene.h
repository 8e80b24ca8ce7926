#pragma once
// A frame with a known answer: the Candide mesh textured with a reproducible random skin,
// rendered by the CPU renderer at a chosen fit over a random background.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "candide/model/shape_basis.h"

namespace candide::test {

struct SyntheticFace {
  cv::Mat skin;                 // the source texture (grey)
  Eigen::Matrix2Xd skin_points;  // the mesh's vertices in it (a frontal layout)
  cv::Mat background;

  explicit SyntheticFace(const Model& model, cv::Size frame_size = {320, 240}, int seed = 1);
  // The frame for parameters b = [θx θy θz tx ty s α…] of `basis`.
  cv::Mat render(const ShapeBasis& basis, const Eigen::VectorXd& b) const;
};

// A typical fit for a 320×240 frame: face about 110 px wide, centred, slightly turned.
Eigen::VectorXd typical_parameters(const ShapeBasis& basis);

}  // namespace candide::test
