#pragma once
// OffscreenTarget: a framebuffer object (RGBA8 colour texture + 24-bit depth) the renderer
// draws into, in a window or in OSMesa alike. Drawing off-screen is what makes the two
// back-ends give the same pixels: a hidden or covered window's own framebuffer is undefined.
#include <opencv2/core.hpp>

namespace candide {

class OffscreenTarget {
 public:
  OffscreenTarget() = default;
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  // Binds the target for drawing at `size` (reallocated when it changes) and sets the viewport.
  void bind(cv::Size size);
  cv::Size size() const { return size_; }
  // The colour texture, e.g. for ImGui::Image in the GUI. The renderer draws image rows
  // top-down (GL row 0 is the image's top row), so texture row 0 is the picture's top.
  unsigned color_texture() const { return color_; }

  // Reads the target back as 8-bit BGR, top row first.
  cv::Mat read_bgr() const;
  void read_bgr(cv::Mat& out) const;

  // Overwrites the whole picture with an 8-bit BGR image of the target's size: a plain
  // upload, no drawing (the fast path for a video frame at output size).
  void upload_bgr(const cv::Mat& bgr);

 private:
  void release();
  unsigned framebuffer_ = 0, color_ = 0, depth_ = 0;
  cv::Size size_;
  mutable cv::Mat bgra_;  // read-back scratch, reused frame to frame
};

}  // namespace candide
