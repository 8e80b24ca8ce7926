// `candide synth --random-shape`: the drawn face has the person's proportions, so what a
// frame shows is what its truth says. The texture comes from the photo under the photo's own
// fit, and each vertex of the truth carries the photo's colour at that vertex of the photo's
// fit (the eye corner vertex the photo's eye corner, wherever the random σ puts it). Texturing
// from the random-σ mesh instead drew the photo's own face under a truth no frame showed
// (dlib's points on frame 0 agreed with the photo's, not with the truth).
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "candide/eval/ground_truth_sequence.h"
#include "candide/model/ibug68_mapping.h"
#include "candide/geometry/fit.h"
#include "candide/io/fit_json.h"
#include "test_support.h"

using namespace candide;

namespace {

// The mean absolute difference (grey levels, over B, G, R) between `a` at points `pa` and
// `b` at points `pb`, each image smoothed a little so that one pixel's rounding does not count.
double colour_difference(const cv::Mat& a, const Eigen::Matrix2Xd& pa, const cv::Mat& b, const Eigen::Matrix2Xd& pb,
                         const std::vector<int>& vertices) {
  cv::Mat sa, sb;
  cv::GaussianBlur(a, sa, cv::Size(5, 5), 1.0);
  cv::GaussianBlur(b, sb, cv::Size(5, 5), 1.0);
  double sum = 0;
  for (int v : vertices) {
    const cv::Vec3b ca = sa.at<cv::Vec3b>(cv::Point(int(std::lround(pa(0, v))), int(std::lround(pa(1, v)))));
    const cv::Vec3b cb = sb.at<cv::Vec3b>(cv::Point(int(std::lround(pb(0, v))), int(std::lround(pb(1, v)))));
    for (int c = 0; c < 3; ++c) sum += std::abs(int(ca[c]) - int(cb[c]));
  }
  return sum / (3.0 * vertices.size());
}

}  // namespace

TEST(SynthRandomShape, EachTrueVertexShowsThePhotosColourAtThatVertexOfThePhotosFit) {
  const std::string dir = test::temp_dir("synth_random_shape");
  const std::string audrey = std::string(CANDIDE_ASSETS_DIR) + "/media/audrey.jpg";
  ASSERT_NO_FATAL_FAILURE(test::make_random_shape_sequence(dir, 1, 3));
  const Model& model = test::real_model();
  const GroundTruthSequence seq = read_ground_truth_sequence(dir + "/seq", model);
  const cv::Mat frame0 = cv::imread(dir + "/seq/frames/000000.png", cv::IMREAD_COLOR);
  const cv::Mat photo = cv::imread(audrey, cv::IMREAD_COLOR);
  ASSERT_FALSE(frame0.empty());

  // Where the photo's fit puts each vertex (its own σ), and where the truth puts it.
  const Fit fit = read_fit_file(dir + "/fit.json");
  ShapeBasis photo_basis(model, seq.truth.au_codes);
  photo_basis.set_shape_parameters(shape_parameters_of(fit, model));
  const Eigen::Matrix2Xd photo_points = project_parameters(fit_to_parameters(fit, photo_basis), photo_basis);
  const Eigen::Matrix2Xd& truth = seq.truth.vertices[0];

  // The inner face's vertices that anchor iBUG points (eyes, nose, mouth), away from the
  // outline where the background shows.
  std::vector<int> inner;
  for (int k = 27; k < kIbug68Count; ++k)
    if (std::find(inner.begin(), inner.end(), ibug68_points()[k].v[0]) == inner.end()) inner.push_back(ibug68_points()[k].v[0]);
  // The random σ moves these vertices: the test means something only if it does.
  double moved = 0;
  for (int v : inner) moved += (truth.col(v) - photo_points.col(v)).norm() / inner.size();
  EXPECT_GT(moved, 3.0) << "the random σ should move the inner vertices by several pixels";

  const double carried = colour_difference(frame0, truth, photo, photo_points, inner);
  const double left_behind = colour_difference(frame0, truth, photo, truth, inner);
  std::printf("inner vertices moved %.1f px; colour at the true vertices against the photo's fit %.1f, against the photo "
              "at the same place %.1f grey levels\n", moved, carried, left_behind);
  // Textured from the random-σ mesh, frame 0 was the photo: `left_behind` near 0 and
  // `carried` the photo's change over the move (about 30 grey levels here).
  EXPECT_LT(carried, 15.0);
  EXPECT_LT(carried, 0.5 * left_behind);
}
