#include "render/sun_shadow_texture.h"

#include "render/gl_loader.h"

namespace brownout::render {

SunShadowTexture::SunShadowTexture(const Gl& gl) : gl_(gl) {
  gl_.GenTextures(1, &texture_);
  gl_.BindTexture(GL_TEXTURE_3D, texture_);
  // Trilinear between texels; the edges clamp (cluster_lighting.h says why
  // the outer texels hold what lies beyond the grid).
  gl_.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    gl_.TexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
  const float none = 0.0f;
  gl_.TexImage3D(GL_TEXTURE_3D, 0, GL_R32F, 1, 1, 1, 0, GL_RED, GL_FLOAT, &none);
  gl_.BindTexture(GL_TEXTURE_3D, 0);
  // The terrain's: bilinear between cell centres, clamped (the shader
  // leaves off-map points lit).
  gl_.GenTextures(1, &terrain_texture_);
  gl_.BindTexture(GL_TEXTURE_2D, terrain_texture_);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T}) gl_.TexParameteri(GL_TEXTURE_2D, wrap, GL_CLAMP_TO_EDGE);
  const float nothing[3] = {kNoTerrain, 0.0f, kNoTerrain};
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, 1, 1, 0, GL_RGB, GL_FLOAT, nothing);
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  check_gl(gl_, "sun shadow texture");
}

SunShadowTexture::~SunShadowTexture() {
  gl_.DeleteTextures(1, &texture_);
  gl_.DeleteTextures(1, &terrain_texture_);
}

void SunShadowTexture::upload_terrain(const TerrainSunShadow& terrain) {
  terrain_shadowed_ = !terrain.empty();
  if (!terrain_shadowed_) return;
  terrain_from_world_ = terrain.texture_from_world();
  terrain_sun_ = Eigen::Vector3f(float(0.5 * kSunAngularDiameter), float(terrain.elevation), float(terrain.tan_elevation));
  gl_.BindTexture(GL_TEXTURE_2D, terrain_texture_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  // RGB: h_s, its crest's distance, the ground.
  std::vector<float> texels(3 * terrain.ground.size());
  for (size_t i = 0; i < terrain.ground.size(); ++i) {
    texels[3 * i] = terrain.horizon[2 * i];
    texels[3 * i + 1] = terrain.horizon[2 * i + 1];
    texels[3 * i + 2] = terrain.ground[i];
  }
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, terrain.nx, terrain.ny, 0, GL_RGB, GL_FLOAT, texels.data());
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  check_gl(gl_, "terrain shadow upload");
}

void SunShadowTexture::upload(const SunShadow& shadow) {
  shadowed_ = !shadow.empty();
  if (!shadowed_) return;
  texture_from_world_ = shadow.texture_from_world.cast<float>();
  gl_.BindTexture(GL_TEXTURE_3D, texture_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl_.TexImage3D(GL_TEXTURE_3D, 0, GL_R32F, shadow.size[0], shadow.size[1], shadow.size[2], 0, GL_RED, GL_FLOAT,
                 shadow.depth.data());
  gl_.BindTexture(GL_TEXTURE_3D, 0);
  check_gl(gl_, "sun shadow upload");
}

void SunShadowTexture::use(const ShaderProgram& program) const {
  program.set("u_shadowed", shadowed_ ? 1 : 0);
  program.set("u_shadow_from_world", texture_from_world_);
  program.set("u_sun_depth", kUnit);
  gl_.ActiveTexture(GL_TEXTURE0 + kUnit);
  gl_.BindTexture(GL_TEXTURE_3D, texture_);
  program.set("u_terrain_shadowed", terrain_shadowed_ ? 1 : 0);
  program.set("u_terrain_shadow_from_world", terrain_from_world_);
  program.set("u_terrain_horizon", kTerrainUnit);
  program.set("u_terrain_sun", terrain_sun_);
  gl_.ActiveTexture(GL_TEXTURE0 + kTerrainUnit);
  gl_.BindTexture(GL_TEXTURE_2D, terrain_texture_);
  gl_.ActiveTexture(GL_TEXTURE0);
}

}  // namespace brownout::render
