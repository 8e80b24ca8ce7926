// A shape change is for the whole video, and a key frame a person approved must not move
// with it: with key frames 0 and 10 on franck.mp4, setting Mouth width to 0.35 on frame 10
// re-fits frame 0's pose and AUs to its own vertices under the new σ. Frame 0's 113
// vertices are projected here from each saved project's fit and σ. The target is a
// move of at most 0.5 px; pose and the six AUs cannot fully undo a mouth-width change: no
// pose and AUs give frame 0 a largest move below 0.57 px within the AU ranges, 0.54 px with
// no range (KeyRefit.AMouthWidthChangeIsTakenBackToTheModelsFloor). The re-fit minimises
// the largest move (fit/key_refit.h), so what is asserted is that it gets within 0.6 px,
// against 3.6 px from the shape change alone and 1.0 px for the least-squares re-fit it
// replaces; the script expects the status line to report the largest move (0.5… px from the start before
// it read the rotation without the jaw contour, 0.600 px since). The
// 0.5 px target is reported as below the model's floor (README, "The
// annotation GUI").
#include <gtest/gtest.h>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/io/project_file.h"
#include "candide/model/shape_basis.h"
#include "gui_script_run.h"
#include "test_support.h"

namespace candide::test {
namespace {

const ProjectFrame& frame_of(const Project& p, int f) {
  for (const ProjectFrame& x : p.frames)
    if (x.frame == f) return x;
  throw std::runtime_error("no frame " + std::to_string(f));
}

// The frame's vertices in the image under σ: Eq. 1 with its AUs, then its pose.
Eigen::Matrix2Xd vertices(const ProjectFrame& frame, const std::map<std::string, double>& sigma) {
  ShapeBasis basis(real_model(), default_animation_units());
  basis.set_shape_parameters(shape_parameters_of(sigma, real_model(), "the project"));
  return project_parameters(fit_to_parameters(frame.fit, basis), basis);
}

TEST(GuiShapeKeys, AShapeChangeReFitsAnotherKeyFrameToItsOwnVertices) {
  const std::string out = temp_dir("gui_shape_keys");
  const CommandResult r = play_gui_script(gui_script("shape_keys", out), out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project before = load_project(out + "/before.json");
  const Project after = load_project(out + "/after.json");
  ASSERT_EQ(frame_of(before, 0).status, FrameStatus::key);
  ASSERT_EQ(frame_of(after, 0).status, FrameStatus::key);
  ASSERT_TRUE(before.sigma.empty());
  ASSERT_EQ(after.sigma.size(), 1u);

  const Eigen::Matrix2Xd old_points = vertices(frame_of(before, 0), before.sigma);
  const Eigen::Matrix2Xd kept = vertices(frame_of(after, 0), after.sigma);
  // What the new σ alone would have done to frame 0, without its re-fit.
  const Eigen::Matrix2Xd unrefitted = vertices(frame_of(before, 0), after.sigma);
  const double moved = (kept - old_points).colwise().norm().maxCoeff();
  const double shape_alone = (unrefitted - old_points).colwise().norm().maxCoeff();
  std::printf("key frame 0: largest vertex move %.3f px after the re-fit, %.3f px from the shape change alone\n", moved,
              shape_alone);
  EXPECT_GT(shape_alone, 3.0);
  EXPECT_LE(moved, 0.6);
}

}  // namespace
}  // namespace candide
