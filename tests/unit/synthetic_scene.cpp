#include "synthetic_scene.h"

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/synth/cpu_face_renderer.h"

namespace candide::test {

SyntheticFace::SyntheticFace(const Model& model, cv::Size frame_size, int seed) {
  skin = random_texture({300, 360}, seed, 2.5);
  background = random_texture(frame_size, seed + 100, 6.0);
  Fit frontal = fit_from_box(model, 30, 30, 240, 300);
  skin_points = project(frontal.pose, model.mean);
}

cv::Mat SyntheticFace::render(const ShapeBasis& basis, const Eigen::VectorXd& b) const {
  cv::Mat frame = background.clone();
  const Eigen::VectorXd g = basis.shape(b.tail(basis.free_count()));
  const Pose pose = pose_of(b);
  render_textured_mesh(basis.model(), skin, skin_points, project(pose, g), vertex_depths(pose, g), frame);
  return frame;
}

Eigen::VectorXd typical_parameters(const ShapeBasis& basis) {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(kPoseParams + basis.free_count());
  b << 4, -8, 3, 160, 125, 90, Eigen::VectorXd::Zero(basis.free_count());
  for (int j = 0; j < basis.free_count(); ++j) b[kPoseParams + j] = 0.1 * ((j % 3) - 1) + 0.15;
  return b;
}

}  // namespace candide::test
