#pragma once
// Resolve: composites the accumulated dust over the scene,
// out = L_dust (1 - T) + T scene with T = exp(-sum tau).

#include <filesystem>

#include "render/shader_program.h"

namespace brownout::render {

class ResolvePass {
 public:
  ResolvePass(const Gl& gl, const std::filesystem::path& shader_dir);
  ~ResolvePass();
  // Draws into the bound 8-bit target; sRGB-encodes when `encode_srgb`.
  // `discs`: the rotor discs' layer (premultiplied RGBA, zero where none)
  // and `disc_accumulation` the dust in front of them (resolve.frag).
  // `dither`: ordered dithering before the 8-bit write (resolve.frag).
  void draw(GLuint scene_texture, GLuint accumulation_texture, GLuint discs, GLuint disc_accumulation,
            bool encode_srgb, bool dither) const;

 private:
  const Gl& gl_;
  ShaderProgram program_;
  GLuint vao_ = 0;
};

}  // namespace brownout::render
