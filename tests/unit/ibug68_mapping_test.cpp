// The iBUG-68 → Candide-3 mapping: checked against the real model's geometry (left/right
// mirror pairs, which side of the face each point is on, points on mesh edges), and used as
// an initial fit: 68 points projected from a known fit, written as a .pts and read back,
// give back that fit.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "candide/fit/shape_from_landmarks.h"
#include "candide/geometry/fit.h"
#include "candide/io/fit_json.h"
#include "candide/model/ibug68_mapping.h"
#include "candide/fit/landmark_fit.h"
#include "candide/fit/landmark_start.h"
#include "candide/io/ljson_file.h"
#include "candide/model/mesh_edges.h"
#include "candide/io/pts_file.h"
#include "test_support.h"
#include "candide/util/input_error.h"

using namespace candide;

namespace {

const ShapeBasis& basis() {
  static const ShapeBasis b(test::real_model(), default_animation_units());
  return b;
}

// iBUG's own left/right symmetry (0-based indices): point k's mirror image.
int ibug_mirror(int k) {
  if (k <= 16) return 16 - k;                    // jaw
  if (k <= 26) return 43 - k;                    // brows 17–21 ↔ 26–22
  if (k <= 30) return k;                         // nose ridge
  if (k <= 35) return 66 - k;                    // nose base 31–35
  if (k <= 39) return 81 - k;                    // eyes: 36–39 ↔ 45–42
  if (k <= 41) return 87 - k;                    // 40 ↔ 47, 41 ↔ 46
  if (k <= 45) return 81 - k;
  if (k <= 47) return 87 - k;
  if (k <= 54) return 102 - k;                   // outer lips 48–54 ↔ 54–48
  if (k <= 59) return 114 - k;                   // 55–59 ↔ 59–55
  if (k <= 64) return 124 - k;                   // inner lips 60–64
  return 132 - k;                                // 65–67
}

// The rest shape (ḡ) in model units, 3×n.
Eigen::Matrix3Xd rest_vertices() {
  const Model& m = test::real_model();
  return Eigen::Map<const Eigen::Matrix3Xd>(m.mean.data(), 3, m.vertex_count());
}

Eigen::VectorXd known_b(int variant) {
  Eigen::VectorXd b(12);
  if (variant == 0)
    b << 6, -12, 4, 170, 140, 100, 0.3, -0.2, 0.2, 0.1, -0.25, 0.3;
  else
    b << -10, 22, -8, 205.5, 128.25, 135, 0.6, 0.4, -0.3, -0.2, 0.3, -0.4;
  return b;
}

}  // namespace

TEST(Ibug68Mapping, EveryPointIsAnAffineBlendOfNearbyFaceVertices) {
  // Each point: its anchor and two vertices within two mesh rings of its anatomical vertices
  // (so within three of the anchor: the far end of an edge it lay on is one), all on triangles,
  // weights summing to 1 (else a blend would not follow a translation) and none so large
  // that a unit's small move of one vertex would throw the point far.
  const Model& model = test::real_model();
  const std::vector<int> unused = model.unused_vertices();
  std::vector<std::set<int>> ring(model.vertex_count());
  for (const auto& [a, b] : mesh_edges(model.triangles)) {
    ring[a].insert(b);
    ring[b].insert(a);
  }
  for (int k = 0; k < kIbug68Count; ++k) {
    SCOPED_TRACE(ibug68_points()[k].what);
    const Ibug68Point& p = ibug68_points()[k];
    double sum = 0;
    for (int j = 0; j < 3; ++j) {
      const int v = p.v[j];
      ASSERT_GE(v, 0);
      ASSERT_LT(v, model.vertex_count());
      EXPECT_TRUE(std::find(unused.begin(), unused.end(), v) == unused.end()) << v << " belongs to no triangle";
      EXPECT_LE(std::abs(p.w[j]), 1.5) << v;
      sum += p.w[j];
      if (j == 0 || v == p.v[0]) continue;
      std::set<int> reach{p.v[0]};
      for (int step = 0; step < 3; ++step) {
        std::set<int> next = reach;
        for (int r : reach) next.insert(ring[r].begin(), ring[r].end());
        reach = next;
      }
      EXPECT_TRUE(reach.count(v)) << v << " is not within three rings of the anchor " << p.v[0];
    }
    EXPECT_NEAR(sum, 1.0, 1e-5);
  }
}

