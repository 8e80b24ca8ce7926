// The optimised warp (table of triangle runs, four or eight pixels per vector, sums fused
// into the sampling) against the straightforward definition: for every mask pixel, find its
// covering triangle in the frontal geometry, map the pixel centre through the barycentric
// weights onto the current vertices in double precision, clamp to the frame, and sample
// bilinearly. Any lane, tail or accumulator mistake would show up as a wrong pixel or sum.
// Every kernel this machine can run (scalar, SSE2, AVX2) is checked, on a whole frame and on
// a view into a larger one (rows further apart than they are wide), and the kernels must
// agree with one another bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>
#include <opencv2/imgproc.hpp>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/model/shape_basis.h"
#include "synthetic_scene.h"
#include "test_support.h"
#include "candide/texture/normalized_image.h"
#include "candide/texture/warp_kernels.h"

using namespace candide;

namespace {

// A smooth 8-bit image (low-frequency pattern), so float position round-off moves a sample
// by far less than the tolerance while a wrong position moves it by much more.
cv::Mat smooth_image(cv::Size size) {
  cv::Mat img(size, CV_8UC1);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      img.at<uint8_t>(y, x) = cv::saturate_cast<uint8_t>(128 + 70 * std::sin(x / 9.0) * std::cos(y / 11.0) +
                                                         40 * std::sin((x + 2 * y) / 17.0));
  return img;
}

// The reference value of mask pixel k: the definition, evaluated per pixel in double.
double reference_sample(const Model& model, const NormalizedImage& ni, const cv::Mat& img,
                        const Eigen::Matrix2Xd& landmarks, int k) {
  const cv::Point p = ni.pixel(k);
  const Eigen::Matrix2Xd& F = ni.frontal_vertices();
  double best_z = -std::numeric_limits<double>::infinity();
  Eigen::Vector2d q(-1, -1);
  for (const auto& t : model.triangles) {  // the nearest covering triangle, as a z-buffer
    const Eigen::Vector2d A = F.col(t[0]), B = F.col(t[1]), C = F.col(t[2]);
    const double det = (B.x() - A.x()) * (C.y() - A.y()) - (C.x() - A.x()) * (B.y() - A.y());
    if (std::abs(det) < 1e-12) continue;
    const double wb = ((p.x - A.x()) * (C.y() - A.y()) - (C.x() - A.x()) * (p.y - A.y())) / det;
    const double wc = ((B.x() - A.x()) * (p.y - A.y()) - (p.x - A.x()) * (B.y() - A.y())) / det;
    const double wa = 1 - wb - wc;
    if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
    const double z = wa * model.mean[3 * t[0] + 2] + wb * model.mean[3 * t[1] + 2] + wc * model.mean[3 * t[2] + 2];
    if (z > best_z) {
      best_z = z;
      q = wa * landmarks.col(t[0]) + wb * landmarks.col(t[1]) + wc * landmarks.col(t[2]);
    }
  }
  const double qx = std::clamp(q.x(), 0.0, img.cols - 1 - 1e-3), qy = std::clamp(q.y(), 0.0, img.rows - 1 - 1e-3);
  const int ix = int(qx), iy = int(qy);
  const double fx = qx - ix, fy = qy - iy;
  auto at = [&](int x, int y) { return double(img.at<uint8_t>(y, x)); };
  const double top = at(ix, iy) + fx * (at(ix + 1, iy) - at(ix, iy));
  const double bottom = at(ix, iy + 1) + fx * (at(ix + 1, iy + 1) - at(ix, iy + 1));
  return top + fy * (bottom - top);
}

struct Case {
  const char* what;
  Eigen::VectorXd b;
};

std::vector<WarpIsa> available_isas() {
  std::vector<WarpIsa> isas;
  for (WarpIsa isa : {WarpIsa::scalar, WarpIsa::sse2, WarpIsa::avx2})
    if (warp_isa_available(isa)) isas.push_back(isa);
  return isas;
}

// The same smooth pattern as a 320×240 view 7 columns and 5 rows into a wider, taller frame.
cv::Mat smooth_view(const cv::Mat& whole) {
  cv::Mat big(whole.rows + 11, whole.cols + 45, CV_8UC1, cv::Scalar(255));
  whole.copyTo(big(cv::Rect(7, 5, whole.cols, whole.rows)));
  return big(cv::Rect(7, 5, whole.cols, whole.rows));
}

std::vector<Case> cases(const ShapeBasis& basis) {
  Eigen::VectorXd typical = test::typical_parameters(basis), turned = typical, left = typical, right = typical;
  turned.head<3>() << -14, 25, -11;
  turned[kPoseParams] = 0.6;
  left[3] = 20;  // the face half out of the frame on the left: clamped samples
  left[4] = 230;
  right[3] = 305;  // and over the right and bottom edges: the last column and row are read
  right[4] = 235;
  return {{"typical", typical}, {"turned", turned}, {"off the left edge", left}, {"off the bottom right", right}};
}

}  // namespace

