#include "engine/render/render_target.h"

#include <string>

#include "engine/core/error.h"
#include "engine/render/gl_api.h"

namespace periskin::render {

RenderTarget::RenderTarget(int width, int height) : width_(width), height_(height) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width <= 0 || height <= 0 || width > max_size || height > max_size) {
    throw core::Error("render target " + std::to_string(width) + "x" + std::to_string(height) +
                      ": expected sizes in 1.." + std::to_string(max_size));
  }
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  auto make = [&](GLenum format, GLenum attachment) {
    GLuint rb = 0;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb);
    return rb;
  };
  color_rb_ = make(GL_RGBA8, GL_COLOR_ATTACHMENT0);
  depth_m_rb_ = make(GL_R32F, GL_COLOR_ATTACHMENT1);
  zbuffer_rb_ = make(GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw core::Error("render target: framebuffer incomplete (status " + std::to_string(status) +
                      ")");
  }
}

RenderTarget::~RenderTarget() {
  const GLuint rbs[] = {color_rb_, depth_m_rb_, zbuffer_rb_};
  glDeleteRenderbuffers(3, rbs);
  glDeleteFramebuffers(1, &fbo_);
}

void RenderTarget::read_color(ColorImage& out) const {
  out.width = width_;
  out.height = height_;
  out.rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, out.rgb.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

void RenderTarget::read_depth(DepthImage& out) const {
  out.width = width_;
  out.height = height_;
  out.z_m.resize(static_cast<std::size_t>(width_) * height_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width_, height_, GL_RED, GL_FLOAT, out.z_m.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

ColorImage RenderTarget::read_color() const {
  ColorImage c;
  read_color(c);
  return c;
}

DepthImage RenderTarget::read_depth() const {
  DepthImage d;
  read_depth(d);
  return d;
}

}  // namespace periskin::render
