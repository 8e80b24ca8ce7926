#include "candide/render/scene_renderer.h"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>

#include "candide/render/gl_context.h"
#include "candide/model/mesh_edges.h"

namespace candide {

// A vertex array with one buffer of interleaved floats, re-filled for every draw (the
// overlays change each frame and are a few thousand floats at most).
struct SceneRenderer::Batch {
  GLuint vao = 0, vbo = 0;
  explicit Batch(const std::vector<int>& components) {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    int stride = 0;
    for (int c : components) stride += c;
    int offset = 0;
    for (size_t i = 0; i < components.size(); ++i) {
      glEnableVertexAttribArray(static_cast<GLuint>(i));
      glVertexAttribPointer(static_cast<GLuint>(i), components[i], GL_FLOAT, GL_FALSE, stride * sizeof(float),
                            reinterpret_cast<const void*>(offset * sizeof(float)));
      offset += components[i];
    }
    glBindVertexArray(0);
    floats_per_vertex = stride;
  }
  ~Batch() {
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
  }
  void draw(const std::vector<float>& data, GLenum mode) const {
    if (data.empty()) return;
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
    glDrawArrays(mode, 0, static_cast<GLsizei>(data.size() / floats_per_vertex));
    glBindVertexArray(0);
  }
  int floats_per_vertex = 0;
};

namespace {
int vertex_count_of(const std::vector<std::array<int, 3>>& triangles) {
  int n = 0;
  for (const auto& t : triangles) n = std::max({n, t[0] + 1, t[1] + 1, t[2] + 1});
  return n;
}

void push(std::vector<float>& v, std::initializer_list<float> values) { v.insert(v.end(), values); }

bool finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }
}  // namespace

SceneRenderer::SceneRenderer(const std::vector<std::array<int, 3>>& triangles)
    : triangles_(triangles),
      edges_(mesh_edges(triangles)),
      vertex_count_(vertex_count_of(triangles)),
      image_program_("image"),
      wire_program_("wire"),
      textured_program_("textured"),
      image_batch_(std::make_unique<Batch>(std::vector<int>{2, 2})),
      wire_batch_(std::make_unique<Batch>(std::vector<int>{2, 2, 4})),
      textured_batch_(std::make_unique<Batch>(std::vector<int>{2, 1, 2})) {
  // Samplers are fixed: image on unit 0, mask on unit 1, the textured model's source on 0.
  image_program_.use();
  glUniform1i(image_program_.uniform("image"), 0);
  glUniform1i(image_program_.uniform("mask"), 1);
  textured_program_.use();
  glUniform1i(textured_program_.uniform("source"), 0);
  glUseProgram(0);
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::begin_frame(cv::Size size, Rgba background) {
  target_.bind(size);
  in_target_ = true;
  glDisable(GL_SCISSOR_TEST);
  start(size, background);
}

void SceneRenderer::begin_in_view(cv::Rect view, cv::Rect clip, int framebuffer_height, cv::Size size,
                                  Rgba background) {
  if (view.width < 1 || view.height < 1 || size.width < 1 || size.height < 1)
    throw RenderError("A view to draw in needs a size of at least 1×1.");
  in_target_ = false;
  // GL counts the framebuffer's rows from the bottom. The scissor keeps the clear and every
  // draw inside the clip.
  glViewport(view.x, framebuffer_height - view.y - view.height, view.width, view.height);
  clip &= view;
  glEnable(GL_SCISSOR_TEST);
  glScissor(clip.x, framebuffer_height - clip.y - clip.height, clip.width, clip.height);
  start(size, background);
}

void SceneRenderer::start(cv::Size size, Rgba background) {
  // State another drawer (the GUI's ImGui backend) may have left: reset what affects us.
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);  // dithering is allowed to differ between drivers; keep pixels exact
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);  // else glClear would leave the depth buffer as it was
  glClearColor(background.r, background.g, background.b, background.a);
  glClearDepth(1.0);
  // Colour only: the draws that test depth (the textured model, a translucent layer) clear
  // the depth buffer themselves, each before it draws, so a clear here would be one more pass
  // over the picture (in a window's framebuffer, whose depth shares its pixels with the stencil).
  glClear(GL_COLOR_BUFFER_BIT);
  const float w = static_cast<float>(size.width), h = static_cast<float>(size.height);
  for (const ShaderProgram* p : {&image_program_, &wire_program_, &textured_program_}) {
    p->use();
    glUniform2f(p->uniform("target_size"), w, h);
    // Off-screen, GL row 0 is the image's top row; in a window's framebuffer it is the bottom.
    glUniform1f(p->uniform("y_sign"), in_target_ ? 1.0f : -1.0f);
  }
}

