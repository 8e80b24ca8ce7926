// The error functions: Eq. 4 and Eq. 7 as defined, and their evaluation counter.
#include <gtest/gtest.h>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "synthetic_scene.h"
#include "test_support.h"
#include "candide/texture/texture_error.h"

using namespace candide;

namespace {
struct Fixture {
  const Model& model = test::real_model();
  ShapeBasis basis{model, default_animation_units()};
  NormalizedImage image{model};
  test::SyntheticFace face{model};
  Eigen::VectorXd b = test::typical_parameters(basis);
  cv::Mat frame = face.render(basis, b);
  TextureModel texture;
  Fixture() {
    std::vector<Eigen::VectorXf> samples;
    for (int k = 0; k < 6; ++k) {
      Eigen::VectorXd bk = b;
      bk[3] += k - 2.5;
      bk[1] += 0.7 * k;
      Eigen::VectorXf x;
      image.warp(frame, project_parameters(bk, basis), x);
      samples.push_back(x);
    }
    texture = TextureModel::train(samples, 0.99);
  }
};
}  // namespace

TEST(TextureError, Eq4IsThePcaResidual) {
  Fixture f;
  ASSERT_GT(f.texture.mode_count(), 0);
  TextureError e(f.basis, f.image, f.texture);
  e.set_kind(ErrorKind::pca);
  e.set_frame(f.frame);
  Eigen::VectorXd b = f.b;
  b[4] += 3;
  Eigen::VectorXf x, xhat;
  f.image.warp(f.frame, project_parameters(b, f.basis), x);
  f.texture.reconstruct(x, xhat);
  EXPECT_NEAR(e(b), (x - xhat).squaredNorm(), 1e-3 * x.size());
  EXPECT_EQ(e.evaluations(), 1);
}

TEST(TextureError, Eq7IsTheDistanceToThePreviousReconstruction) {
  Fixture f;
  TextureError e(f.basis, f.image, f.texture);
  e.set_kind(ErrorKind::previous);
  Eigen::VectorXf reference, x;
  f.image.warp(f.frame, project_parameters(f.b, f.basis), reference);
  reference *= 0.8f;  // any reference, not only a unit-variance one
  reference.array() += 0.1f;
  e.set_reference(reference);
  e.set_frame(f.frame);
  for (int k = 0; k < 5; ++k) {
    Eigen::VectorXd b = f.b;
    b[0] += 2 * k;
    b[3] -= k;
    b[kPoseParams] += 0.1 * k;
    f.image.warp(f.frame, project_parameters(b, f.basis), x);
    // The one-pass evaluation equals ‖x(b) − x̂_{f−1}‖² computed from the stored texture.
    EXPECT_NEAR(e(b), (x - reference).squaredNorm(), 1e-4 * x.size()) << k;
  }
  EXPECT_EQ(e.evaluations(), 5);
}

TEST(TextureError, FlatTextureScoresWorst) {
  Fixture f;
  TextureError e(f.basis, f.image, f.texture);
  cv::Mat black(f.frame.size(), CV_8U, cv::Scalar(0));
  e.set_frame(black);
  for (ErrorKind k : {ErrorKind::pca, ErrorKind::previous}) {
    e.set_kind(k);
    EXPECT_DOUBLE_EQ(e(f.b), 4.0 * f.image.pixel_count());
  }
}