// The mapping against an independent reference: 68 iBUG points placed by hand on the still
// franck_02045.jpg (tests/data/franck_02045_ibug68.pts, read off the pixels at 3–8× zoom,
// about ±2–3 px where the edges are clear). The fit of the still to them (σ fitted too, as
// --init-landmarks does) must put every mapped point near its hand-placed one. The jaw is
// weighted 0 and not checked: iBUG's jaw is the silhouette, Candide's outline vertices are
// flesh points (see ibug68_mapping.cpp), and this still's lower jaw is low in contrast.
// Measured: mean 2.9 px for the eyes, 4.1 the lips, 5.5 the brows, 6.6 the nose (the mean
// Candide nose is longer than this one's), no inner point beyond 13 px; a point mapped to
// the wrong vertex (another eye corner, the other lid, a lip point's mirror) lands 15–40 px
// off on this 250 px face, since the mesh cannot bend to reach it.
TEST(Ibug68Mapping, MappedPointsOfAFitMatchPointsPlacedByHand) {
  const std::string path = std::string(CANDIDE_TEST_DATA) + "/franck_02045_ibug68.pts";
  const Eigen::Matrix2Xd hand = read_pts(path);
  ASSERT_EQ(hand.cols(), 68);
  const Eigen::MatrixXd blend = ibug68_blend_matrix(113);
  ShapeFitSettings s;
  s.blend = blend;
  LandmarkFrame frame;
  frame.points = hand;
  frame.weights.assign(68, 1.0);
  for (int k = 0; k <= 16; ++k) frame.weights[k] = 0;  // the jaw
  const ShapeFitResult fit = fit_shape_to_frames(basis(), {frame}, s);
  ShapeBasis person = basis();
  person.set_shape_parameters(fit.sigma);
  const Eigen::Matrix2Xd mapped = ibug68_from_vertices(project_parameters(fit.b[0], person));
  const Eigen::VectorXd d = (mapped - hand).colwise().norm().transpose();
  auto group_mean = [&](int a, int b) { return d.segment(a, b - a + 1).mean(); };
  std::printf("hand vs mapped, mean px: brows %.2f, nose %.2f, eyes %.2f, lips %.2f; worst inner point %.2f\n",
              group_mean(17, 26), group_mean(27, 35), group_mean(36, 47), group_mean(48, 67), d.tail(51).maxCoeff());
  EXPECT_LT(group_mean(36, 47), 3.5) << "eyes";
  EXPECT_LT(group_mean(17, 26), 6.5) << "brows";
  EXPECT_LT(group_mean(27, 35), 7.5) << "nose";
  EXPECT_LT(group_mean(48, 67), 5.0) << "lips";
  for (int k = 17; k < 68; ++k) EXPECT_LT(d[k], 14.0) << ibug68_points()[k].what;

  // A table with one classic slip — each eye's inner and outer corners exchanged — must be
  // caught: the mesh cannot stretch an eye inside out, so the eye points end far off.
  Eigen::MatrixXd slipped = blend;
  for (auto [a, b] : {std::pair{36, 39}, std::pair{42, 45}}) {
    slipped.row(a) = blend.row(b);
    slipped.row(b) = blend.row(a);
  }
  s.blend = slipped;
  const ShapeFitResult wrong = fit_shape_to_frames(basis(), {frame}, s);
  ShapeBasis wrong_person = basis();
  wrong_person.set_shape_parameters(wrong.sigma);
  const Eigen::Matrix2Xd wrong_mapped = project_parameters(wrong.b[0], wrong_person) * slipped.transpose();
  const double wrong_eyes = (wrong_mapped - hand).colwise().norm().segment(36, 12).mean();
  EXPECT_GT(wrong_eyes, 2 * group_mean(36, 47)) << "the slipped table fits the eyes as well";
}

