// Vertex drags in the real GUI (headless, OSMesa) on franck.mp4's first frame after Auto-fit:
// the scripts assets/gui/drag_*.json save the project before and after one drag, and these
// tests read both with the engine and check what the drag did to the mesh and the pose.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "candide/geometry/fit.h"
#include "candide/geometry/pose_edit.h"
#include "candide/io/project_file.h"
#include "candide/model/shape_basis.h"
#include "test_support.h"

namespace candide::test {
namespace {

namespace fs = std::filesystem;

// The fit of one frame of a saved project: its parameters and its projected vertices.
struct SavedFrame {
  Eigen::VectorXd b;
  Eigen::Matrix2Xd points;
  FrameStatus status = FrameStatus::none;
  std::map<std::string, double> au;
};

SavedFrame saved_frame(const std::string& project_path, int frame) {
  const Project p = load_project(project_path);
  ShapeBasis basis(real_model(), p.adapter.free_units.empty() ? default_animation_units() : p.adapter.free_units);
  basis.set_shape_parameters(shape_parameters_of(p.sigma, real_model(), project_path));
  for (const ProjectFrame& pf : p.frames)
    if (pf.frame == frame) {
      SavedFrame s;
      s.b = fit_to_parameters(pf.fit, basis);
      s.points = project_parameters(s.b, basis);
      s.status = pf.status;
      s.au = pf.fit.au;
      return s;
    }
  ADD_FAILURE() << project_path << " has no frame " << frame;
  return {};
}

// Runs one drag script on franck.mp4 and returns frame 0 before and after the drag.
// Auto-fit runs the Haar start here (the landmark model pointed at a missing file): the drags
// are measured from the mean shape in the face box, a closed mouth at jaw drop 0, so that
// what is checked is the drag, not how the landmark start fits this frame.
std::pair<SavedFrame, SavedFrame> run_drag(const std::string& script) {
  const std::string out = temp_dir("gui_" + script);
  setenv("CANDIDE_SHAPE_PREDICTOR", (out + "/no_landmark_model.dat").c_str(), 1);
  const CommandResult r =
      run_candide("gui --headless --script " + std::string(CANDIDE_ASSETS_DIR) + "/gui/" + script + ".json --out " + out +
                  " " + std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4");
  unsetenv("CANDIDE_SHAPE_PREDICTOR");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return {saved_frame(out + "/before.json", 0), saved_frame(out + "/after.json", 0)};
}

double face_width(const Eigen::Matrix2Xd& p) { return p.row(0).maxCoeff() - p.row(0).minCoeff(); }

// The largest move of a vertex farther than a third of the face width from `vertex`.
double far_move(const SavedFrame& a, const SavedFrame& b, int vertex) {
  const double reach = face_width(a.points) / 3;
  double worst = 0;
  for (int i = 0; i < a.points.cols(); ++i)
    if ((a.points.col(i) - a.points.col(vertex)).norm() > reach)
      worst = std::max(worst, (b.points.col(i) - a.points.col(i)).norm());
  return worst;
}

double max_rotation_change(const SavedFrame& a, const SavedFrame& b) {
  return (b.b.head(3) - a.b.head(3)).cwiseAbs().maxCoeff();
}

constexpr int kOuterEyeCorner = 53, kChin = 10;

TEST(GuiDrag, EyeCornerSevenPixelsStaysLocalWithShape) {
  const auto [before, after] = run_drag("drag_eye_shape");
  ASSERT_GT(before.points.cols(), 0);
  const Eigen::Vector2d cursor = before.points.col(kOuterEyeCorner) + Eigen::Vector2d(0, 7);
  const double miss = (after.points.col(kOuterEyeCorner) - cursor).norm();
  const double far = far_move(before, after, kOuterEyeCorner), turn = max_rotation_change(before, after);
  std::printf("eye corner drag (shape): miss %.2f px, far vertices moved ≤ %.2f px, rotations changed ≤ %.2f°\n", miss,
              far, turn);
  EXPECT_LE(miss, 1.0);
  EXPECT_LE(turn, 2.0);
  EXPECT_LE(far, 1.0);
}

TEST(GuiDrag, EyeCornerWithoutShapeTurnsTheHeadLittle) {
  // Pose and the six AUs alone cannot move one eye corner on its own (no free AU moves it),
  // so the drag is a compromise; it must still not turn the head.
  const auto [before, after] = run_drag("drag_eye");
  ASSERT_GT(before.points.cols(), 0);
  const Eigen::Vector2d cursor = before.points.col(kOuterEyeCorner) + Eigen::Vector2d(0, 7);
  const double miss = (after.points.col(kOuterEyeCorner) - cursor).norm();
  const double far = far_move(before, after, kOuterEyeCorner), turn = max_rotation_change(before, after);
  std::printf("eye corner drag (no shape): miss %.2f px, far vertices moved ≤ %.2f px, rotations changed ≤ %.2f°\n", miss,
              far, turn);
  EXPECT_LE(turn, 2.0);
}

TEST(GuiDrag, ChinFivePixelsKeepsTheMouthClosed) {
  const auto [before, after] = run_drag("drag_chin");
  ASSERT_GT(before.points.cols(), 0);
  const double jaw_before = before.au.count("Jaw drop") ? before.au.at("Jaw drop") : 0;
  const double jaw = after.au.count("Jaw drop") ? after.au.at("Jaw drop") : 0;
  const Eigen::Vector2d cursor = before.points.col(kChin) + Eigen::Vector2d(0, 5);
  std::printf("chin drag: jaw drop %.3f → %.3f, miss %.2f px, rotations changed ≤ %.2f°\n", jaw_before, jaw,
              (after.points.col(kChin) - cursor).norm(), max_rotation_change(before, after));
  ASSERT_LT(jaw_before, 0.2) << "the auto-fit should start from a closed mouth";
  EXPECT_LT(jaw, 0.2);
}

TEST(GuiDrag, BeyondTheImageNeverFoldsNorKeepsAFoldedKey) {
  const auto [before, after] = run_drag("drag_beyond");
  ASSERT_GT(after.b.size(), 0);
  std::printf("chin dragged 400 px down: pitch %.1f°, yaw %.1f°, status %s\n", after.b[0], after.b[1],
              to_string(after.status));
  EXPECT_LE(std::abs(after.b[0]), kMaxKeyTiltDeg);
  EXPECT_LE(std::abs(after.b[1]), kMaxKeyTiltDeg);
  if (after.status == FrameStatus::key) {
    EXPECT_TRUE(is_plausible_key_pose(pose_of(after.b)));
  }
}

}  // namespace
}  // namespace candide::test
