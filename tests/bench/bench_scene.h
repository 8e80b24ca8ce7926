#pragma once
// One synthetic scene shared by the benchmarks: the real model, a 320×240 frame rendered by
// the CPU renderer at a known fit, and a 20-mode texture model (the paper's PCA case).
#include <opencv2/core.hpp>

#include "geometry/fit.h"
#include "model/shape_basis.h"
#include "texture/normalized_image.h"
#include "texture/texture_model.h"

namespace candide::bench {

struct Scene {
  Model model;
  ShapeBasis basis;
  NormalizedImage image;
  cv::Mat frame;
  Eigen::VectorXd b;
  Eigen::Matrix2Xd points;
  TextureModel pca;
  Scene();
};

Scene& scene();

}  // namespace candide::bench
