#pragma once
// An off-screen render target: colour attachments as textures (so later
// passes can sample them) and an optional depth attachment.

#include <vector>

#include "render/gl_loader.h"

namespace brownout::render {

enum class ColorFormat { kRgba8, kRgba32f, kR32f, kRg32f };

// The most samples a multisampled colour and depth texture may have here.
int max_texture_samples(const Gl& gl);

class Framebuffer {
 public:
  // `depth_of`: attach that framebuffer's depth (same size) instead of a
  // depth of its own, so that a later pass tests against what it drew.
  // `samples` > 1: multisampled attachments (GL_TEXTURE_2D_MULTISAMPLE,
  // read with texelFetch per sample; not read back); the GL may give more,
  // and samples() says how many it gave.
  Framebuffer(const Gl& gl, int width, int height, const std::vector<ColorFormat>& colors,
              bool with_depth, const Framebuffer* depth_of = nullptr, int samples = 1);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // Binds for drawing, sets the viewport and enables every colour attachment.
  void bind() const;
  GLuint color_texture(int index) const { return colors_[index]; }
  GLuint depth_texture() const { return depth_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  // Reads colour attachment `index` (RGBA8) bottom row first, as GL stores it.
  std::vector<unsigned char> read_rgba8(int index) const;
  // Reads colour attachment `index` as floats (4 per pixel), bottom row first.
  std::vector<float> read_rgba32f(int index) const;

 private:
  const Gl& gl_;
  int width_, height_;
  int samples_ = 1;
  GLuint fbo_ = 0;
  std::vector<GLuint> colors_;
  GLuint depth_ = 0;
  bool owns_depth_ = false;
};

}  // namespace brownout::render
