#include "candide/render/gl_texture.h"

#include <glad/gl.h>

#include "candide/render/gl_context.h"

namespace candide {

GlTexture::~GlTexture() {
  if (texture_) glDeleteTextures(1, &texture_);
}

void GlTexture::upload(const cv::Mat& image) {
  GLenum internal = 0, format = 0, type = GL_UNSIGNED_BYTE;
  switch (image.type()) {
    case CV_8UC1: internal = GL_R8, format = GL_RED; break;
    case CV_8UC3: internal = GL_RGB8, format = GL_BGR; break;
    case CV_8UC4: internal = GL_RGBA8, format = GL_BGRA; break;
    case CV_32FC1: internal = GL_R32F, format = GL_RED, type = GL_FLOAT; break;
    default:
      throw RenderError("The renderer draws 8-bit grey, BGR or BGRA images and float grey images, not OpenCV type " +
                        std::to_string(image.type()) + ".");
  }
  if (image.empty()) throw RenderError("The renderer was given an empty image to draw.");
  if (!texture_) glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  // Rows may be padded (a ROI, a cv::Mat with step > width): tell GL the real row length.
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, static_cast<GLint>(image.step1() / image.channels()));
  if (image.size() == size_ && image.type() == type_) {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.cols, image.rows, format, type, image.data);
  } else {
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), image.cols, image.rows, 0, format, type, image.data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);  // no mipmaps: complete at level 0
    size_ = image.size();
    type_ = image.type();
    smooth_ = -1;
  }
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (smooth_ < 0) set_smooth(false);
}

void GlTexture::set_smooth(bool smooth) {
  if (smooth_ == static_cast<int>(smooth)) return;
  glBindTexture(GL_TEXTURE_2D, texture_);
  const GLint filter = smooth ? GL_LINEAR : GL_NEAREST;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  smooth_ = smooth;
}

}  // namespace candide
