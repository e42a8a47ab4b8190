#include "render/dust_detail_texture.h"

#include "render/dust_detail.h"

namespace brownout::render {

DustDetailTexture::DustDetailTexture(const Gl& gl) : gl_(gl) {
  // Baked once a process (about 50 ms): every renderer uploads the same tile.
  static const DetailTile tile = bake_detail_tile();
  gl_.GenTextures(1, &texture_);
  gl_.BindTexture(GL_TEXTURE_3D, texture_);
  // Trilinear within and between mip levels: a cluster drawn small, or at
  // a coarse level of the multi-resolution pass, reads its lumps averaged
  // over its cells instead of aliasing them into flicker.
  gl_.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    gl_.TexParameteri(GL_TEXTURE_3D, wrap, GL_REPEAT);  // the tile is periodic
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  int side = tile.size;
  for (size_t l = 0; l < tile.levels.size(); ++l, side /= 2)
    gl_.TexImage3D(GL_TEXTURE_3D, GLint(l), GL_RGBA16F, side, side, side, 0, GL_RGBA, GL_FLOAT,
                   tile.levels[l].data());
  gl_.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, GLint(tile.levels.size() - 1));
  gl_.BindTexture(GL_TEXTURE_3D, 0);
  check_gl(gl_, "dust detail texture");
}

DustDetailTexture::~DustDetailTexture() { gl_.DeleteTextures(1, &texture_); }

void DustDetailTexture::use(const ShaderProgram& program) const {
  program.set("u_detail_noise", kUnit);
  gl_.ActiveTexture(GL_TEXTURE0 + kUnit);
  gl_.BindTexture(GL_TEXTURE_3D, texture_);
  gl_.ActiveTexture(GL_TEXTURE0);
}

}  // namespace brownout::render
