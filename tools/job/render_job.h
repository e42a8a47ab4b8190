#pragma once
// Everything needed to turn a scene into frames: the GL context, the terrain
// on the GPU, the frame renderer. Used by `brownout render`, the tests and
// the benchmarks alike.

#include <filesystem>
#include <memory>

#include "render/frame_renderer.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/text_renderer.h"
#include "tools/job/flight_job.h"
#include "tools/job/physics_file.h"
#include "tools/scene/scene.h"

namespace brownout::tools {

// Where shaders are found: `requested` if given, else default_shader_dir()
// ($BROWNOUT_SHADER_DIR, the installed shaders, the source tree's). Throws
// InputError when the folder has no shaders.
std::filesystem::path resolve_shader_dir(const std::string& requested);

// A comparison's second side: a copy of the scene flying the second
// aircraft on the first's trajectory over the same ground.
std::unique_ptr<Scene> second_side_scene(const Scene& scene);

class RenderJob {
 public:
  // Creates the context (SystemError if none can be made).
  RenderJob(const Scene& scene, render::GlBackend backend, const std::filesystem::path& shader_dir);
  ~RenderJob();

  // Frame k of every view of the scene, at t = k / fps exactly. With dust
  // physics, the flight is simulated up to that time once for all views
  // (frames must come in order). `wanted` (if given) says which views to
  // draw; the others come back empty.
  std::vector<render::Image> render_views(int k, const std::vector<bool>& wanted = {});
  // Draws from a stored physics file (brownout simulate) instead of the
  // simulation: frames in any order, nothing simulated. The file must
  // belong to the scene (the caller checks); not owned.
  void use_physics_file(PhysicsFileReader* file) { stored_ = file; }
  // The first view's frame k.
  render::Image render_frame(int k) { return render_views(k).front(); }
  // The camera of a view at frame k (riding with side `side`'s aircraft).
  render::Camera camera_at(const ViewSpec& view, int k, size_t side = 0) const;
  // Side `side`'s aircraft pose at frame k (the trajectory's, or the hover;
  // a comparison's second side flies it moved by its offset; the stored one
  // when drawing from a physics file).
  physics::AircraftState pose_at(int k, size_t side = 0) const;
  // Size of the frames render_views returns: the image, or the comparison
  // frame (two panels and the strip).
  int output_width() const;
  int output_height() const;
  // The flight of side 0 or 1 (1 only when comparing); null before the
  // first frame or without dust physics.
  const FlightJob* flight(size_t side = 0) const { return side < sides_.size() ? sides_[side].flight.get() : nullptr; }
  // Wall time spent so far, s: simulating, and drawing (GL, read-back,
  // overlay, composition).
  double physics_seconds() const { return physics_seconds_; }
  double render_seconds() const { return render_seconds_; }
  // The render time split by stage (render/frame_stage_times.h), the
  // overlay and a comparison's panels included.
  render::FrameStageTimes stage_times() const {
    render::FrameStageTimes t = renderer_->stage_times();
    t.overlay = overlay_seconds_;
    return t;
  }
  const render::GlContext& context() const { return *context_; }
  const render::FrameRenderer& renderer() const { return *renderer_; }
  render::FrameRenderer& renderer() { return *renderer_; }

 private:
  const Scene& scene_;
  std::unique_ptr<render::GlContext> context_;
  std::unique_ptr<render::FrameRenderer> renderer_;
  // One side per aircraft: the scene's, and when comparing the second's
  // (a copy of the scene flying the other aircraft).
  struct Side {
    std::unique_ptr<Scene> own_scene;  // the second side's scene; null for the first
    const Scene* scene = nullptr;
    std::unique_ptr<FlightJob> flight;
    int aircraft_id = -1;
    std::vector<double> transmittance;  // eye to landing point, one per frame simulated
    physics::VisibilityMetrics metrics;  // at the newest frame
  };
  std::vector<Side> sides_;
  int next_frame_ = 0;  // frames below this have been simulated
  PhysicsFileReader* stored_ = nullptr;
  PhysicsFrame stored_frame_;  // frame stored_k_ of the file
  int stored_k_ = -1;
  std::unique_ptr<render::TextRenderer> text_;
  double physics_seconds_ = 0, render_seconds_ = 0, overlay_seconds_ = 0;
};

}  // namespace brownout::tools
