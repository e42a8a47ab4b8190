#pragma once
// Terrain: the mesh, lit by sun and ambient light, with depth. Also writes
// each pixel's distance along its view ray, which the dust pass clips to.

#include <filesystem>

#include "render/camera.h"
#include "render/render_settings.h"
#include "render/shader_program.h"
#include "render/aircraft_shadow_map.h"
#include "render/sun_shadow_texture.h"
#include "render/triangle_mesh.h"

namespace brownout::render {

class TerrainPass {
 public:
  TerrainPass(const Gl& gl, const std::filesystem::path& shader_dir, const TriangleMesh& mesh);
  ~TerrainPass();
  // `shadow`: the clouds' shadow on the sunlit terrain, `aircraft_shadow`
  // the airframes' (none when null).
  void draw(const Camera& camera, const RenderSettings& settings, const SunShadowTexture* shadow = nullptr,
            const AircraftShadowMap* aircraft_shadow = nullptr) const;

 private:
  const Gl& gl_;
  ShaderProgram program_;           // without the terrain's shadow map
  ShaderProgram shadowed_program_;  // with it (TERRAIN_SHADOWED)
  GLuint vao_ = 0;
  GLuint buffers_[2] = {0, 0};
  GLsizei index_count_ = 0;
};

}  // namespace brownout::render