void SceneRenderer::draw_frame(const cv::Mat& image) {
  if (!in_target_) throw RenderError("draw_frame draws into the off-screen target: begin_frame first.");
  const cv::Size out = target_.size();
  if (image.size() == out && image.type() == CV_8UC3) {
    // Pixel for pixel: upload straight into the picture, which costs a copy where a
    // full-screen textured quad costs llvmpipe several milliseconds at 640×480.
    target_.upload_bgr(image);
    return;
  }
  ImageStyle style;
  style.smooth = image.size() != out;
  draw_image_with(frame_texture_, image, cv::Rect2f(0, 0, static_cast<float>(out.width), static_cast<float>(out.height)),
                  style);
}

void SceneRenderer::draw_image(const cv::Mat& image, const cv::Rect2f& rect, const ImageStyle& style) {
  draw_image_with(panel_texture_, image, rect, style);
}

void SceneRenderer::draw_image_with(GlTexture& tex, const cv::Mat& image, const cv::Rect2f& rect,
                                    const ImageStyle& style) {
  tex.upload(image);
  draw_image(tex, rect, style);
}

void SceneRenderer::draw_image(GlTexture& tex, const cv::Rect2f& rect, const ImageStyle& style) {
  if (!tex.id()) throw RenderError("The renderer was given a texture that holds no image.");
  tex.set_smooth(style.smooth);
  const bool use_mask = !style.mask.empty();
  if (use_mask) {
    if (style.mask.size() != tex.size() || style.mask.type() != CV_8UC1)
      throw RenderError("A panel's mask must be an 8-bit one-channel image of the panel's size.");
    mask_texture_.upload(style.mask);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, mask_texture_.id());
  }
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, tex.id());

  // 8-bit textures sample as value/255, float ones as the value itself: map lo..hi to 0..1.
  const float unit = CV_MAT_DEPTH(tex.type()) == CV_8U ? 255.0f : 1.0f;
  const float range = style.hi - style.lo;
  float scale = 1, offset = 0;
  if (!(unit == 255.0f && style.lo == 0 && style.hi == 255)) {  // keep 8-bit copies exact
    scale = range != 0 ? unit / range : 0;
    offset = range != 0 ? -style.lo / range : 0;
  }
  image_program_.use();
  glUniform1i(image_program_.uniform("grey"), CV_MAT_CN(tex.type()) == 1);
  glUniform1i(image_program_.uniform("use_mask"), use_mask);
  glUniform1f(image_program_.uniform("value_scale"), scale);
  glUniform1f(image_program_.uniform("value_offset"), offset);
  glUniform4f(image_program_.uniform("outside_colour"), style.outside.r, style.outside.g, style.outside.b,
              style.outside.a);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  const float x0 = rect.x, y0 = rect.y, x1 = rect.x + rect.width, y1 = rect.y + rect.height;
  scratch_.clear();
  push(scratch_, {x0, y0, 0, 0, x1, y0, 1, 0, x0, y1, 0, 1, x1, y1, 1, 1});
  image_batch_->draw(scratch_, GL_TRIANGLE_STRIP);
}

void SceneRenderer::check_points(const Eigen::Matrix2Xd& points, const char* what) const {
  if (points.cols() < vertex_count_)
    throw RenderError(std::string("The renderer got ") + std::to_string(points.cols()) + " " + what + " for a mesh of " +
                      std::to_string(vertex_count_) + " vertices.");
}

void SceneRenderer::draw_wire_vertices(const std::vector<float>& vertices, bool opaque) {
  wire_program_.use();
  glUniform1f(wire_program_.uniform("layer_depth"), 0.0f);
  if (opaque) {  // overlapping quads of one opaque colour give the same pixel: no blending
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    wire_batch_->draw(vertices, GL_TRIANGLES);
    return;
  }
  // A translucent layer blends every pixel once: a fresh depth buffer and one depth for the
  // layer, so where quads overlap (at the vertices) the second fragment fails GL_LESS.
  glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);  // with the stencil, one clear of a combined buffer
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  wire_batch_->draw(vertices, GL_TRIANGLES);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
}

