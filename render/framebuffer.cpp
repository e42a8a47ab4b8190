#include "render/framebuffer.h"

#include <string>

#include "common/error.h"

namespace brownout::render {

Framebuffer::Framebuffer(const Gl& gl, int width, int height,
                         const std::vector<ColorFormat>& colors, bool with_depth,
                         const Framebuffer* depth_of)
    : gl_(gl), width_(width), height_(height) {
  gl_.GenFramebuffers(1, &fbo_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  colors_.resize(colors.size());
  gl_.GenTextures(GLsizei(colors.size()), colors_.data());
  for (size_t i = 0; i < colors.size(); ++i) {
    gl_.BindTexture(GL_TEXTURE_2D, colors_[i]);
    switch (colors[i]) {
      case ColorFormat::kRgba8:
        gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                       nullptr);
        break;
      case ColorFormat::kRgba32f:
        gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
        break;
      case ColorFormat::kR32f:
        gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_R32F, width, height, 0, GL_RED, GL_FLOAT, nullptr);
        break;
      case ColorFormat::kRg32f:
        gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RG32F, width, height, 0, GL_RG, GL_FLOAT, nullptr);
        break;
    }
    // Passes read their inputs with texelFetch: no filtering, no mipmaps.
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), GL_TEXTURE_2D,
                             colors_[i], 0);
  }
  if (depth_of) {
    if (depth_of->width_ != width || depth_of->height_ != height || !depth_of->depth_)
      throw SystemError("framebuffer: the shared depth is of another size or missing");
    depth_ = depth_of->depth_;
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_, 0);
  } else if (with_depth) {
    owns_depth_ = true;
    gl_.GenTextures(1, &depth_);
    gl_.BindTexture(GL_TEXTURE_2D, depth_);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, width, height, 0, GL_DEPTH_COMPONENT,
                   GL_FLOAT, nullptr);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_, 0);
  }
  const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw SystemError("framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
                      " is incomplete (status " + std::to_string(status) + ")");
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  check_gl(gl_, "framebuffer creation");
}

Framebuffer::~Framebuffer() {
  if (owns_depth_) gl_.DeleteTextures(1, &depth_);
  if (!colors_.empty()) gl_.DeleteTextures(GLsizei(colors_.size()), colors_.data());
  gl_.DeleteFramebuffers(1, &fbo_);
}

void Framebuffer::bind() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.Viewport(0, 0, width_, height_);
  std::vector<GLenum> buffers;
  for (size_t i = 0; i < colors_.size(); ++i) buffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
  gl_.DrawBuffers(GLsizei(buffers.size()), buffers.data());
}

std::vector<unsigned char> Framebuffer::read_rgba8(int index) const {
  std::vector<unsigned char> pixels(size_t(width_) * height_ * 4);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  gl_.ReadBuffer(GLenum(GL_COLOR_ATTACHMENT0 + index));
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  check_gl(gl_, "read-back");
  return pixels;
}

std::vector<float> Framebuffer::read_rgba32f(int index) const {
  std::vector<float> pixels(size_t(width_) * height_ * 4);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  gl_.ReadBuffer(GLenum(GL_COLOR_ATTACHMENT0 + index));
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, pixels.data());
  check_gl(gl_, "read-back");
  return pixels;
}

}  // namespace brownout::render
