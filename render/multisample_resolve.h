#pragma once
// Multisampled surfaces to one sample a pixel (render/frame_renderer.cpp):
// the sky, terrain and aircraft are drawn at several samples a pixel so
// that their edges (the horizon, a silhouette, a post) cover pixels in
// proportion and stop crawling as the view moves. The dust passes and the
// discs need one ray distance and one depth a pixel: the resolve keeps the
// pixel's mean colour and its farthest sample's distance and depth
// (shaders/multisample_resolve.frag says why the farthest).

#include <filesystem>

#include "render/framebuffer.h"
#include "render/shader_program.h"

namespace brownout::render {

class MultisampleResolve {
 public:
  MultisampleResolve(const Gl& gl, const std::filesystem::path& shader_dir);
  ~MultisampleResolve();
  MultisampleResolve(const MultisampleResolve&) = delete;
  MultisampleResolve& operator=(const MultisampleResolve&) = delete;
  // From `source` (multisampled: colour RGBA32F, distance R32F, depth) into
  // `target` (one sample: the same attachments), which it binds.
  void draw(const Framebuffer& source, const Framebuffer& target) const;

 private:
  const Gl& gl_;
  ShaderProgram program_;
  GLuint vao_ = 0;
};

}  // namespace brownout::render
