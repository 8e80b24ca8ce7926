// The vertex drag's least squares on the real Candide-3 file, at the fit the GUI's drag tests
// start from (franck.mp4's first frame after the Haar Auto-fit: frontal, 115.6 px per model
// unit, the mean shape). First what the model allows: which units move the outer eye corner,
// and how much a pose change that moves it must move the rest of the face; then what the
// drag does with the shape locked and unlocked.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cstdio>

#include "candide/fit/drag_fit.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "test_support.h"

namespace candide::test {
namespace {

constexpr int kOuterEyeCorner = 53, kChin = 10;

Eigen::VectorXd franck_start() {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(kPoseParams + 6);
  b.head(kPoseParams) << 0, 0, 0, 198.0, 138.96088524590164, 115.60655737704917;
  return b;
}

double face_width(const Eigen::Matrix2Xd& p) { return p.row(0).maxCoeff() - p.row(0).minCoeff(); }

// Vertices farther than a third of the face width from `vertex` (a "far" vertex in the drag targets, README "The annotation GUI").
std::vector<int> far_vertices(const Eigen::Matrix2Xd& p, int vertex) {
  std::vector<int> far;
  for (int i = 0; i < p.cols(); ++i)
    if ((p.col(i) - p.col(vertex)).norm() > face_width(p) / 3) far.push_back(i);
  return far;
}

double far_move(const Eigen::Matrix2Xd& a, const Eigen::Matrix2Xd& b, int vertex) {
  double worst = 0;
  for (int i : far_vertices(a, vertex)) worst = std::max(worst, (b.col(i) - a.col(i)).norm());
  return worst;
}

// A lower bound on min over δ of max_{far i} ‖J_i δ‖ subject to J_v δ = move: the smallest
// move of the far face that any small change δ of the Jacobian's parameters needs to move
// vertex v by `move`. For weights w ≥ 0 with Σw = 1, the largest far move is at least the
// weighted RMS, and the constrained weighted least squares gives that RMS's minimum; Lawson's
// reweighting drives the bound up to the minimum itself.
double far_motion_floor(const Eigen::MatrixXd& J, const std::vector<int>& far, int v, const Eigen::Vector2d& move) {
  const int p = static_cast<int>(J.cols());
  Eigen::VectorXd w = Eigen::VectorXd::Constant(static_cast<int>(far.size()), 1.0 / far.size());
  double bound = 0;
  for (int round = 0; round < 500; ++round) {
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(p + 2, p + 2);
    for (size_t k = 0; k < far.size(); ++k)
      K.topLeftCorner(p, p) += w[k] * J.middleRows(2 * far[k], 2).transpose() * J.middleRows(2 * far[k], 2);
    K.topLeftCorner(p, p).diagonal().array() += 1e-12;  // a unit no far vertex sees is free
    K.block(p, 0, 2, p) = J.middleRows(2 * v, 2);
    K.block(0, p, p, 2) = J.middleRows(2 * v, 2).transpose();
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(p + 2);
    rhs.tail(2) = move;
    const Eigen::VectorXd delta = K.fullPivLu().solve(rhs).head(p);
    Eigen::VectorXd m(w.size());
    for (size_t k = 0; k < far.size(); ++k) m[k] = (J.middleRows(2 * far[k], 2) * delta).norm();
    bound = std::max(bound, std::sqrt((w.array() * m.array().square()).sum()));
    if (m.maxCoeff() <= bound * 1.001 + 1e-9) break;
    w = w.cwiseProduct(m) / w.dot(m);
  }
  return bound;
}

TEST(DragFit, NoCandideAnimationUnitMovesTheOuterEyeCornerOnlyEyeShapeUnitsDo) {
  const Model& model = real_model();
  for (const DeformationUnit& u : model.animation_units)
    EXPECT_EQ(u.delta.segment<3>(3 * kOuterEyeCorner).norm(), 0.0) << u.code << " " << u.name;
  std::vector<std::string> moving;
  for (const DeformationUnit& u : model.shape_units)
    if (u.delta.segment<3>(3 * kOuterEyeCorner).norm() > 0) moving.push_back(u.name);
  std::string list;
  for (const auto& n : moving) list += " '" + n + "'";
  std::printf("of %zu animation units none moves vertex %d; of %zu shape units these do:%s\n",
              model.animation_units.size(), kOuterEyeCorner, model.shape_units.size(), list.c_str());
  EXPECT_EQ(moving.size(), 4u);
}

TEST(DragFit, MovingTheEyeCornerBySevenPixelsThroughPoseMovesTheFarFaceAsMuch) {
  // Linearised at the drag's start: the far face's least possible move for a 7 px move of the
  // eye corner, with the pose and six AUs (shape locked), with the pose and all 65 Candide-3
  // AUs, and with the shape units too.
  ShapeBasis basis(real_model(), default_animation_units());
  const Eigen::VectorXd b = franck_start();
  const Eigen::Matrix2Xd p = project_parameters(b, basis);
  const std::vector<int> far = far_vertices(p, kOuterEyeCorner);
  const Eigen::VectorXd g = basis.shape(b.tail(6));
  const Eigen::Vector2d move(0, 7);
  const double locked = far_motion_floor(projection_jacobian(pose_of(b), g, basis.animation_basis()), far, kOuterEyeCorner, move);
  Eigen::MatrixXd all(g.size(), real_model().animation_units.size());
  for (size_t j = 0; j < real_model().animation_units.size(); ++j) all.col(j) = real_model().animation_units[j].delta;
  const double all_aus = far_motion_floor(projection_jacobian(pose_of(b), g, all), far, kOuterEyeCorner, move);
  Eigen::MatrixXd with_shape(g.size(), 6 + basis.shape_basis().cols());
  with_shape << basis.animation_basis(), basis.shape_basis();
  const double unlocked = far_motion_floor(projection_jacobian(pose_of(b), g, with_shape), far, kOuterEyeCorner, move);
  std::printf("a 7 px move of the eye corner moves a far vertex (of %zu) by at least: %.3f px with pose + 6 AUs, "
              "%.3f px with pose + all AUs, %.3f px with the shape units too\n",
              far.size(), locked, all_aus, unlocked);
  EXPECT_GT(locked, 6.5);   // so with the shape locked, "at the cursor" and "far ≤ 1 px" exclude each other
  EXPECT_GT(all_aus, 6.5);  // and no choice of AUs would change that
  EXPECT_LT(unlocked, 0.01);
}

TEST(DragFit, EyeCornerWithTheShapeLockedHoldsTheFarFaceAndSaysSo) {
  ShapeBasis basis(real_model(), default_animation_units());
  const Eigen::VectorXd b = franck_start();
  const Eigen::Matrix2Xd before = project_parameters(b, basis);
  const Eigen::Vector2d cursor = before.col(kOuterEyeCorner) + Eigen::Vector2d(0, 7);
  const DragFitResult held = fit_vertex_drag(basis, b, kOuterEyeCorner, cursor, {}, false);
  const Eigen::Matrix2Xd after = project_parameters(held.b, basis);
  const double far = far_move(before, after, kOuterEyeCorner);
  const double turn = (held.b.head(3) - b.head(3)).cwiseAbs().maxCoeff();
  DragFitSettings no_hold;
  no_hold.hold_weight = 0;
  const DragFitResult free = fit_vertex_drag(basis, b, kOuterEyeCorner, cursor, {}, false, no_hold);
  const double free_far = far_move(before, project_parameters(free.b, basis), kOuterEyeCorner);
  std::printf("shape locked: held %d, eye corner moved %.2f of 7 px (miss %.2f), far ≤ %.3f px, rotations ≤ %.2f°; "
              "without the hold: miss %.2f, far %.2f px\n",
              held.held_by_face, 7 - held.dragged_miss, held.dragged_miss, far, turn, free.dragged_miss, free_far);
  EXPECT_TRUE(held.held_by_face);
  EXPECT_LE(far, 1.0);
  EXPECT_LE(turn, 2.0);
  // It still goes toward the cursor, about as far as the hold lets it: the far face moves
  // ≥ 6.9/7 px per pixel the corner moves, and may move 0.5 px.
  EXPECT_GT(7 - held.dragged_miss, 0.4);
  EXPECT_GT(free_far, 5.0);          // the hold is what keeps the face: without it the drag moves it
}

TEST(DragFit, EyeCornerWithTheShapeUnlockedReachesTheCursorAlone) {
  ShapeBasis basis(real_model(), default_animation_units());
  const Eigen::VectorXd b = franck_start();
  const Eigen::Matrix2Xd before = project_parameters(b, basis);
  const Eigen::Vector2d cursor = before.col(kOuterEyeCorner) + Eigen::Vector2d(0, 7);
  const DragFitResult r = fit_vertex_drag(basis, b, kOuterEyeCorner, cursor, {}, true);
  ShapeBasis after_basis = basis;
  after_basis.set_shape_parameters(r.sigma);
  const Eigen::Matrix2Xd after = project_parameters(r.b, after_basis);
  const double far = far_move(before, after, kOuterEyeCorner);
  const double turn = (r.b.head(3) - b.head(3)).cwiseAbs().maxCoeff();
  std::printf("shape unlocked: held %d, miss %.2f px, far ≤ %.3f px, rotations ≤ %.2f°\n", r.held_by_face, r.dragged_miss,
              far, turn);
  EXPECT_FALSE(r.held_by_face);
  EXPECT_LE(r.dragged_miss, 1.0);
  EXPECT_LE(far, 1.0);
  EXPECT_LE(turn, 2.0);
}

TEST(DragFit, EveryHeldDragKeepsTheFarFaceAndTheHead) {
  // Every vertex dragged 7 px up, down, left and right with the shape locked. Those no free
  // AU moves are held: their far face stays within 1 px and the head turns < 2°. Those an AU
  // moves are solved as before; their figures are printed (the far face can still follow
  // them, since a pose change costs less than the AU pulls).
  ShapeBasis basis(real_model(), default_animation_units());
  const Eigen::VectorXd b = franck_start();
  const Eigen::Matrix2Xd before = project_parameters(b, basis);
  const Eigen::Vector2d moves[] = {{0, 7}, {0, -7}, {7, 0}, {-7, 0}};
  int held = 0, free = 0;
  double held_far = 0, held_turn = 0, free_far = 0, free_turn = 0;
  for (int v = 0; v < before.cols(); ++v)
    for (const Eigen::Vector2d& move : moves) {
      const DragFitResult r = fit_vertex_drag(basis, b, v, before.col(v) + move, {}, false);
      const double far = far_move(before, project_parameters(r.b, basis), v);
      const double turn = (r.b.head(3) - b.head(3)).cwiseAbs().maxCoeff();
      const bool no_unit_moves_it = basis.animation_basis().middleRows(3 * v, 3).cwiseAbs().maxCoeff() == 0;
      EXPECT_EQ(r.held_by_face, no_unit_moves_it) << "vertex " << v;
      if (r.held_by_face) {
        ++held;
        held_far = std::max(held_far, far);
        held_turn = std::max(held_turn, turn);
      } else {
        ++free;
        free_far = std::max(free_far, far);
        free_turn = std::max(free_turn, turn);
      }
    }
  std::printf("7 px drags, shape locked: %d held (far ≤ %.2f px, turn ≤ %.2f°), %d not held (far ≤ %.2f px, turn ≤ "
              "%.2f°)\n",
              held, held_far, held_turn, free, free_far, free_turn);
  EXPECT_EQ(held, 4 * 75);  // 75 of the 113 vertices are moved by none of the six AUs
  EXPECT_LE(held_far, 1.0);
  EXPECT_LE(held_turn, 2.0);
}

TEST(DragFit, TheChinMovesWithJawDropSoItsDragIsNotHeld) {
  ShapeBasis basis(real_model(), default_animation_units());
  const Eigen::VectorXd b = franck_start();
  const Eigen::Vector2d cursor = project_parameters(b, basis).col(kChin) + Eigen::Vector2d(0, 5);
  const DragFitResult r = fit_vertex_drag(basis, b, kChin, cursor, {}, false);
  std::printf("chin 5 px: held %d, miss %.2f px, jaw drop %.3f\n", r.held_by_face, r.dragged_miss, r.b[kPoseParams]);
  EXPECT_FALSE(r.held_by_face);
  // The jaw opens some, but far less than to its limit (AUV11 is the first default unit),
  // and the chin goes most of the way to the cursor.
  EXPECT_GT(r.b[kPoseParams], b[kPoseParams] + 0.01);
  EXPECT_LT(r.b[kPoseParams], 0.2);
  EXPECT_LT(r.dragged_miss, 2.5);
}

}  // namespace
}  // namespace candide::test
