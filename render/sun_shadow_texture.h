#pragma once
// The sun's shadows for the surface shaders (shaders/sun_shadow.glsl): the
// clouds' (cluster_lighting.h, SunShadow) as a 3-D texture, terrain and
// aircraft taking the direct sun times exp(-tau) from it; and the
// terrain's (terrain_sun_shadow.h) as a 2-D map of the sun's horizon height.

#include "render/cluster_lighting.h"
#include "render/terrain_sun_shadow.h"
#include "render/gl_loader.h"
#include "render/shader_program.h"

namespace brownout::render {

class SunShadowTexture {
 public:
  // The texture unit the surface shaders read the shadow from (the dust
  // pass uses unit 0 for the terrain distance).
  static constexpr int kUnit = 3;
  static constexpr int kTerrainUnit = 7;  // ... and the terrain's

  explicit SunShadowTexture(const Gl& gl);
  ~SunShadowTexture();
  SunShadowTexture(const SunShadowTexture&) = delete;
  SunShadowTexture& operator=(const SunShadowTexture&) = delete;

  // The frame's shadow; an empty one casts none.
  void upload(const SunShadow& shadow);
  // The terrain's shadow, kept until the next; an empty map casts none.
  void upload_terrain(const TerrainSunShadow& terrain);
  bool terrain_shadowed() const { return terrain_shadowed_; }
  // Binds the textures to kUnit and kTerrainUnit and sets their uniforms
  // (u_shadowed, u_shadow_from_world, u_sun_depth, u_terrain_*) on the
  // bound program.
  void use(const ShaderProgram& program) const;

 private:
  const Gl& gl_;
  GLuint texture_ = 0;
  bool shadowed_ = false;
  Eigen::Matrix4f texture_from_world_ = Eigen::Matrix4f::Identity();
  GLuint terrain_texture_ = 0;
  bool terrain_shadowed_ = false;
  Eigen::Matrix3f terrain_from_world_ = Eigen::Matrix3f::Identity();
  Eigen::Vector3f terrain_sun_ = Eigen::Vector3f::Zero();  // the sun's angular radius, elevation (rad), its tangent
};

}  // namespace brownout::render
