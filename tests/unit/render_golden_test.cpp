// Golden images of the renderer (assets/golden/*.png), drawn headless on OSMesa. Runs are
// pixel-deterministic with llvmpipe on one thread (ctest sets LP_NUM_THREADS=1 and
// GALLIUM_DRIVER=llvmpipe; pin_deterministic_gl_driver sets them when run by hand), so the
// comparison is exact: any changed pixel fails.
//
// After an intended change of look, run
//   CANDIDE_UPDATE_GOLDEN=1 build/tests/candide_tests --gtest_filter='RenderGolden.*'
// which writes each new picture into the build folder (never into assets/: a golden must
// never be compared with the picture it was just made from) and fails with "review these",
// naming them; look at them, then copy them into assets/golden/ and commit.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "candide/render/image_compare.h"
#include "candide/render/osmesa_context.h"
#include "candide/render/reference_scene.h"
#include "test_support.h"

namespace candide {
namespace {

struct Headless {
  Headless() : context((pin_deterministic_gl_driver(), cv::Size(1, 1))), renderer(test::real_model()) {}
  OsmesaContext context;
  SceneRenderer renderer;
};

Headless& headless() {
  static Headless h;
  h.context.make_current();
  return h;
}

const cv::Size kSize(320, 240);

std::string golden_path(const std::string& name) { return std::string(CANDIDE_ASSETS_DIR) + "/golden/" + name; }

// Compares with the golden; on failure leaves the picture and a difference image to look at.
void expect_matches_golden(const cv::Mat& image, const std::string& name) {
  const std::string path = golden_path(name);
  if (const char* update = std::getenv("CANDIDE_UPDATE_GOLDEN"); update && *update && std::string(update) != "0") {
    const std::string out = std::string(CANDIDE_BUILD_DIR) + "/golden_update/" + name;
    std::filesystem::create_directories(std::filesystem::path(out).parent_path());
    ASSERT_TRUE(cv::imwrite(out, image)) << out;
    FAIL() << "review these: " << out << " is the new " << name << "; if it looks right, copy it to " << path;
  }
  const cv::Mat golden = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(golden.empty()) << path << " is missing: run with CANDIDE_UPDATE_GOLDEN=1 to make it.";
  ASSERT_EQ(golden.size(), image.size()) << path;
  const ImageDifference d = compare_images(image, golden);
  if (d.max != 0) {
    const std::string dir = test::temp_dir("golden_" + name);
    cv::imwrite(dir + "/actual.png", image);
    cv::imwrite(dir + "/difference.png", difference_image(image, golden));
    ADD_FAILURE() << name << " differs from its golden: max " << d.max << ", mean " << d.mean << ", "
                  << d.differing_pixels << " pixels; see " << dir;
  }
}

TEST(RenderGolden, WireframeOverlay) {
  Headless& h = headless();
  draw_reference_overlay(h.renderer, test::real_model(), kSize);
  expect_matches_golden(h.renderer.read_back(), "wireframe_overlay.png");
}

TEST(RenderGolden, TexturedModelAtKnownPose) {
  Headless& h = headless();
  draw_reference_textured(h.renderer, test::real_model(), kSize);
  expect_matches_golden(h.renderer.read_back(), "textured_model.png");
}

TEST(RenderGolden, NormalisedTexturePanels) {
  Headless& h = headless();
  draw_reference_panels(h.renderer, test::real_model(), kSize);
  expect_matches_golden(h.renderer.read_back(), "texture_panels.png");
}

// The comparison is sharp: the same overlay moved by one pixel, in x or in y, fails it, and
// not by a hair — many pixels change by a lot, though PSNR alone would call it close.
TEST(RenderGolden, OverlayShiftedByOnePixelFails) {
  Headless& h = headless();
  const cv::Mat golden = cv::imread(golden_path("wireframe_overlay.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(golden.empty());
  for (const Eigen::Vector2d& shift : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)}) {
    draw_reference_overlay(h.renderer, test::real_model(), kSize, shift);
    const ImageDifference d = compare_images(h.renderer.read_back(), golden);
    EXPECT_GT(d.max, 100) << "shift " << shift.transpose();
    EXPECT_GT(d.differing_pixels, 500) << "shift " << shift.transpose();
  }
}

TEST(RenderGolden, SameSceneTwiceGivesIdenticalPixels) {
  Headless& h = headless();
  draw_reference_textured(h.renderer, test::real_model(), kSize);
  const cv::Mat first = h.renderer.read_back();
  draw_reference_overlay(h.renderer, test::real_model(), kSize);  // something else between
  draw_reference_textured(h.renderer, test::real_model(), kSize);
  EXPECT_EQ(compare_images(first, h.renderer.read_back()).max, 0);
}

}  // namespace
}  // namespace candide
