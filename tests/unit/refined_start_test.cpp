// The start frame's refinement (track/refined_start.h), which `candide track --model-dir`,
// `candide eval` and re-detection share: on a real frame it lowers Eq. 4 below the
// detection's placement, and `track` writes exactly its result as its start frame.
#include <gtest/gtest.h>

#include <cstdio>

#include "candide/adapt/detected_start.h"
#include "candide/geometry/fit.h"
#include "candide/io/frame_table.h"
#include "candide/texture/gray_image.h"
#include "candide/track/frame_source.h"
#include "candide/track/refined_start.h"
#include "test_support.h"

namespace candide {
namespace {

std::string media(const std::string& name) { return std::string(CANDIDE_ASSETS_DIR) + "/media/" + name; }

// Eq. 4 of `b` on `gray` under the models' texture model.
double eq4(const TrackingModels& models, const cv::Mat& gray, const Eigen::VectorXd& b) {
  TextureError error(models.basis, models.image, models.texture);
  error.set_frame(gray);
  return error(b);
}

TEST(RefinedStart, LowersEq4AndIsTracksStartFrame) {
  const std::string dir = test::temp_dir("refined_start");
  const std::string video = "'" + media("franck.mp4") + "'";
  auto r = test::run_candide("track " + video + " --detect --frames 0:20 -o " + dir + "/fits.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_candide("train --media " + video + " --fits " + dir + "/fits.csv --status adapted,propagated -o " + dir +
                        "/models");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_candide("track " + video + " --detect --model-dir " + dir + "/models --frames 100:102 -o " + dir + "/t.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const FrameTable tracked = read_frame_table(dir + "/t.csv");
  ASSERT_FALSE(tracked.rows.empty());

  // Frame 100 (not among the training frames, whose fits the texture model reproduces) placed
  // as `track --detect` places it (σ from the detection), then refined.
  TrackingModels models(test::real_model(), TrackerSettings{});
  auto source = open_frame_source(media("franck.mp4"));
  cv::Mat bgr;
  ASSERT_TRUE(source->read(100, bgr));
  const cv::Mat gray = to_gray(bgr);
  const auto found = detect_fit(models.basis, bgr, resolve_detector(DetectorChoice::automatic), /*solve_shape=*/true);
  ASSERT_TRUE(found);
  models.basis.set_shape_parameters(shape_parameters_of(found->fit, test::real_model()));
  const Eigen::VectorXd placed = fit_to_parameters(found->fit, models.basis);
  models.load(dir + "/models");
  const AdaptResult refined = refine_start(models, gray, placed);

  const double before = eq4(models, gray, placed), after = eq4(models, gray, refined.b);
  std::printf("Eq. 4 on frame 100: placed %.4g, refined %.4g (%ld evaluations)\n", before, after, refined.evaluations);
  EXPECT_GT(refined.evaluations, 0);
  EXPECT_LT(after, 0.9 * before) << "the refinement moved nothing much";

  const FrameRecord& first = tracked.rows[0];
  ASSERT_EQ(first.frame, 100);
  EXPECT_EQ(first.source, found->source);
  EXPECT_EQ(first.evaluations, refined.evaluations);
  ASSERT_EQ(first.b.size(), refined.b.size());
  for (int i = 0; i < refined.b.size(); ++i) EXPECT_DOUBLE_EQ(first.b[i], test::printed(refined.b[i])) << "parameter " << i;
}

}  // namespace
}  // namespace candide
