#pragma once
// SceneRenderer: everything the product shows, drawn with GL 3.3 core into an off-screen
// target: the frame, the Candide wireframe (by status, with highlighted vertices and an
// onion skin), the textured model at any pose, and image panels. Identical calls give
// identical pixels (llvmpipe with LP_NUM_THREADS=1), in OSMesa or in a GLFW window.
//
// Coordinates: points (landmarks, mesh vertices) are image pixels in OpenCV's convention,
// integer values at pixel centres; rectangles (panels) are in edge coordinates, {0,0,W,H}
// covering the whole output. Needs a current GlContext for its whole life.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "candide/io/frame_table.h"
#include "candide/model/model.h"
#include "candide/render/gl_texture.h"
#include "candide/render/offscreen_target.h"
#include "candide/render/overlay_style.h"
#include "candide/render/shader_program.h"

namespace candide {

class SceneRenderer {
 public:
  // Compiles the shaders (RenderError naming file and line if one fails).
  explicit SceneRenderer(const std::vector<std::array<int, 3>>& triangles);
  explicit SceneRenderer(const Model& model) : SceneRenderer(model.triangles) {}
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Starts a picture of `size` in the off-screen target, cleared to `background`.
  void begin_frame(cv::Size size, Rgba background = {0, 0, 0, 1});
  // Starts a picture of `size` in the rectangle `view` of the framebuffer bound now (a
  // window's, where the GUI draws, with a depth buffer; rectangles in its pixels from the
  // top-left, the framebuffer `framebuffer_height` rows high; `view` differs from `size` only
  // on a display that scales), cleared to `background` and drawn only inside `clip` (the
  // part of the view its panel shows). The same calls then give the same picture as
  // off-screen, without the off-screen target and the copy of it into the window: under
  // llvmpipe each is a pass over every pixel of the view. draw_frame, target() and
  // read_back() are for the off-screen target only.
  void begin_in_view(cv::Rect view, cv::Rect clip, int framebuffer_height, cv::Size size, Rgba background);

  // The video frame over the whole output: pixel for pixel at the same size (an 8-bit BGR
  // frame is then uploaded straight into the picture), else bilinear.
  void draw_frame(const cv::Mat& image);
  // Any grey/BGR/BGRA/float image in a rectangle (the normalised texture, its reconstruction,
  // the residual).
  void draw_image(const cv::Mat& image, const cv::Rect2f& rect, const ImageStyle& style = {});
  // The same for an image already uploaded into `texture` (GlTexture::upload), so a picture
  // drawn again unchanged is not uploaded again (the GUI's frame view between video frames).
  void draw_image(GlTexture& texture, const cv::Rect2f& rect, const ImageStyle& style = {});

  // The mesh edges and vertex dots at `points` (2×n), coloured by status or by `colour`.
  void draw_wireframe(const Eigen::Matrix2Xd& points, FrameStatus status, const WireStyle& style = {});
  void draw_wireframe(const Eigen::Matrix2Xd& points, Rgba colour, const WireStyle& style = {});
  // A neighbouring frame's fit, faint and without dots, to draw before the current one.
  void draw_onion_skin(const Eigen::Matrix2Xd& points, FrameStatus status, const WireStyle& style = {});
  // Larger dots on chosen vertices (the one being dragged, the pinned ones).
  void draw_highlights(const Eigen::Matrix2Xd& points, const std::vector<int>& vertices, const WireStyle& style = {});

  // The mesh textured from `source`: vertex i takes its colour from source_points(:, i) in
  // the source image and is drawn at target_points(:, i), hidden surfaces removed with
  // `depth` (per vertex, larger nearer; see vertex_depth). The synthesised face.
  void draw_textured_model(const cv::Mat& source, const Eigen::Matrix2Xd& source_points,
                           const Eigen::Matrix2Xd& target_points, const Eigen::VectorXd& depth);
  // The same with a source already uploaded (a synthetic sequence reuses one photo); sets
  // its sampling to bilinear.
  void draw_textured_model(GlTexture& source, const Eigen::Matrix2Xd& source_points,
                           const Eigen::Matrix2Xd& target_points, const Eigen::VectorXd& depth);

  // The picture as 8-bit BGR, top row first.
  cv::Mat read_back() const { return target_.read_bgr(); }
  void read_back(cv::Mat& out) const { target_.read_bgr(out); }

  const OffscreenTarget& target() const { return target_; }
  const std::vector<std::array<int, 2>>& edges() const { return edges_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }

 private:
  struct Batch;  // one vertex layout's VAO and VBO
  void draw_image_with(GlTexture& tex, const cv::Mat& image, const cv::Rect2f& rect, const ImageStyle& style);
  void draw_edges(const Eigen::Matrix2Xd& points, Rgba colour, float width);
  void draw_dots(const Eigen::Matrix2Xd& points, const std::vector<int>* which, Rgba colour, float radius);
  void draw_wire_vertices(const std::vector<float>& vertices, bool opaque);
  void check_points(const Eigen::Matrix2Xd& points, const char* what) const;
  void start(cv::Size size, Rgba background);  // after in_target_ is set

  std::vector<std::array<int, 3>> triangles_;
  std::vector<std::array<int, 2>> edges_;
  int vertex_count_ = 0;
  ShaderProgram image_program_, wire_program_, textured_program_;
  std::unique_ptr<Batch> image_batch_, wire_batch_, textured_batch_;
  GlTexture frame_texture_, panel_texture_, mask_texture_, source_texture_;
  OffscreenTarget target_;
  std::vector<float> scratch_;
  bool in_target_ = true;  // false after begin_in_view
};

}  // namespace candide
