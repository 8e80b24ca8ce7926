#include "candide/render/offscreen_target.h"

#include <glad/gl.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "candide/render/gl_context.h"

namespace candide {

OffscreenTarget::~OffscreenTarget() { release(); }

void OffscreenTarget::release() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (color_) glDeleteTextures(1, &color_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  framebuffer_ = color_ = depth_ = 0;
  size_ = cv::Size();
}

void OffscreenTarget::bind(cv::Size size) {
  if (size.width < 1 || size.height < 1) throw RenderError("The renderer needs an output size of at least 1×1.");
  if (size != size_) {
    release();
    glGenTextures(1, &color_);
    glBindTexture(GL_TEXTURE_2D, color_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size.width, size.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, size.width, size.height);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      release();
      throw RenderError("The GL driver refused a " + std::to_string(size.width) + "×" + std::to_string(size.height) +
                        " off-screen framebuffer (status " + std::to_string(status) + ").");
    }
    size_ = size;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, size_.width, size_.height);
}

void OffscreenTarget::read_bgr(cv::Mat& out) const {
  bgra_.create(size_, CV_8UC4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  // The renderer draws image rows top-down, so GL's first row is already the top one.
  glReadPixels(0, 0, size_.width, size_.height, GL_BGRA, GL_UNSIGNED_BYTE, bgra_.data);
  cv::cvtColor(bgra_, out, cv::COLOR_BGRA2BGR);
}

void OffscreenTarget::upload_bgr(const cv::Mat& bgr) {
  if (bgr.size() != size_ || bgr.type() != CV_8UC3) throw RenderError("upload_bgr needs an 8-bit BGR image of the target's size.");
  glBindTexture(GL_TEXTURE_2D, color_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, static_cast<GLint>(bgr.step1() / 3));
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, bgr.cols, bgr.rows, GL_BGR, GL_UNSIGNED_BYTE, bgr.data);  // alpha becomes 1
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
}

cv::Mat OffscreenTarget::read_bgr() const {
  cv::Mat out;
  read_bgr(out);
  return out;
}

}  // namespace candide
