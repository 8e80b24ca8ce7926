// The renderer's conventions, each checked on a tiny scene where the answer is known: where a
// point lands, that a frame is copied pixel for pixel, that UVs follow the landmarks, that the
// z-buffer hides the far triangle, and that shader errors name file and line.
#include <glad/gl.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "candide/render/image_compare.h"
#include "candide/model/mesh_edges.h"
#include "candide/render/osmesa_context.h"
#include "candide/render/scene_renderer.h"
#include "candide/render/shader_program.h"
#include "candide/render/shader_source.h"
#include "test_support.h"

namespace candide {
namespace {

OsmesaContext& context() {
  static OsmesaContext* c = (pin_deterministic_gl_driver(), new OsmesaContext(cv::Size(1, 1)));
  c->make_current();
  return *c;
}

// Two triangles sharing nothing, so a test can place each where it likes.
const std::vector<std::array<int, 3>> kTwoTriangles = {{0, 1, 2}, {3, 4, 5}};

cv::Mat noise_image(cv::Size size, int seed) {
  cv::Mat img(size, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  return img;
}

TEST(RenderScene, FrameAtOutputSizeIsCopiedExactly) {
  context();
  SceneRenderer r(kTwoTriangles);
  const cv::Mat frame = noise_image({97, 61}, 1);  // odd sizes: no row alignment luck
  r.begin_frame(frame.size());
  r.draw_frame(frame);
  EXPECT_EQ(compare_images(r.read_back(), frame).max, 0);
  // A padded ROI (row step larger than its width) uploads the same way.
  const cv::Mat big = noise_image({140, 80}, 2);
  const cv::Mat roi = big(cv::Rect(13, 7, 97, 61));
  r.draw_frame(roi);
  EXPECT_EQ(compare_images(r.read_back(), roi.clone()).max, 0);
}

TEST(RenderScene, PointsUseOpenCvPixelCentres) {
  context();
  SceneRenderer r(kTwoTriangles);
  Eigen::Matrix2Xd p = Eigen::Matrix2Xd::Constant(2, 6, -100);
  p.col(0) << 10, 20;
  WireStyle style;
  style.highlight = {1, 1, 1, 1};
  style.highlight_radius = 0.5f;  // one pixel
  r.begin_frame({40, 30});
  r.draw_highlights(p, {0}, style);
  cv::Mat grey;
  cv::cvtColor(r.read_back(), grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(grey.at<uchar>(20, 10), 255);  // row y = 20, column x = 10: the top row is y = 0
  EXPECT_EQ(cv::countNonZero(grey), 1);
}

TEST(RenderScene, HorizontalEdgeOfWidthOneCoversOneRow) {
  context();
  SceneRenderer r(kTwoTriangles);
  Eigen::Matrix2Xd p = Eigen::Matrix2Xd::Constant(2, 6, std::nan(""));
  p.col(0) << 5, 12;
  p.col(1) << 30, 12;
  p.col(2) << 5, 12;  // degenerate edges (0,2) and (1,2) along the same row
  WireStyle style;
  style.dot_radius = 0;
  r.begin_frame({40, 30});
  r.draw_wireframe(p, Rgba{1, 1, 1, 1}, style);
  cv::Mat grey;
  cv::cvtColor(r.read_back(), grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(grey.row(12)), 25);  // x = 5 … 29: the far end's centre is excluded
  EXPECT_EQ(cv::countNonZero(grey), 25);
}

TEST(RenderScene, TexturedMeshFollowsTheLandmarkUvs) {
  context();
  // One big triangle mapped onto itself reproduces the source inside it.
  const std::vector<std::array<int, 3>> tri = {{0, 1, 2}};
  SceneRenderer r(tri);
  const cv::Mat source = noise_image({64, 48}, 3);
  Eigen::Matrix2Xd p(2, 3);
  p << 2, 60, 2, 1, 3, 45;
  r.begin_frame(source.size());
  r.draw_textured_model(source, p, p, Eigen::Vector3d::Zero());
  const cv::Mat out = r.read_back();
  cv::Mat inside(source.size(), CV_8U, cv::Scalar(0));
  std::vector<cv::Point> pts = {{2, 1}, {60, 3}, {2, 45}};
  cv::fillConvexPoly(inside, pts, cv::Scalar(255));
  cv::erode(inside, inside, cv::Mat());  // the rim is decided by the rasteriser's edge rule
  cv::Mat d, d_inside;
  cv::absdiff(out, source, d);
  d.copyTo(d_inside, inside);
  double worst = 0;
  cv::minMaxLoc(d_inside.reshape(1), nullptr, &worst);
  EXPECT_LE(worst, 1) << "bilinear sampling at texel centres should return the texel";
}

TEST(RenderScene, DepthHidesTheFarTriangle) {
  context();
  SceneRenderer r(kTwoTriangles);
  cv::Mat source(20, 40, CV_8UC3, cv::Scalar(0, 0, 255));  // left half red, right half blue
  source(cv::Rect(20, 0, 20, 20)).setTo(cv::Scalar(255, 0, 0));
  Eigen::Matrix2Xd src(2, 6), dst(2, 6);
  src << 2, 8, 2, 30, 36, 30,  //
      2, 2, 8, 2, 2, 8;
  dst << 0, 30, 0, 30, 0, 30,  // both cover the top-left corner of the output
      0, 0, 30, 0, 0, 30;
  for (int near_one : {0, 1}) {
    Eigen::VectorXd depth(6);
    depth << 1, 1, 1, 0, 0, 0;
    if (near_one == 1) depth = 1 - depth.array();
    r.begin_frame({32, 32});
    r.draw_textured_model(source, src, dst, depth);
    const cv::Vec3b px = r.read_back().at<cv::Vec3b>(3, 3);
    EXPECT_EQ(px, near_one == 0 ? cv::Vec3b(0, 0, 255) : cv::Vec3b(255, 0, 0)) << "near triangle " << near_one;
  }
}

TEST(RenderScene, PanelMapsFloatValuesAndMask) {
  context();
  SceneRenderer r(kTwoTriangles);
  cv::Mat values = (cv::Mat_<float>(1, 4) << -1.0f, 0.0f, 1.0f, 5.0f);
  cv::Mat mask = (cv::Mat_<uchar>(1, 4) << 255, 255, 255, 0);
  ImageStyle style;
  style.lo = -1, style.hi = 1, style.mask = mask, style.outside = {0, 1, 0, 1};
  r.begin_frame({4, 1});
  r.draw_image(values, {0, 0, 4, 1}, style);
  const cv::Mat out = r.read_back();
  EXPECT_EQ(out.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  EXPECT_NEAR(out.at<cv::Vec3b>(0, 1)[0], 128, 1);
  EXPECT_EQ(out.at<cv::Vec3b>(0, 2), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(out.at<cv::Vec3b>(0, 3), cv::Vec3b(0, 255, 0));  // outside the mask
}

TEST(RenderScene, EdgesAreEachTriangleSideOnce) {
  const auto edges = mesh_edges({{0, 1, 2}, {2, 1, 3}});
  const std::vector<std::array<int, 2>> expected = {{0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}};
  EXPECT_EQ(edges, expected);
  // 104 used vertices − 288 edges + 184 faces = 0: Euler characteristic 0, one hole.
  EXPECT_EQ(mesh_edges(test::real_model().triangles).size(), 288u);
}

TEST(RenderScene, OsmesaBufferOfAnySize) {
  pin_deterministic_gl_driver();
  OsmesaContext c(cv::Size(37, 23));
  EXPECT_EQ(c.size(), cv::Size(37, 23));
  EXPECT_NE(c.describe().find("OpenGL"), std::string::npos);
  // GL rows 0…4 cleared white are the buffer's first rows: the renderer's convention (GL row
  // 0 is the image's top row) holds for the OSMesa buffer too.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, 37, 23);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 37, 5);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const cv::Mat buffer = c.read_buffer();
  ASSERT_EQ(buffer.size(), cv::Size(37, 23));
  EXPECT_EQ(buffer.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(buffer.at<cv::Vec3b>(4, 36), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(buffer.at<cv::Vec3b>(5, 0), cv::Vec3b(0, 0, 0));
  context();  // the shared context again, for the tests after this one
}

// The GUI draws its frame view straight into the window's framebuffer (begin_in_view), where
// GL's row 0 is the bottom one, at an offset and inside a clip. The same calls must give the
// picture they give off-screen, pixel for pixel, and leave every pixel outside the clip alone.
// The one exception is GL's fill rule, which is not mirror-symmetric: a pixel centre exactly
// on a triangle's edge goes to one side of it, which flips with the picture. Projected mesh
// vertices land there with probability zero; integer ones often do, so these are not integers.
void draw_test_scene(SceneRenderer& r, const cv::Mat& picture) {
  ImageStyle smooth;
  smooth.smooth = true;
  r.draw_image(picture, {3.5f, 2.0f, 50.0f, 33.0f}, smooth);  // scaled, bilinear
  Eigen::Matrix2Xd p(2, 6);
  p << 5.31, 40.17, 12.62, 30.44, 55.08, 48.73,  //
      4.27, 9.91, 30.36, 20.58, 6.13, 36.42;
  Eigen::VectorXd depth(6);
  depth << 1, 1, 1, 0, 0, 0;
  r.draw_textured_model(picture, p, p.array() + 1.5, depth);
  WireStyle style;
  style.dot_radius = 2.0f;
  r.draw_onion_skin(p.array() - 2.0, FrameStatus::adapted, style);  // translucent: blended once
  r.draw_wireframe(p, FrameStatus::key, style);
  r.draw_highlights(p, {1, 4}, style);
}

TEST(RenderScene, AViewInAWindowIsTheOffscreenPicture) {
  pin_deterministic_gl_driver();
  const cv::Size window(101, 77), size(60, 41);
  OsmesaContext c(window);
  {
    SceneRenderer r(kTwoTriangles);
    const cv::Mat picture = noise_image({23, 17}, 3);
    const Rgba background{0.2f, 0.3f, 0.4f, 1.0f};
    r.begin_frame(size, background);
    draw_test_scene(r, picture);
    const cv::Mat offscreen = r.read_back();

    const cv::Rect view(17, 11, size.width, size.height);
    for (const cv::Rect clip : {view, cv::Rect(20, 15, 30, 20)}) {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, window.width, window.height);
      glDisable(GL_SCISSOR_TEST);
      glClearColor(1, 0, 1, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
      r.begin_in_view(view, clip, window.height, size, background);
      draw_test_scene(r, picture);
      glFinish();
      cv::Mat shown;
      cv::flip(c.read_buffer(), shown, 0);  // the buffer holds GL row 0 first; the window's top row is its last
      const cv::Rect in_view(clip.x - view.x, clip.y - view.y, clip.width, clip.height);
      EXPECT_EQ(compare_images(shown(clip).clone(), offscreen(in_view).clone()).max, 0) << "clip " << clip;
      cv::Mat outside = shown.clone();
      outside(clip).setTo(cv::Scalar(255, 0, 255));
      EXPECT_EQ(cv::countNonZero(cv::Mat(outside.reshape(1) != cv::Mat(window, CV_8UC3, cv::Scalar(255, 0, 255)).reshape(1))), 0)
          << "pixels drawn outside clip " << clip;
    }
  }
  context();  // the shared context again, for the tests after this one
}

TEST(RenderScene, BrokenShaderNamesFileLineAndDriverLog) {
  context();
  const std::string dir = test::temp_dir("broken_shader");
  test::write_text(dir + "/broken.vert", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n");
  test::write_text(dir + "/broken.frag",
                   "#version 330 core\nout vec4 colour;\n\nvoid main() {\n  colour = undefined_thing;\n}\n");
  setenv("CANDIDE_SHADERS_DIR", dir.c_str(), 1);
  std::string message;
  try {
    ShaderProgram program("broken");
  } catch (const RenderError& e) {
    message = e.what();
  }
  unsetenv("CANDIDE_SHADERS_DIR");
  EXPECT_NE(message.find(dir + "/broken.frag:5"), std::string::npos) << message;
  EXPECT_NE(message.find("undefined_thing"), std::string::npos) << message;
}

TEST(RenderScene, ShadersAreEmbeddedAsInTheSourceTree) {
  for (const char* name : {"image.vert", "image.frag", "wire.vert", "wire.frag", "textured.vert", "textured.frag"}) {
    const char* embedded = embedded_shader(name);
    ASSERT_NE(embedded, nullptr) << name;
    EXPECT_EQ(std::string(embedded), test::read_text(std::string(CANDIDE_SHADERS_DIR) + "/" + name)) << name;
  }
  EXPECT_EQ(embedded_shader("missing.frag"), nullptr);
}

TEST(RenderScene, CompareImagesFigures) {
  cv::Mat a(10, 10, CV_8UC3, cv::Scalar(100, 100, 100)), b = a.clone();
  EXPECT_EQ(compare_images(a, b).max, 0);
  EXPECT_TRUE(std::isinf(compare_images(a, b).psnr));
  b.at<cv::Vec3b>(2, 3) = cv::Vec3b(100, 110, 100);  // one value of 300 off by 10
  const ImageDifference d = compare_images(a, b);
  EXPECT_EQ(d.max, 10);
  EXPECT_NEAR(d.mean, 10.0 / 300, 1e-12);
  EXPECT_NEAR(d.psnr, 10 * std::log10(255.0 * 255.0 / (100.0 / 300)), 1e-9);
  EXPECT_EQ(d.differing_pixels, 1);
  EXPECT_EQ(difference_image(a, b).at<uchar>(2, 3), 255);
}

}  // namespace
}  // namespace candide
