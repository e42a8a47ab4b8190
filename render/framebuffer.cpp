#include "render/framebuffer.h"

#include <algorithm>
#include <string>

#include "common/error.h"

namespace brownout::render {

namespace {

struct Format {
  GLenum internal, format, type;
};

Format format_of(ColorFormat c) {
  switch (c) {
    case ColorFormat::kRgba8: return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
    case ColorFormat::kRgba32f: return {GL_RGBA32F, GL_RGBA, GL_FLOAT};
    case ColorFormat::kR32f: return {GL_R32F, GL_RED, GL_FLOAT};
    case ColorFormat::kRg32f: return {GL_RG32F, GL_RG, GL_FLOAT};
  }
  return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
}

}  // namespace

int max_texture_samples(const Gl& gl) {
  GLint most = 0, color = 0, depth = 0;
  gl.GetIntegerv(GL_MAX_SAMPLES, &most);
  gl.GetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &color);
  gl.GetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &depth);
  return std::min({most, color, depth});
}

Framebuffer::Framebuffer(const Gl& gl, int width, int height,
                         const std::vector<ColorFormat>& colors, bool with_depth,
                         const Framebuffer* depth_of, int samples)
    : gl_(gl), width_(width), height_(height), samples_(samples) {
  if (samples < 1) throw SystemError("framebuffer: samples must be at least 1");
  const bool multisampled = samples > 1;
  const GLenum target = multisampled ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
  if (multisampled && samples > max_texture_samples(gl_))
    throw SystemError("framebuffer: " + std::to_string(samples) + " samples asked, the GL allows at most " +
                      std::to_string(max_texture_samples(gl_)));
  // A texture of `internal` format bound to `target`, single or multisampled.
  auto make = [&](GLuint texture, GLenum internal, GLenum format, GLenum type) {
    gl_.BindTexture(target, texture);
    if (multisampled) {
      gl_.TexImage2DMultisample(target, samples, internal, width, height, GL_TRUE);
      return;
    }
    gl_.TexImage2D(target, 0, GLint(internal), width, height, 0, format, type, nullptr);
    // Passes read their inputs with texelFetch: no filtering, no mipmaps.
    gl_.TexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_.TexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  };
  gl_.GenFramebuffers(1, &fbo_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  colors_.resize(colors.size());
  gl_.GenTextures(GLsizei(colors.size()), colors_.data());
  for (size_t i = 0; i < colors.size(); ++i) {
    const Format f = format_of(colors[i]);
    make(colors_[i], f.internal, f.format, f.type);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), target, colors_[i], 0);
  }
  if (depth_of) {
    if (depth_of->width_ != width || depth_of->height_ != height || !depth_of->depth_ ||
        (depth_of->samples_ > 1) != multisampled)
      throw SystemError("framebuffer: the shared depth is of another size or sampling, or missing");
    depth_ = depth_of->depth_;
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, target, depth_, 0);
  } else if (with_depth) {
    owns_depth_ = true;
    gl_.GenTextures(1, &depth_);
    make(depth_, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, target, depth_, 0);
  }
  if (multisampled) {
    // The GL may give more samples than asked (llvmpipe gives 4 for 2).
    gl_.BindTexture(target, colors_.empty() ? depth_ : colors_[0]);
    GLint given = 0;
    gl_.GetTexLevelParameteriv(target, 0, GL_TEXTURE_SAMPLES, &given);
    samples_ = std::max(samples, int(given));
  }
  const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    // The destructor does not run for a constructor that throws.
    if (owns_depth_) gl_.DeleteTextures(1, &depth_);
    gl_.DeleteTextures(GLsizei(colors_.size()), colors_.data());
    gl_.DeleteFramebuffers(1, &fbo_);
    throw SystemError("framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
                      " is incomplete (status " + std::to_string(status) + ")");
  }
  gl_.BindTexture(target, 0);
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
  if (samples_ > 1) throw SystemError("framebuffer: a multisampled target is not read back");
  std::vector<unsigned char> pixels(size_t(width_) * height_ * 4);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  gl_.ReadBuffer(GLenum(GL_COLOR_ATTACHMENT0 + index));
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  check_gl(gl_, "read-back");
  return pixels;
}

std::vector<float> Framebuffer::read_rgba32f(int index) const {
  if (samples_ > 1) throw SystemError("framebuffer: a multisampled target is not read back");
  std::vector<float> pixels(size_t(width_) * height_ * 4);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  gl_.ReadBuffer(GLenum(GL_COLOR_ATTACHMENT0 + index));
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, pixels.data());
  check_gl(gl_, "read-back");
  return pixels;
}

}  // namespace brownout::render