TEST(WarpReference, OptimisedWarpEqualsThePerPixelDefinition) {
  const Model& model = test::real_model();
  const ShapeBasis basis(model, default_animation_units());
  NormalizedImage ni(model);
  TextureSettings raw_settings;
  raw_settings.photometric_normalization = false;
  NormalizedImage raw(model, raw_settings);
  const cv::Mat whole = smooth_image({320, 240}), view = smooth_view(whole);
  ASSERT_FALSE(view.isContinuous());
  const std::vector<WarpIsa> isas = available_isas();
  ASSERT_GE(isas.size(), 1u);
  for (const Case& c : cases(basis)) {
    const Eigen::Matrix2Xd landmarks = project_parameters(c.b, basis);
    const int n = ni.pixel_count();
    Eigen::VectorXd ref(n);
    for (int k = 0; k < n; ++k) ref[k] = reference_sample(model, ni, whole, landmarks, k);
    const double mean = ref.mean(), sd = std::sqrt((ref.array() - mean).square().mean());
    Eigen::VectorXf r(n);  // a reference texture of its own for Σs·r
    for (int k = 0; k < n; ++k) r[k] = float(std::sin(0.37 * k));
    for (const cv::Mat* img : {&whole, &view}) {
      for (WarpIsa isa : isas) {
        SCOPED_TRACE(std::string(c.what) + (img == &view ? ", view into a larger frame, " : ", whole frame, ") +
                     warp_isa_name(isa));
        ni.use_isa(isa);
        raw.use_isa(isa);

        // sample(): raw intensities.
        Eigen::VectorXf s(n);
        raw.sample(*img, landmarks, s.data());
        double worst = 0;
        for (int k = 0; k < n; ++k) worst = std::max(worst, std::abs(double(s[k]) - ref[k]));
        // The table keeps its affine coefficients in float (as the warp always has), so a
        // position ~300 px from the origin is off by ~1e-4 px, i.e. ~3e-3 grey levels where
        // the image changes by 13 levels a pixel; a wrong lane or pixel is off by whole levels.
        EXPECT_LT(worst, 1e-2) << "on a 0–255 scale";

        // warp(): the normalised texture, mean and variance in double.
        Eigen::VectorXf x;
        ASSERT_TRUE(ni.warp(*img, landmarks, x));
        worst = 0;
        for (int k = 0; k < n; ++k) worst = std::max(worst, std::abs(double(x[k]) - (ref[k] - mean) / sd));
        EXPECT_LT(worst, 2e-4);  // the same position round-off over σ ≈ 40 levels

        // sample_sums(): Σs, Σs², Σs·r against the reference samples.
        const auto sums = ni.sample_sums(*img, landmarks, r.data());
        EXPECT_NEAR(sums.sum, ref.sum(), 1e-6 * ref.sum());
        EXPECT_NEAR(sums.sum_sq, ref.squaredNorm(), 1e-6 * ref.squaredNorm());
        EXPECT_NEAR(sums.dot, ref.dot(r.cast<double>()), 1e-6 * ref.squaredNorm());
      }
    }
  }
}

// The kernels do the same float operations in the same order (no fused multiply-add) and
// add the sums lane by lane in the same order, so a fit does not depend on the CPU it ran
// on. On random bytes, where any difference in position or rounding changes a sample, every
// available kernel must give the first one's floats and sums exactly.
TEST(WarpReference, EveryInstructionSetGivesTheSameFloats) {
  const Model& model = test::real_model();
  const ShapeBasis basis(model, default_animation_units());
  NormalizedImage ni(model);
  cv::Mat noise(240, 320, CV_8UC1);
  cv::RNG rng(6);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  const std::vector<WarpIsa> isas = available_isas();
  const int n = ni.pixel_count();
  Eigen::VectorXf r(n);
  for (int k = 0; k < n; ++k) r[k] = float(std::cos(0.11 * k));
  for (const Case& c : cases(basis)) {
    const Eigen::Matrix2Xd landmarks = project_parameters(c.b, basis);
    Eigen::VectorXf s0(n), x0;
    ni.use_isa(isas.front());
    ni.sample(noise, landmarks, s0.data());
    ASSERT_TRUE(ni.warp(noise, landmarks, x0));
    const auto sums0 = ni.sample_sums(noise, landmarks, r.data());
    for (WarpIsa isa : isas) {
      SCOPED_TRACE(std::string(c.what) + ", " + warp_isa_name(isa) + " against " + warp_isa_name(isas.front()));
      ni.use_isa(isa);
      Eigen::VectorXf s(n), x;
      ni.sample(noise, landmarks, s.data());
      ASSERT_TRUE(ni.warp(noise, landmarks, x));
      const auto sums = ni.sample_sums(noise, landmarks, r.data());
      int differing = 0;
      for (int k = 0; k < n; ++k) differing += (s[k] != s0[k]) + (x[k] != x0[k]);
      EXPECT_EQ(differing, 0);
      EXPECT_EQ(sums.sum, sums0.sum);
      EXPECT_EQ(sums.sum_sq, sums0.sum_sq);
      EXPECT_EQ(sums.dot, sums0.dot);
    }
  }
}
