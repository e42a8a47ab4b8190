#pragma once
// The detail tile (dust_detail.h) as a mip-mapped, repeating RGBA16F 3-D
// texture for the dust shaders (shaders/dust_detail.glsl). Made once per
// dust pass; 2.3 MB with its mip levels.

#include "render/gl_loader.h"
#include "render/shader_program.h"

namespace brownout::render {

class DustDetailTexture {
 public:
  // The texture unit the dust fragment shaders read it from (they read the
  // terrain distance from unit 0; the upsampling uses 0-3).
  static constexpr int kUnit = 5;

  explicit DustDetailTexture(const Gl& gl);
  ~DustDetailTexture();
  DustDetailTexture(const DustDetailTexture&) = delete;
  DustDetailTexture& operator=(const DustDetailTexture&) = delete;

  // Binds the texture to kUnit and sets u_detail_noise on the bound program.
  void use(const ShaderProgram& program) const;

 private:
  const Gl& gl_;
  GLuint texture_ = 0;
};

}  // namespace brownout::render
