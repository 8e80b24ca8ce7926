// Each adapter, started off the answer on a frame rendered from a known fit, returns it.
#include <gtest/gtest.h>

#include "candide/adapt/directed_search.h"
#include "candide/adapt/exhaustive_search.h"
#include "candide/io/gradient_file.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "template_scene.h"

using namespace candide;

namespace {

struct Scene : test::TemplateScene {
  // 5° on every rotation, 8 px on each translation, 10 % on the scale, 0.1 on the AUs.
  Eigen::VectorXd offset_start() const {
    Eigen::VectorXd b = truth;
    b[0] += 5; b[1] -= 5; b[2] += 5;
    b[3] += 8; b[4] -= 8;
    b[5] *= 1.10;
    for (int j = 0; j < basis.free_count(); ++j) b[kPoseParams + j] += (j % 2 ? -0.1 : 0.1);
    return b;
  }
  // The frame to fit, started from offset_start().
  AdaptInput offset_input() const {
    AdaptInput in;
    in.gray = &frame;
    in.start = offset_start();
    return in;
  }
};

// Tolerances: rotations in degrees, translations in pixels, scale as a fraction; an AU's
// error is judged by what it does in the image — the largest displacement it causes at any
// vertex, in pixels — since the 40×42 texture (about 3 frame pixels per texel here) cannot
// resolve a unit finer than about a pixel of motion.
void expect_close(const ShapeBasis& basis, const Eigen::VectorXd& b, const Eigen::VectorXd& truth, double deg,
                  double px, double scale_frac, double au_px) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(b[i], truth[i], deg) << "rotation " << i;
  for (int i = 3; i < 5; ++i) EXPECT_NEAR(b[i], truth[i], px) << "translation " << i;
  EXPECT_NEAR(b[5], truth[5], scale_frac * truth[5]);
  for (int j = 0; j < basis.free_count(); ++j) {
    Eigen::Map<const Eigen::Matrix3Xd> d(basis.animation_basis().col(j).data(), 3, basis.vertex_count());
    const double px_per_unit = truth[5] * d.topRows(2).colwise().norm().maxCoeff();
    EXPECT_LT(std::abs(b[kPoseParams + j] - truth[kPoseParams + j]) * px_per_unit, au_px)
        << "AU " << basis.unit_codes()[j] << ": " << b[kPoseParams + j] << " vs " << truth[kPoseParams + j];
  }
}

}  // namespace

TEST(ExhaustiveSearch, RecoversTheKnownFitWithEq4) {
  Scene s;
  TextureError error(s.basis, s.image, s.texture);
  ExhaustiveSettings settings;
  settings.error = ErrorKind::pca;
  ExhaustiveSearch search(error, settings);
  AdaptInput in = s.offset_input();
  const double start_error = s.vertex_error(in.start);
  AdaptResult r = search.adapt(in);
  std::cout << "exhaustive: vertex error " << start_error << " px -> " << s.vertex_error(r.b) << " px, "
            << r.evaluations << " evaluations, T = " << search.last_steps() << "\n";
  expect_close(s.basis, r.b, s.truth, 1.0, 0.5, 0.01, 1.0);
  EXPECT_LT(s.vertex_error(r.b), 0.5);
}

TEST(ExhaustiveSearch, RecoversTheKnownFitWithEq7) {
  // Eq. 7 compares with the previous frame's reconstruction: here the same face at the
  // truth, so the minimum is again the truth.
  Scene s;
  TextureError error(s.basis, s.image, s.texture);
  ExhaustiveSearch search(error);  // default: Eq. 7
  AdaptInput in;
  in.gray = &s.frame;
  in.previous_gray = &s.frame;
  in.start = s.offset_start();
  Eigen::VectorXf reference;
  s.image.warp(s.frame, project_parameters(s.truth, s.basis), reference);
  in.previous_reconstruction = &reference;
  AdaptResult r = search.adapt(in);
  expect_close(s.basis, r.b, s.truth, 1.0, 0.5, 0.01, 1.0);
}

TEST(ExhaustiveSearch, StopsWhenCancelled) {
  Scene s;
  TextureError error(s.basis, s.image, s.texture);
  ExhaustiveSearch search(error);
  CancelToken cancel;
  cancel.request();
  AdaptInput in = s.offset_input();
  AdaptResult r = search.adapt(in, &cancel);
  EXPECT_EQ(r.status, AdaptStatus::cancelled);
  EXPECT_LE(r.evaluations, 1);
}

TEST(DirectedSearch, RecoversTheKnownFit) {
  Scene s;
  TextureError error(s.basis, s.image, s.texture);
  GradientMatrix G = GradientMatrix::train(error, {s.frame}, {s.truth});
  DirectedSearch aam(error, G);
  AdaptInput in = s.offset_input();
  const double start_error = s.vertex_error(in.start);
  AdaptResult r = aam.adapt(in);
  std::cout << "aam: vertex error " << start_error << " px -> " << s.vertex_error(r.b) << " px, " << r.evaluations
            << " evaluations, " << r.error_history.size() - 1 << " iterations\n";
  expect_close(s.basis, r.b, s.truth, 1.0, 0.5, 0.01, 1.0);
}

TEST(DirectedSearch, GradientSavesAndLoads) {
  Scene s;
  TextureError error(s.basis, s.image, s.texture);
  GradientMatrix G = GradientMatrix::train(error, {s.frame}, {s.truth});
  const std::string path = test::temp_dir("gradient") + "/aam.bin";
  save_gradient_matrix(path, G.G());
  GradientMatrix back;
  back.set(load_gradient_matrix(path));
  EXPECT_TRUE(back.G().isApprox(G.G()));
  EXPECT_TRUE(back.pseudo_inverse().isApprox(G.pseudo_inverse(), 1e-4f));
}
