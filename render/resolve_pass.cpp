#include "render/resolve_pass.h"

namespace brownout::render {

ResolvePass::ResolvePass(const Gl& gl, const std::filesystem::path& shader_dir)
    : gl_(gl), program_(gl, shader_dir, "fullscreen.vert", "resolve.frag") {
  gl_.GenVertexArrays(1, &vao_);
}

ResolvePass::~ResolvePass() { gl_.DeleteVertexArrays(1, &vao_); }

void ResolvePass::draw(GLuint scene_texture, DustTextures dust, GLuint discs, DustTextures disc_dust,
                       bool encode_srgb, bool dither) const {
  program_.use();
  program_.set("u_scene", 0);
  program_.set("u_accumulation", 1);
  program_.set("u_discs", 2);
  program_.set("u_disc_accumulation", 3);
  program_.set("u_weight", 4);
  program_.set("u_disc_weight", 5);
  program_.set("u_encode_srgb", encode_srgb ? 1 : 0);
  program_.set("u_dither", dither ? 1 : 0);
  const GLuint textures[6] = {scene_texture, dust.sums, discs, disc_dust.sums, dust.weights, disc_dust.weights};
  for (GLenum unit = 0; unit < 6; ++unit) {
    gl_.ActiveTexture(GL_TEXTURE0 + unit);
    gl_.BindTexture(GL_TEXTURE_2D, textures[unit]);
  }
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_BLEND);
  gl_.BindVertexArray(vao_);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  // Units 4 and 5 belong to the airframes' shadow map and the dust's noise.
  for (GLenum unit = 4; unit < 6; ++unit) {
    gl_.ActiveTexture(GL_TEXTURE0 + unit);
    gl_.BindTexture(GL_TEXTURE_2D, 0);
  }
  gl_.ActiveTexture(GL_TEXTURE0);
}

}  // namespace brownout::render
