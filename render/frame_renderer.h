#pragma once
// One frame: sky, terrain, dust, resolve, read-back. Owns the render
// targets for one image size and the passes.

#include <filesystem>
#include <memory>
#include <span>

#include "physics/cluster.h"
#include "render/camera.h"
#include "render/dust_pass.h"
#include "render/framebuffer.h"
#include "render/image.h"
#include "render/render_settings.h"
#include "render/resolve_pass.h"
#include "render/sky_pass.h"
#include "render/terrain_mesh.h"
#include "render/terrain_pass.h"

namespace brownout::render {

class GlContext;

class FrameRenderer {
 public:
  // `terrain` may be null (sky and dust only).
  FrameRenderer(const GlContext& context, const std::filesystem::path& shader_dir, int width,
                int height, const TerrainMesh* terrain);

  // Renders one frame; camera.width/height must match the renderer's size.
  Image render(const Camera& camera, const RenderSettings& settings,
               std::span<const physics::Cluster> clusters);
  const DustDrawStats& last_dust_stats() const { return dust_stats_; }

 private:
  const Gl& gl_;
  int width_, height_;
  Framebuffer scene_;         // colour RGBA32F, ray distance R32F, depth
  Framebuffer accumulation_;  // sum (tau L, tau), RGBA32F
  Framebuffer output_;        // RGBA8
  SkyPass sky_;
  std::unique_ptr<TerrainPass> terrain_;
  DustPass dust_;
  ResolvePass resolve_;
  DustDrawStats dust_stats_;
};

}  // namespace brownout::render