void SceneRenderer::draw_edges(const Eigen::Matrix2Xd& points, Rgba c, float width) {
  scratch_.clear();
  const float half = 0.5f * width;
  for (const auto& e : edges_) {
    const Eigen::Vector2d p = points.col(e[0]), q = points.col(e[1]);
    if (!finite(p) || !finite(q)) continue;
    const Eigen::Vector2d d = q - p;
    const double len = d.norm();
    if (len < 1e-9) continue;
    const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()) * (half / len);
    const Eigen::Vector2d a = p + n, b = p - n, cq = q + n, dq = q - n;
    auto v = [&](const Eigen::Vector2d& x) {
      push(scratch_, {static_cast<float>(x.x()), static_cast<float>(x.y()), 0, 0, c.r, c.g, c.b, c.a});
    };
    v(a), v(b), v(cq), v(cq), v(b), v(dq);
  }
  draw_wire_vertices(scratch_, c.a >= 1.0f);
}

void SceneRenderer::draw_dots(const Eigen::Matrix2Xd& points, const std::vector<int>* which, Rgba c, float radius) {
  if (radius <= 0) return;
  scratch_.clear();
  // The square reaches half a pixel past the disc so its edge pixels are decided by the disc.
  const float h = radius + 0.5f, k = h / radius;
  auto dot = [&](int i) {
    if (i < 0 || i >= points.cols()) return;
    const Eigen::Vector2d p = points.col(i);
    if (!finite(p)) return;
    const float x = static_cast<float>(p.x()), y = static_cast<float>(p.y());
    auto v = [&](float sx, float sy) { push(scratch_, {x + sx * h, y + sy * h, sx * k, sy * k, c.r, c.g, c.b, c.a}); };
    v(-1, -1), v(1, -1), v(-1, 1), v(-1, 1), v(1, -1), v(1, 1);
  };
  if (which)
    for (int i : *which) dot(i);
  else
    for (int i = 0; i < points.cols(); ++i) dot(i);
  draw_wire_vertices(scratch_, c.a >= 1.0f);
}

void SceneRenderer::draw_wireframe(const Eigen::Matrix2Xd& points, FrameStatus status, const WireStyle& style) {
  draw_wireframe(points, status_colour(status), style);
}

void SceneRenderer::draw_wireframe(const Eigen::Matrix2Xd& points, Rgba colour, const WireStyle& style) {
  check_points(points, "points");
  draw_edges(points, colour, style.line_width);
  draw_dots(points, nullptr, colour, style.dot_radius);
}

void SceneRenderer::draw_onion_skin(const Eigen::Matrix2Xd& points, FrameStatus status, const WireStyle& style) {
  check_points(points, "points");
  Rgba c = status_colour(status);
  c.a = style.onion_alpha;
  draw_edges(points, c, style.line_width);
}

void SceneRenderer::draw_highlights(const Eigen::Matrix2Xd& points, const std::vector<int>& vertices,
                                    const WireStyle& style) {
  draw_dots(points, &vertices, style.highlight, style.highlight_radius);
}

void SceneRenderer::draw_textured_model(const cv::Mat& source, const Eigen::Matrix2Xd& source_points,
                                        const Eigen::Matrix2Xd& target_points, const Eigen::VectorXd& depth) {
  source_texture_.upload(source);
  draw_textured_model(source_texture_, source_points, target_points, depth);
}

void SceneRenderer::draw_textured_model(GlTexture& source, const Eigen::Matrix2Xd& source_points,
                                        const Eigen::Matrix2Xd& target_points, const Eigen::VectorXd& depth) {
  check_points(source_points, "source points");
  check_points(target_points, "target points");
  if (depth.size() < vertex_count_) throw RenderError("The renderer got fewer depths than mesh vertices.");
  // Depth to GL's [-1, 1], nearer smaller; the margin keeps the extremes off the clip planes.
  const double lo = depth.head(vertex_count_).minCoeff(), hi = depth.head(vertex_count_).maxCoeff();
  const double mid = 0.5 * (lo + hi), half = std::max(0.5 * (hi - lo), 1e-9) * 1.01;
  const double sw = source.size().width, sh = source.size().height;
  scratch_.clear();
  for (const auto& t : triangles_) {
    bool ok = true;
    for (int i : t) ok = ok && finite(target_points.col(i)) && finite(source_points.col(i)) && std::isfinite(depth(i));
    if (!ok) continue;
    for (int i : t)
      push(scratch_, {static_cast<float>(target_points(0, i)), static_cast<float>(target_points(1, i)),
                      static_cast<float>((mid - depth(i)) / half), static_cast<float>((source_points(0, i) + 0.5) / sw),
                      static_cast<float>((source_points(1, i) + 0.5) / sh)});
  }
  glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);  // with the stencil, one clear of a combined buffer
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, source.id());
  // The source is sampled between texel centres: bilinear, whatever it was set to before.
  source.set_smooth(true);
  textured_program_.use();
  textured_batch_->draw(scratch_, GL_TRIANGLES);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace candide
