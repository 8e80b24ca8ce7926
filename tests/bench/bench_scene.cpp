#include "bench_scene.h"

#include <random>

#include "geometry/projection.h"
#include "model/wfm_reader.h"
#include "synth/cpu_face_renderer.h"

namespace candide::bench {

Scene::Scene()
    : model(read_model_file(std::string(CANDIDE_ASSETS_DIR) + "/candide3.wfm")),
      basis(model, default_animation_units()),
      image(model) {
  cv::Mat skin = random_texture({300, 360}, 1, 2.5);
  frame = random_texture({320, 240}, 2, 6.0);
  const Fit frontal = fit_from_box(model, 30, 30, 240, 300);
  b = Eigen::VectorXd::Zero(kPoseParams + basis.free_count());
  b << 4, -8, 3, 160, 125, 90, 0.1, 0.2, 0, 0.1, -0.1, 0.2;
  const Eigen::VectorXd g = basis.shape(b.tail(basis.free_count()));
  points = project(pose_of(b), g);
  render_textured_mesh(model, skin, project(frontal.pose, model.mean), points, vertex_depths(pose_of(b), g), frame);
  // 20 modes from perturbed fits of the frame: the size of model the paper's 0.3 ms PCA
  // step stands for.
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0, 1);
  std::vector<Eigen::VectorXf> samples;
  for (int k = 0; k < 40; ++k) {
    Eigen::VectorXd bk = b;
    for (int i = 0; i < 6; ++i) bk[i] += n(rng) * (i == 5 ? 2.0 : 1.5);
    Eigen::VectorXf x;
    image.warp(frame, project_parameters(bk, basis), x);
    samples.push_back(x);
  }
  pca = TextureModel::train(samples, 0.999, 20);
}

Scene& scene() {
  static Scene s;
  return s;
}

}  // namespace candide::bench
