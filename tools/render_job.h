#pragma once
// Everything needed to turn a scene into frames: the GL context, the terrain
// on the GPU, the frame renderer. Used by `brownout render`, the tests and
// the benchmarks alike.

#include <filesystem>
#include <memory>

#include "render/frame_renderer.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "tools/flight_job.h"
#include "tools/scene.h"

namespace brownout::tools {

// Where shaders are found: `requested` if given, else $BROWNOUT_SHADER_DIR,
// else the source tree the program was built from. Throws InputError when
// the folder has no shaders.
std::filesystem::path resolve_shader_dir(const std::string& requested);

class RenderJob {
 public:
  // Creates the context (SystemError if none can be made).
  RenderJob(const Scene& scene, render::GlBackend backend, const std::filesystem::path& shader_dir);
  ~RenderJob();

  // Frame k of the scene, at t = k / fps exactly. With dust physics, the
  // flight is simulated up to that time (frames must come in order).
  render::Image render_frame(int k);
  // The camera of frame k (fixed, or riding in the cockpit).
  render::Camera camera_at(int k) const;
  const render::GlContext& context() const { return *context_; }
  const render::FrameRenderer& renderer() const { return *renderer_; }

 private:
  const Scene& scene_;
  std::unique_ptr<render::GlContext> context_;
  std::unique_ptr<render::FrameRenderer> renderer_;
  std::unique_ptr<FlightJob> flight_;
};

}  // namespace brownout::tools
