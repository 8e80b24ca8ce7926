// The landmark start (adapt/ibug68_start.h, the start of `--detect`) on real upright portraits
// that were not among the faces its iBUG-68 mapping was calibrated on (model/ibug68_mapping.cpp:
// the franck stills, audrey, cage and SeanConnery): dlib's points on the photos, the real
// model, no renders of our own. Before the calibrated mapping and the start's prior these read
// pitched by −5° to −11° (median −7.5°), opened the closed mouths (jaw drop 0.12–0.29) and
// held the upper lip raiser on its bound on three of the four faces below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "candide/adapt/ibug68_start.h"
#include "candide/adapt/landmark_detector.h"
#include "candide/geometry/projection.h"
#include "candide/model/shape_basis.h"
#include "candide/track/frame_source.h"
#include "test_support.h"

using namespace candide;

namespace {

std::string media(const std::string& name) { return std::string(CANDIDE_ASSETS_DIR) + "/media/" + name; }

struct StartReading {
  double pitch = 0, jaw = 0;
  std::string at_bound;  // the units held on a bound, by name
};

StartReading start_on(const cv::Mat& image) {
  static const ShapeBasis basis(test::real_model(), default_animation_units());
  const auto found = shared_landmark_detector().detect(image);
  if (!found) return {NAN, NAN, "no face"};
  const LandmarkFitResult r = fit_ibug68(basis, found->points, /*solve_shape=*/true);
  StartReading out{r.b[0], r.b[kPoseParams + 0], ""};  // AUV11, the jaw drop, is the first unit
  for (int j = 0; j < basis.free_count(); ++j) {
    const double a = r.b[kPoseParams + j];
    if (a <= basis.range(j).lo + 1e-6 || a >= basis.range(j).hi - 1e-6) out.at_bound += basis.unit_codes()[j] + " ";
  }
  for (int j = 0; j < r.sigma.size(); ++j)
    if (std::abs(r.sigma[j]) >= 1 - 1e-6) out.at_bound += test::real_model().shape_units[j].name + " ";
  return out;
}

}  // namespace

TEST(UprightStart, HeldOutPortraitsReadUpright) {
  std::vector<double> pitch;
  for (const char* name : {"obama4_crop.jpg", "Justin-Bieber2_crop.jpg", "walter2_crop.jpg", "queen20_crop.jpg", "kim1_crop.jpg"}) {
    SCOPED_TRACE(name);
    const StartReading r = start_on(read_image(media(name)));
    ASSERT_TRUE(std::isfinite(r.pitch)) << r.at_bound;
    EXPECT_LE(std::abs(r.pitch), 6.0);
    pitch.push_back(std::abs(r.pitch));
  }
  std::nth_element(pitch.begin(), pitch.begin() + 2, pitch.end());
  EXPECT_LE(pitch[2], 4.0) << "the median |pitch|";
}

TEST(UprightStart, ClosedMouthsStayClosedWithNoUnitOnItsBound) {
  std::vector<std::pair<std::string, cv::Mat>> faces;
  for (const char* name : {"obama4_crop.jpg", "Justin-Bieber2_crop.jpg", "walter2_crop.jpg"})
    faces.push_back({name, read_image(media(name))});
  cv::Mat frame0;
  ASSERT_TRUE(open_frame_source(media("franck.mp4"))->read(0, frame0));
  faces.push_back({"franck.mp4 frame 0", frame0});
  for (const auto& [name, image] : faces) {
    SCOPED_TRACE(name);
    const StartReading r = start_on(image);
    ASSERT_TRUE(std::isfinite(r.jaw)) << r.at_bound;
    EXPECT_LE(r.jaw, 0.1) << "a closed mouth read open";
    EXPECT_EQ(r.at_bound, "");
  }
}
