#pragma once
// The clouds' shadow (cluster_lighting.h, SunShadow) as a 3-D texture for
// the surface shaders: terrain and aircraft take the direct sun times
// exp(-tau) from it (shaders/sun_shadow.glsl).

#include "render/cluster_lighting.h"
#include "render/gl_loader.h"
#include "render/shader_program.h"

namespace brownout::render {

class SunShadowTexture {
 public:
  // The texture unit the surface shaders read the shadow from (the dust
  // pass uses unit 0 for the terrain distance).
  static constexpr int kUnit = 3;

  explicit SunShadowTexture(const Gl& gl);
  ~SunShadowTexture();
  SunShadowTexture(const SunShadowTexture&) = delete;
  SunShadowTexture& operator=(const SunShadowTexture&) = delete;

  // The frame's shadow; an empty one casts none.
  void upload(const SunShadow& shadow);
  // Binds the texture to kUnit and sets u_shadowed, u_shadow_from_world and
  // u_sun_depth on the bound program.
  void use(const ShaderProgram& program) const;

 private:
  const Gl& gl_;
  GLuint texture_ = 0;
  bool shadowed_ = false;
  Eigen::Matrix4f texture_from_world_ = Eigen::Matrix4f::Identity();
};

}  // namespace brownout::render