TEST(Ibug68Mapping, MirrorPairsAreMirrorImagesOnTheModel) {
  // The model is left/right symmetric, so if the table is right, iBUG point k and its mirror
  // land at (x, y, z) and (−x, y, z) on the rest shape; a point given the wrong side's
  // vertex, or a wrong neighbour, breaks this.
  const Eigen::Matrix3Xd g = rest_vertices() * ibug68_blend_matrix(test::real_model().vertex_count()).transpose();
  for (int k = 0; k < kIbug68Count; ++k) {
    SCOPED_TRACE(ibug68_points()[k].what);
    const int m = ibug_mirror(k);
    ASSERT_EQ(ibug_mirror(m), k);
    EXPECT_NEAR(g(0, k), -g(0, m), 1e-9);
    EXPECT_NEAR(g(1, k), g(1, m), 1e-9);
    EXPECT_NEAR(g(2, k), g(2, m), 1e-9);
    if (m == k) {
      EXPECT_NEAR(g(0, k), 0.0, 1e-9) << "a midline point";
    }
  }
}

TEST(Ibug68Mapping, PointsSitWhereIbugPutsThem) {
  const Eigen::Matrix3Xd g = rest_vertices() * ibug68_blend_matrix(test::real_model().vertex_count()).transpose();
  // The subject's right (jaw 0–7, right brow, right eye, right mouth corner) is the model's −x.
  for (int k : {0, 3, 5, 7, 17, 19, 21, 36, 39, 48, 60}) EXPECT_LT(g(0, k), 0) << k;
  // Top to bottom: brows above eyes above the nose tip above the mouth above the chin.
  EXPECT_GT(g(1, 19), g(1, 37));
  EXPECT_GT(g(1, 37), g(1, 30));
  EXPECT_GT(g(1, 30), g(1, 51));
  EXPECT_GT(g(1, 51), g(1, 57));
  for (int k = 0; k < kIbug68Count; ++k) {
    if (k != 8) {
      EXPECT_GT(g(1, k), g(1, 8)) << "point " << k << " is below the chin";
    }
  }
  // Eye corners: the outer one further out than the inner; the jaw widest at its top.
  EXPECT_LT(g(0, 36), g(0, 39));
  EXPECT_GT(g(0, 45), g(0, 42));
  for (int k = 1; k <= 8; ++k) EXPECT_GE(g(0, k), g(0, k - 1)) << "the jaw narrows toward the chin";
  // The jaw points go down from the ear to the chin.
  for (int k = 1; k <= 8; ++k) EXPECT_LT(g(1, k), g(1, k - 1));
}

TEST(Ibug68Mapping, A68PointPtsFileGivesBackTheFit) {
  const std::string dir = test::temp_dir("ibug68_round_trip");
  for (int v = 0; v < 2; ++v) {
    SCOPED_TRACE(v);
    const Eigen::VectorXd truth = known_b(v);
    const Eigen::Matrix2Xd points = ibug68_from_vertices(project_parameters(truth, basis()));
    ASSERT_EQ(points.cols(), 68);
    const std::string path = dir + "/face" + std::to_string(v) + ".pts";
    write_pts(path, points);
    ASSERT_EQ(read_pts(path).cols(), 68);
    const Eigen::VectorXd b = fit_to_parameters(start_from_landmark_files(basis(), {path}, ShapeMode::fixed).fits.at(0), basis());
    // The file holds 9 significant digits; the pose comes back to well under a hundredth.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(b[k], truth[k], 1e-3) << "rotation " << k;
    for (int k = 3; k < 5; ++k) EXPECT_NEAR(b[k], truth[k], 1e-3) << "translation " << k;
    EXPECT_NEAR(b[5], truth[5], 1e-3) << "scale";
    for (int k = 6; k < b.size(); ++k) EXPECT_NEAR(b[k], truth[k], 1e-3) << basis().unit_codes()[k - 6];
  }
}

