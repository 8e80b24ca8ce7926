#pragma once
// The adapters' test scene: a synthetic face rendered at a known fit, and a texture model
// trained on that one true texture (the template a sequence starts from).
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "candide/geometry/projection.h"
#include "candide/model/shape_basis.h"
#include "synthetic_scene.h"
#include "test_support.h"
#include "candide/texture/normalized_image.h"
#include "candide/texture/texture_model.h"

namespace candide::test {

struct TemplateScene {
  const Model& model = real_model();
  ShapeBasis basis{model, default_animation_units()};
  SyntheticFace face{model};
  NormalizedImage image{model};
  Eigen::VectorXd truth = typical_parameters(basis);
  cv::Mat frame = face.render(basis, truth);
  TextureModel texture;

  TemplateScene() {
    Eigen::VectorXf x;
    image.warp(frame, project_parameters(truth, basis), x);
    texture = TextureModel::train({x});
  }
  // The mean distance, in pixels, of b's projected vertices to the truth's.
  double vertex_error(const Eigen::VectorXd& b) const {
    return (project_parameters(b, basis) - project_parameters(truth, basis)).colwise().norm().mean();
  }
};

}  // namespace candide::test
