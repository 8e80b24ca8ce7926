// Re-fitting an approved key frame after a shape change, on the real Candide-3 file: the
// change GuiShapeKeys makes (Mouth width 0.35 set on another key frame of franck.mp4), at the
// fit key frame 0 has there (the landmark Auto-fit of franck's first frame, as saved).
#include <gtest/gtest.h>

#include <cstdio>

#include "candide/fit/key_refit.h"
#include "candide/fit/landmark_fit.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/util/input_error.h"
#include "test_support.h"

namespace candide::test {
namespace {

Eigen::VectorXd franck_key_frame_0() {
  Eigen::VectorXd b(kPoseParams + 6);  // AUV11 AUV2 AUV14 AUV0 AUV3 AUV5
  b << -19.17106072383234, -3.7737983233836303, 7.512971343542432, 195.99240410699196, 142.94398097364098,
      104.31788309039668, 0.35771176159214507, 0.2898769888802561, 0.11729334687380652, -0.6, 0.07074751038714866,
      0.21296334423076363;
  return b;
}

struct MouthWidthChange {
  ShapeBasis old_basis{real_model(), default_animation_units()};
  ShapeBasis basis{real_model(), default_animation_units()};
  Eigen::VectorXd b = franck_key_frame_0();
  Eigen::Matrix2Xd approved;
  MouthWidthChange() {
    Eigen::VectorXd sigma = Eigen::VectorXd::Zero(static_cast<int>(real_model().shape_units.size()));
    sigma[*real_model().find_shape_unit("Mouth width")] = 0.35;
    basis.set_shape_parameters(sigma);
    approved = project_parameters(b, old_basis);
  }
  double largest_move(const Eigen::VectorXd& q) const {
    return (project_parameters(q, basis) - approved).colwise().norm().maxCoeff();
  }
};

TEST(KeyRefit, AMouthWidthChangeIsTakenBackToTheModelsFloor) {
  const MouthWidthChange c;
  const double shape_alone = c.largest_move(c.b);
  const double landmark_fit = c.largest_move(fit_landmarks(c.basis, c.approved, nullptr, c.b).b);
  const KeyRefitResult r = refit_key_to_vertices(c.basis, c.approved, c.b);
  KeyRefitSettings unbounded;
  unbounded.keep_unit_ranges = false;
  const KeyRefitResult free = refit_key_to_vertices(c.basis, c.approved, c.b, unbounded);
  std::printf("key frame 0, largest vertex move: %.3f px from the shape change alone, %.3f px after the landmark "
              "least squares (%.3f px with no AU range), %.3f px after the re-fit (%d rounds; floor ≥ %.3f px in the AU "
              "ranges, ≥ %.3f px with no range: %.3f px reached)\n",
              shape_alone, landmark_fit, free.least_squares_move, r.largest_move, r.rounds, r.floor, free.floor,
              free.largest_move);
  EXPECT_GT(shape_alone, 3.0);
  EXPECT_NEAR(r.least_squares_move, landmark_fit, 1e-3);  // round 1 is the old re-fit
  EXPECT_LT(r.largest_move, 0.8 * landmark_fit);          // minimising the largest move pays
  EXPECT_LE(r.largest_move, r.floor * 1.02);              // and gets to the floor …
  EXPECT_LE(r.floor, r.largest_move);
  EXPECT_DOUBLE_EQ(c.largest_move(r.b), r.largest_move);
  // … which is above the 0.5 px target even with no AU range: pose and six AUs cannot
  // represent this mouth-width change closer than that.
  EXPECT_GT(free.floor, 0.5);
  EXPECT_LE(free.largest_move, r.largest_move + 1e-9);
  for (int j = 0; j < c.basis.free_count(); ++j) {
    EXPECT_GE(r.b[kPoseParams + j], c.basis.range(j).lo - 1e-12);
    EXPECT_LE(r.b[kPoseParams + j], c.basis.range(j).hi + 1e-12);
  }
}

TEST(KeyRefit, NoShapeChangeLeavesTheKeyFrameWhereItWas) {
  const MouthWidthChange c;
  const KeyRefitResult r = refit_key_to_vertices(c.old_basis, c.approved, c.b);
  EXPECT_LT(r.largest_move, 1e-6);
  EXPECT_LT((r.b - c.b).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(KeyRefit, BadInputIsOneSentence) {
  const MouthWidthChange c;
  EXPECT_THROW(refit_key_to_vertices(c.basis, c.approved.leftCols(10), c.b), InputError);
  Eigen::VectorXd bad = c.b;
  bad[5] = 0;
  EXPECT_THROW(refit_key_to_vertices(c.basis, c.approved, bad), InputError);
}

}  // namespace
}  // namespace candide::test