TEST(Ibug68Mapping, NoisyPointsGiveAClosePose) {
  // 1 px of Gaussian noise per coordinate on a face 135 px per model unit (about 165 px wide),
  // as a careful annotator or a good detector would give. Over 300 draws the worst errors
  // measured were 1.26° and 0.61 px; 20 draws are held to 2° and 1 px.
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Eigen::VectorXd truth = known_b(1);
  double worst_angle = 0, worst_px = 0;
  for (int draw = 0; draw < 20; ++draw) {
    Eigen::Matrix2Xd points = ibug68_from_vertices(project_parameters(truth, basis()));
    for (int k = 0; k < points.cols(); ++k) points.col(k) += Eigen::Vector2d(noise(rng), noise(rng));
    const Eigen::VectorXd b = fit_blended_landmarks(basis(), ibug68_blend_matrix(113), points).b;
    for (int k = 0; k < 3; ++k) worst_angle = std::max(worst_angle, std::abs(b[k] - truth[k]));
    for (int k = 3; k < 5; ++k) worst_px = std::max(worst_px, std::abs(b[k] - truth[k]));
  }
  EXPECT_LT(worst_angle, 2.0);
  EXPECT_LT(worst_px, 1.0);
}

TEST(Ibug68Mapping, A68PointLjsonFileGivesBackTheFit) {
  const std::string dir = test::temp_dir("ibug68_ljson");
  const Eigen::VectorXd truth = known_b(0);
  LjsonLandmarks l;
  l.points = ibug68_from_vertices(project_parameters(truth, basis()));
  l.labels.push_back({"face", {}});
  for (int k = 0; k < 68; ++k) l.labels[0].mask.push_back(k);
  write_ljson(dir + "/face.ljson", l);
  const Eigen::VectorXd b = fit_to_parameters(start_from_landmark_files(basis(), {dir + "/face.ljson"}, ShapeMode::fixed).fits.at(0), basis());
  EXPECT_LT((b.head(6) - truth.head(6)).cwiseAbs().maxCoeff(), 1e-4);  // 17-digit JSON numbers
}

TEST(Ibug68Mapping, OtherPointCountsAreOneSentence) {
  const std::string dir = test::temp_dir("ibug68_counts");
  const Eigen::Matrix2Xd points = ibug68_from_vertices(project_parameters(known_b(0), basis()));
  for (int n : {67, 69, 112, 0}) {
    const std::string path = dir + "/n" + std::to_string(n) + ".pts";
    write_pts(path, points.leftCols(std::min(n, 68)).replicate(1, 2).leftCols(n));
    test::expect_input_error([&] { start_from_landmark_files(basis(), {path}, ShapeMode::fixed).fits.at(0); }, path,
                             "has " + std::to_string(n) + " points; expected 113 (Candide-3) or 68 (iBUG)");
  }
  EXPECT_THROW(ibug68_blend_matrix(112), InputError);
}

TEST(Ibug68Mapping, FitCommandTakesA68PointFile) {
  const std::string dir = test::temp_dir("ibug68_fit_cli");
  const Eigen::VectorXd truth = known_b(0);
  write_pts(dir + "/face.pts", ibug68_from_vertices(project_parameters(truth, basis())));
  // Any image will do: without --model-dir `fit` writes the landmark fit as it is.
  const std::string image = std::string(CANDIDE_ASSETS_DIR) + "/media/franck_01829.jpg";
  auto r = test::run_candide("fit '" + image + "' --init-landmarks " + dir + "/face.pts -o " + dir + "/fit.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Eigen::VectorXd b = fit_to_parameters(read_fit_file(dir + "/fit.json"), basis());
  EXPECT_LT((b.head(6) - truth.head(6)).cwiseAbs().maxCoeff(), 1e-3);
  test::write_text(dir + "/short.pts", "version: 1\nn_points: 2\n{\n1 1\n2 2\n}\n");
  r = test::run_candide("fit '" + image + "' --init-landmarks " + dir + "/short.pts -o " + dir + "/fit2.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("has 2 points; expected 113 (Candide-3) or 68 (iBUG)."), std::string::npos) << r.err;
}
