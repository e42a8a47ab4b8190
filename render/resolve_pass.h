#pragma once
// Resolve: composites the accumulated dust over the scene,
// out = L_dust (1 - T) + T scene with T = exp(-sum tau) and L_dust the
// weighted mean sum(w tau L) / sum(w tau) (dust.frag).

#include <filesystem>

#include "render/shader_program.h"

namespace brownout::render {

// A dust target's two textures: the sums (w tau L, tau) and the colour's
// weights, sum(w tau) (R).
struct DustTextures {
  GLuint sums = 0;
  GLuint weights = 0;
};

class ResolvePass {
 public:
  ResolvePass(const Gl& gl, const std::filesystem::path& shader_dir);
  ~ResolvePass();
  // Draws into the bound 8-bit target; sRGB-encodes when `encode_srgb`.
  // `discs`: the rotor discs' layer (premultiplied RGBA, zero where none)
  // and `disc_dust` the dust in front of them (resolve.frag).
  // `dither`: ordered dithering before the 8-bit write (resolve.frag).
  void draw(GLuint scene_texture, DustTextures dust, GLuint discs, DustTextures disc_dust, bool encode_srgb,
            bool dither) const;

 private:
  const Gl& gl_;
  ShaderProgram program_;
  GLuint vao_ = 0;
};

}  // namespace brownout::render
