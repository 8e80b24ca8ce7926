// The exhaustive search scores each point once per frame (exhaustive_search_scores.h): the
// same path and result as warping every point it visits, at fewer evaluations.
#include <gtest/gtest.h>

#include "candide/adapt/exhaustive_search.h"
#include "template_scene.h"

using namespace candide;

namespace {

struct Run {
  AdaptResult result;
  int steps = 0;  // T of the exploration's first stage
  long points = 0, reused = 0;
};

Run search(const test::TemplateScene& s, ExhaustiveSettings settings, const Eigen::VectorXd& start) {
  TextureError error(s.basis, s.image, s.texture);
  settings.error = ErrorKind::pca;
  ExhaustiveSearch search(error, settings);
  AdaptInput in;
  in.gray = &s.frame;
  in.start = start;
  Run run;
  run.result = search.adapt(in);
  run.steps = search.last_steps();
  run.points = search.last_points();
  run.reused = search.last_reused();
  EXPECT_EQ(error.evaluations(), run.result.evaluations);
  EXPECT_EQ(run.result.evaluations, run.points - run.reused);
  return run;
}

void expect_same_path_at_fewer_warps(const test::TemplateScene& s, ExhaustiveSettings settings,
                                     const Eigen::VectorXd& start, int swept) {
  settings.reuse_scores = false;
  const Run every = search(s, settings, start);
  settings.reuse_scores = true;
  const Run once = search(s, settings, start);
  EXPECT_EQ(once.result.b, every.result.b);
  EXPECT_EQ(once.result.error, every.result.error);
  EXPECT_EQ(once.result.error_history, every.result.error_history);
  ASSERT_EQ(once.steps, every.steps);
  ASSERT_GT(every.steps, 1);
  EXPECT_EQ(once.points, every.points);  // the same points visited
  EXPECT_EQ(every.reused, 0);
  // Each of the first stage's T steps sweeps its centre, b, once per swept parameter; only
  // the very first of those is a new point.
  EXPECT_LE(once.result.evaluations, every.result.evaluations - (long(swept) * every.steps - 1));
}

}  // namespace

TEST(ExhaustiveSearchScores, OncePerPointKeepsThePathAndResult) {
  test::TemplateScene s;
  Eigen::VectorXd start = s.truth;
  start[0] += 5; start[1] -= 5; start[3] += 8; start[4] -= 8; start[5] *= 1.08;
  for (int j = 0; j < s.basis.free_count(); ++j) start[kPoseParams + j] += (j % 2 ? -0.1 : 0.1);
  expect_same_path_at_fewer_warps(s, ExhaustiveSettings{}, start, kPoseParams + s.basis.free_count());
}

TEST(ExhaustiveSearchScores, OncePerPointWithThePoseHeld) {
  // The decoupled adapter's animation step: the AUs alone, the paper's stages alone.
  test::TemplateScene s;
  Eigen::VectorXd start = s.truth;
  for (int j = 0; j < s.basis.free_count(); ++j) start[kPoseParams + j] += (j % 2 ? -0.2 : 0.2);
  ExhaustiveSettings settings;
  settings.pose_free = false;
  expect_same_path_at_fewer_warps(s, settings, start, s.basis.free_count());
}
