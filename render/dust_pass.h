#pragma once
// Dust: optical-depth accumulation through instanced billboards, exact and
// order independent (DESIGN.md, Rendering). Adds (tau L, tau) per pixel into
// the bound RGBA32F target.

#include <filesystem>
#include <span>
#include <string>

#include "physics/cluster.h"
#include "render/camera.h"
#include "render/render_settings.h"
#include "render/shader_program.h"

namespace brownout::render {

struct DustDrawStats {
  size_t drawn = 0;                     // clusters with tau(0) > epsilon
  size_t skipped = 0;                   // clusters too faint to matter or behind the eye
  unsigned long long fragments = 0;     // fragments that reached the target (when counted)
};

class DustPass {
 public:
  // `fragment_file` is dust.frag; benchmarks swap in their own shaders.
  DustPass(const Gl& gl, const std::filesystem::path& shader_dir,
           const std::string& fragment_file = "dust.frag",
           const std::string& vertex_file = "dust.vert");
  ~DustPass();

  // Uploads the clusters that matter and draws them. `distance_texture`
  // holds each pixel's ray parameter of the terrain (1e30 for sky).
  DustDrawStats draw(const Camera& camera, const RenderSettings& settings,
                     std::span<const physics::Cluster> clusters, GLuint distance_texture,
                     bool count_fragments = false);

 private:
  // Draws instances [first, first + count) of the uploaded buffer.
  unsigned long long draw_instances(const ShaderProgram& program, const Camera& camera,
                                    const RenderSettings& settings, size_t first, size_t count,
                                    bool count_fragments);

  const Gl& gl_;
  // Two builds of one shader: clusters well ahead of the eye need only the
  // terrain end of their visible segment; the rest need both ends.
  ShaderProgram eye_outside_;
  ShaderProgram eye_near_;
  GLuint vao_ = 0;
  GLuint instance_buffer_ = 0;
  GLuint query_ = 0;
  std::vector<float> instances_;  // scratch: 8 floats a cluster, eye-outside ones first
  std::vector<float> near_;       // scratch: the eye-near ones
};

}  // namespace brownout::render
