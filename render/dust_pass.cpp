#include "render/dust_pass.h"

#include <cmath>

#include "physics/obscuration.h"
#include "render/camera_uniforms.h"

namespace brownout::render {

DustPass::DustPass(const Gl& gl, const std::filesystem::path& shader_dir,
                   const std::string& fragment_file)
    : gl_(gl), program_(gl, shader_dir, "dust.vert", fragment_file) {
  gl_.GenVertexArrays(1, &vao_);
  gl_.BindVertexArray(vao_);
  gl_.GenBuffers(1, &instance_buffer_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
  for (GLuint a = 0; a < 2; ++a) {
    gl_.EnableVertexAttribArray(a);
    gl_.VertexAttribPointer(a, 4, GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                            reinterpret_cast<const void*>(size_t(a) * 4 * sizeof(float)));
    gl_.VertexAttribDivisor(a, 1);
  }
  gl_.BindVertexArray(0);
  gl_.GenQueries(1, &query_);
  check_gl(gl_, "dust pass set-up");
}

DustPass::~DustPass() {
  gl_.DeleteQueries(1, &query_);
  gl_.DeleteBuffers(1, &instance_buffer_);
  gl_.DeleteVertexArrays(1, &vao_);
}

DustDrawStats DustPass::draw(const Camera& camera, const RenderSettings& s,
                             std::span<const physics::Cluster> clusters, GLuint distance_texture,
                             bool count_fragments) {
  // Keep only clusters whose central optical depth can reach epsilon.
  DustDrawStats stats;
  instances_.clear();
  for (const physics::Cluster& c : clusters) {
    const double tau0 = physics::central_optical_depth(c);
    if (!(tau0 > s.epsilon)) {
      ++stats.skipped;
      continue;
    }
    const float v[8] = {float(c.position.x()), float(c.position.y()), float(c.position.z()),
                        float(c.sigma),        c.color.x(),           c.color.y(),
                        c.color.z(),           float(tau0)};
    instances_.insert(instances_.end(), v, v + 8);
    ++stats.drawn;
  }
  if (stats.drawn == 0) return stats;

  program_.use();
  set_camera_uniforms(program_, camera);
  program_.set("u_camera_up", Eigen::Vector3f(camera.up.cast<float>()));
  program_.set("u_camera_right", Eigen::Vector3f(camera.right().cast<float>()));
  program_.set("u_epsilon", s.epsilon);
  // Closer than this, a billboard's far corner could fall behind the near
  // plane while its rays are in view: cover the screen instead.
  const double t = std::tan(0.5 * camera.vertical_fov_rad);
  const double corner = std::sqrt(1.0 + t * t * (1.0 + camera.aspect() * camera.aspect()));
  program_.set("u_fullscreen_distance", float(1.5 * camera.near_m * corner));
  program_.set("u_lit", s.lit ? 1 : 0);
  program_.set("u_sun_direction", s.sun_direction);
  program_.set("u_sun_color", s.sun_color);
  program_.set("u_ambient", s.ambient);
  program_.set("u_phase_g", s.phase_g);
  program_.set("u_distance", 0);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, distance_texture);

  gl_.BindVertexArray(vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(instances_.size() * sizeof(float)), instances_.data(),
                 GL_STREAM_DRAW);
  // Additive: sum of (tau L, tau) is independent of the drawing order.
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_BLEND);
  gl_.BlendEquation(GL_FUNC_ADD);
  gl_.BlendFunc(GL_ONE, GL_ONE);
  if (count_fragments) gl_.BeginQuery(GL_SAMPLES_PASSED, query_);
  gl_.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 8, GLsizei(stats.drawn));
  if (count_fragments) {
    gl_.EndQuery(GL_SAMPLES_PASSED);
    GLuint64 samples = 0;
    gl_.GetQueryObjectui64v(query_, GL_QUERY_RESULT, &samples);
    stats.fragments = samples;
  }
  gl_.Disable(GL_BLEND);
  gl_.BindVertexArray(0);
  check_gl(gl_, "dust pass");
  return stats;
}

}  // namespace brownout::render
