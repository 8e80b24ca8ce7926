// Vertex drags in the real GUI (headless, OSMesa) on franck.mp4's first frame after Auto-fit:
// the scripts assets/gui/drag_*.json save the project before and after one drag, and these
// tests read both with the engine and check what the drag did to the mesh and the pose.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "candide/geometry/fit.h"
#include "candide/geometry/pose_edit.h"
#include "candide/geometry/projection.h"
#include "candide/io/project_file.h"
#include "candide/model/shape_basis.h"
#include "gui_script_run.h"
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
std::pair<SavedFrame, SavedFrame> run_drag(const std::string& script, std::string* out_dir = nullptr) {
  const std::string out = temp_dir("gui_" + script);
  if (out_dir) *out_dir = out;
  setenv("CANDIDE_SHAPE_PREDICTOR", (out + "/no_landmark_model.dat").c_str(), 1);
  const CommandResult r =
      play_gui_script(gui_script(script, out), out);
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

TEST(GuiDrag, EyeCornerWithoutShapeHoldsTheFaceAndStopsShort) {
  // No Candide-3 animation unit moves an outer eye corner, so with the shape locked only a
  // pose change could bring it to the cursor, and that moves the far face by 6.9 px or more
  // (DragFit.MovingTheEyeCornerBySevenPixelsThroughPoseMovesTheFarFaceAsMuch). The drag holds
  // the face instead: far vertices within 1 px, no turn, and the corner goes as far toward the
  // cursor as that allows. The script (drag_eye.json) also expects the status line to say
  // why it stops and that only Shape moves it.
  const auto [before, after] = run_drag("drag_eye");
  ASSERT_GT(before.points.cols(), 0);
  const Eigen::Vector2d cursor = before.points.col(kOuterEyeCorner) + Eigen::Vector2d(0, 7);
  const double miss = (after.points.col(kOuterEyeCorner) - cursor).norm();
  const double far = far_move(before, after, kOuterEyeCorner), turn = max_rotation_change(before, after);
  const double toward = (after.points.col(kOuterEyeCorner) - before.points.col(kOuterEyeCorner)).y();
  std::printf("eye corner drag (no shape): moved %.2f px of 7 toward the cursor (miss %.2f px), far vertices moved ≤ "
              "%.2f px, rotations changed ≤ %.2f°\n",
              toward, miss, far, turn);
  EXPECT_LE(far, 1.0);
  EXPECT_LE(turn, 2.0);
  EXPECT_GT(toward, 0.0);
  EXPECT_LT(miss, 7.0);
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

// Pixels of the colour a slider's frame takes when its unit is on a bound (fit_panel.cpp's
// push_bound_colour: FrameBg 0.55, 0.35, 0.05), in a screenshot.
int bound_coloured_pixels(const std::string& png) {
  const cv::Mat image = cv::imread(png, cv::IMREAD_COLOR);
  EXPECT_FALSE(image.empty()) << png;
  int n = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) n += image.at<cv::Vec3b>(y, x) == cv::Vec3b(13, 89, 140);  // BGR
  return n;
}

int units_on_a_bound(const SavedFrame& f) {
  ShapeBasis basis(real_model(), default_animation_units());
  int n = 0;
  for (int j = 0; j < basis.free_count(); ++j) {
    const double v = f.b[kPoseParams + j];
    n += v <= basis.range(j).lo + 1e-6 || v >= basis.range(j).hi - 1e-6;
  }
  return n;
}

TEST(GuiDrag, BeyondTheImageNeverFoldsNorKeepsAFoldedKey) {
  std::string out;
  const auto [before, after] = run_drag("drag_beyond", &out);
  ASSERT_GT(after.b.size(), 0);
  std::printf("chin dragged 400 px down: pitch %.1f°, yaw %.1f°, status %s\n", after.b[0], after.b[1],
              to_string(after.status));
  // The target is a point of the picture (app/gui/drag_target.h): the chin goes to the bottom
  // edge, not 400 px down (it ended 346 px past the edge, at 3.3 times the scale).
  cv::VideoCapture video(std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4", cv::CAP_FFMPEG);
  ASSERT_TRUE(video.isOpened());
  const double edge = video.get(cv::CAP_PROP_FRAME_HEIGHT) - 0.5;  // pixel centres at integers
  const double chin_y0 = before.points(1, kChin), chin_y = after.points(1, kChin);
  EXPECT_LE(chin_y, edge + 0.5);
  EXPECT_GE(chin_y, edge - 1.0);
  // The face grows no more than stretching it from its top, held where it was, down to the
  // chin's new place would make it: a larger scale would move the top away from the hand too,
  // which the drag's hold on the far face says not to (fit/drag_fit.h).
  const double reach = chin_y0 - before.points.row(1).minCoeff();  // the chin's height below the top
  const double stretch = (reach + (chin_y - chin_y0)) / reach, grown = after.b[5] / before.b[5];
  std::printf("chin y %.1f → %.1f (bottom edge %.1f); scale %.2f → %.2f (×%.3f, a stretch from the top ×%.3f)\n", chin_y0,
              chin_y, edge, before.b[5], after.b[5], grown, stretch);
  EXPECT_LE(grown, stretch);
  EXPECT_LE(std::abs(after.b[0]), kMaxKeyTiltDeg);
  EXPECT_LE(std::abs(after.b[1]), kMaxKeyTiltDeg);
  if (after.status == FrameStatus::key) {
    EXPECT_TRUE(is_plausible_key_pose(pose_of(after.b)));
  }
  // The drag still pushes a unit onto its bound (the jaw fully open: one unit now, four when the
  // chin went past the edge), and its slider turns amber (none before).
  const int amber_before = bound_coloured_pixels(out + "/before.png"), amber_after = bound_coloured_pixels(out + "/after.png");
  std::printf("units on a bound: %d before, %d after; bound-coloured pixels: %d before, %d after\n", units_on_a_bound(before),
              units_on_a_bound(after), amber_before, amber_after);
  ASSERT_EQ(units_on_a_bound(before), 0);
  ASSERT_GT(units_on_a_bound(after), 0);
  EXPECT_EQ(amber_before, 0);
  EXPECT_GT(amber_after, 1000 * units_on_a_bound(after));  // a slider frame is about 170 × 22 px
}

}  // namespace
}  // namespace candide::test
