#pragma once
// GlTexture: a 2D texture holding a cv::Mat. Row 0 of the image is texture row t = 0, so a
// pixel (x, y) is sampled at ((x + 0.5) / W, (y + 0.5) / H) with no flip anywhere.
#include <opencv2/core.hpp>

namespace candide {

class GlTexture {
 public:
  GlTexture() = default;
  ~GlTexture();
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;

  // Uploads 8-bit grey, BGR or BGRA, or 32-bit float one-channel images (any row step);
  // storage is reused when size and type stay the same, as for video frames. Needs a current
  // context. Throws RenderError for other types.
  void upload(const cv::Mat& image);
  // Nearest (pixel-exact, for panels and same-size frames) or bilinear sampling.
  void set_smooth(bool smooth);

  unsigned id() const { return texture_; }
  cv::Size size() const { return size_; }
  int type() const { return type_; }

 private:
  unsigned texture_ = 0;
  cv::Size size_;
  int type_ = -1;
  int smooth_ = -1;
};

}  // namespace candide
