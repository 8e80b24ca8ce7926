// The geometrically normalised image: its table, its warp, its normalisation.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/synth/cpu_face_renderer.h"
#include "synthetic_scene.h"
#include "test_support.h"
#include "candide/texture/normalized_image.h"

using namespace candide;

TEST(NormalizedImage, MaskCoversMostOfTheFrame) {
  NormalizedImage ni(test::real_model());
  // The face mesh fills the 40×42 frame on both axes; its outline cuts the corners.
  EXPECT_GT(ni.pixel_count(), 1000);
  EXPECT_LT(ni.pixel_count(), 40 * 42);
}

TEST(NormalizedImage, WarpReproducesAKnownAffineWarp) {
  // Landmarks that are an affine image of the destination geometry make the piecewise
  // affine warp one affine warp: every pixel must sample I at A·(x, y) + t exactly.
  TextureSettings raw;
  raw.photometric_normalization = false;
  NormalizedImage ni(test::real_model(), raw);
  cv::Mat img = random_texture({300, 300}, 7, 1.5);
  Eigen::Matrix2d A;
  A << 3.1, 0.7, -0.4, 2.8;
  Eigen::Vector2d t(60.3, 45.8);
  Eigen::Matrix2Xd landmarks = (A * ni.frontal_vertices()).colwise() + t;
  Eigen::VectorXf x;
  ni.warp(img, landmarks, x);
  cv::Mat imgf;
  img.convertTo(imgf, CV_32F);
  double worst = 0;
  for (int k = 0; k < ni.pixel_count(); ++k) {
    cv::Point p = ni.pixel(k);
    Eigen::Vector2d q = A * Eigen::Vector2d(p.x, p.y) + t;
    cv::Mat one;
    cv::getRectSubPix(imgf, {1, 1}, cv::Point2f(float(q.x()), float(q.y())), one);  // bilinear
    worst = std::max(worst, std::abs(double(x[k]) - one.at<float>(0, 0)));
  }
  EXPECT_LT(worst, 0.02);  // float rounding only
}

TEST(NormalizedImage, PhotometricNormalizationMakesItLightingInvariant) {
  NormalizedImage ni(test::real_model());
  cv::Mat img = random_texture({300, 300}, 3, 2.0);
  Eigen::Matrix2Xd landmarks = (4.0 * ni.frontal_vertices()).array() + 50.0;
  cv::Mat darker;
  img.convertTo(darker, CV_8U, 0.5, 10);  // half the contrast, another offset
  Eigen::VectorXf a, b;
  ASSERT_TRUE(ni.warp(img, landmarks, a));
  ASSERT_TRUE(ni.warp(darker, landmarks, b));
  EXPECT_NEAR(a.mean(), 0, 1e-4);
  EXPECT_NEAR(a.squaredNorm() / a.size(), 1, 1e-3);
  EXPECT_LT((a - b).squaredNorm() / a.size(), 0.01);  // only 8-bit rounding differs
}

TEST(NormalizedImage, FlatFrameHasNoTexture) {
  NormalizedImage ni(test::real_model());
  cv::Mat black(240, 320, CV_8U, cv::Scalar(0));
  Eigen::VectorXf x;
  EXPECT_FALSE(ni.warp(black, (3.0 * ni.frontal_vertices()).array() + 20.0, x));
  EXPECT_EQ(x.cwiseAbs().maxCoeff(), 0.0f);
}

TEST(NormalizedImage, TextureOfARenderedFitMatchesTheSource) {
  // A face rendered at a fit and warped back through that fit gives the texture that the
  // source image gives through the source layout.
  const Model& m = test::real_model();
  ShapeBasis basis(m, default_animation_units());
  test::SyntheticFace face(m);
  Eigen::VectorXd b = test::typical_parameters(basis);
  cv::Mat frame = face.render(basis, b);
  NormalizedImage ni(m);
  Eigen::VectorXf from_frame, from_source;
  ni.warp(frame, project_parameters(b, basis), from_frame);
  // The source layout is the frontal mean shape; the AUs move vertices, so warp the
  // source with the same deformation in its own frontal frame.
  ni.warp(face.skin, face.skin_points, from_source);
  const double correlation = from_frame.dot(from_source) / from_frame.size();
  EXPECT_GT(correlation, 0.9);
  // And a fit 6 px off is clearly less consistent.
  Eigen::VectorXd off = b;
  off[3] += 6;
  Eigen::VectorXf shifted;
  ni.warp(frame, project_parameters(off, basis), shifted);
  EXPECT_LT(shifted.dot(from_source) / shifted.size(), correlation - 0.1);
}
