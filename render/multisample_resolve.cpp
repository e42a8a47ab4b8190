#include "render/multisample_resolve.h"

namespace brownout::render {

MultisampleResolve::MultisampleResolve(const Gl& gl, const std::filesystem::path& shader_dir)
    : gl_(gl), program_(gl, shader_dir, "fullscreen.vert", "multisample_resolve.frag") {
  gl_.GenVertexArrays(1, &vao_);
}

MultisampleResolve::~MultisampleResolve() { gl_.DeleteVertexArrays(1, &vao_); }

void MultisampleResolve::draw(const Framebuffer& source, const Framebuffer& target) const {
  target.bind();
  program_.use();
  program_.set("u_color", 0);
  program_.set("u_distance", 1);
  program_.set("u_depth", 2);
  program_.set("u_samples", source.samples());
  const GLuint textures[3] = {source.color_texture(0), source.color_texture(1), source.depth_texture()};
  for (GLenum unit = 0; unit < 3; ++unit) {
    gl_.ActiveTexture(GL_TEXTURE0 + unit);
    gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, textures[unit]);
  }
  // Depth written as the shader says: the test always passes.
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_ALWAYS);
  gl_.Disable(GL_BLEND);
  gl_.BindVertexArray(vao_);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  gl_.BindVertexArray(0);
  gl_.DepthFunc(GL_LESS);
  gl_.Disable(GL_DEPTH_TEST);
  for (GLenum unit = 0; unit < 3; ++unit) {
    gl_.ActiveTexture(GL_TEXTURE0 + unit);
    gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  }
  gl_.ActiveTexture(GL_TEXTURE0);
  check_gl(gl_, "multisample resolve");
}

}  // namespace brownout::render
