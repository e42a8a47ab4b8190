#include "tools/render_job.h"

#include <cstdlib>

#include "physics/error.h"

namespace brownout::tools {

std::filesystem::path resolve_shader_dir(const std::string& requested) {
  std::filesystem::path dir = requested;
  if (dir.empty()) {
    const char* env = std::getenv("BROWNOUT_SHADER_DIR");
    dir = (env && *env) ? env : BROWNOUT_DEFAULT_SHADER_DIR;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(dir / "dust.frag", ec))
    throw InputError("shaders: " + dir.string() +
                     ": no shaders there (give --shaders DIR or set BROWNOUT_SHADER_DIR)");
  return dir;
}

RenderJob::RenderJob(const Scene& scene, render::GlBackend backend,
                     const std::filesystem::path& shader_dir)
    : scene_(scene) {
  if (scene.terrain) {
    // Name the scene's key as well as the mesh's own problem.
    try {
      terrain_ = std::make_unique<render::TerrainMesh>(
          render::load_terrain_mesh(scene.terrain->mesh, scene.terrain->options));
    } catch (const InputError& e) {
      throw InputError(scene.terrain->mesh_loc, "terrain.mesh", e.what());
    }
  }
  context_ = render::create_gl_context(backend);
  renderer_ = std::make_unique<render::FrameRenderer>(
      *context_, shader_dir, scene.camera.width, scene.camera.height, terrain_.get());
}

RenderJob::~RenderJob() = default;

render::Image RenderJob::render_frame(int /*k*/) {
  // The scene is static until flights arrive: every frame shows the same
  // camera and clusters.
  return renderer_->render(scene_.camera, scene_.settings, scene_.clusters);
}

}  // namespace brownout::tools
