#include "render/dust_pass.h"

#include <cmath>

#include "physics/obscuration.h"
#include "render/camera_uniforms.h"

namespace brownout::render {
namespace {

// Rays farther than this many sigma ahead of a cluster's closest approach
// see none of its eye-side tail: Phi(-5.5) = 1.9e-8.
constexpr double kTailSigmas = 5.5;
// Corner radius over apothem of the billboard octagon, 1 / cos(pi/8).
constexpr double kOctagonCorner = 1.0823922002923940;

}  // namespace

DustPass::DustPass(const Gl& gl, const std::filesystem::path& shader_dir,
                   const std::string& fragment_file, const std::string& vertex_file)
    : gl_(gl),
      eye_outside_(gl, shader_dir, vertex_file, fragment_file, {"EYE_OUTSIDE"}),
      eye_near_(gl, shader_dir, vertex_file, fragment_file) {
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
  // Keep only clusters whose central optical depth can reach epsilon and
  // that are not wholly behind the eye, and sort them by whether a ray they
  // are drawn for can see their eye-side tail.
  DustDrawStats stats;
  instances_.clear();
  near_.clear();
  for (const physics::Cluster& c : clusters) {
    const double tau0 = physics::central_optical_depth(c);
    if (!(tau0 > s.epsilon)) {
      ++stats.skipped;
      continue;
    }
    const double b_max = physics::cutoff_impact_parameter(c, s.epsilon);
    const Eigen::Vector3d to_centre = c.position - camera.position;
    const double depth = to_centre.dot(camera.forward);
    // Every point of a forward ray is then farther than b_max from the
    // centroid: what it could see is below tau0 Q(b_max / sigma) < epsilon.
    if (depth < -b_max) {
      ++stats.skipped;
      continue;
    }
    // Drawn as a billboard (dust.vert's test, with a 1% margin against float
    // rounding), every ray it covers lies in the cutoff cone in front of
    // the eye, with s_c >= sqrt(L^2 - b_max^2).
    const double L2 = to_centre.squaredNorm();
    const double cone2 = L2 - b_max * b_max;
    bool eye_outside = false;
    if (cone2 > 0.0) {
      const double extent = 1.01 * kOctagonCorner * b_max * std::sqrt(L2 / cone2);
      eye_outside = depth - extent > camera.near_m && depth + extent < camera.far_m &&
                    cone2 > std::pow(kTailSigmas * c.sigma, 2);
    }
    const float v[8] = {float(c.position.x()), float(c.position.y()), float(c.position.z()),
                        float(c.sigma),        c.color.x(),           c.color.y(),
                        c.color.z(),           float(tau0)};
    auto& target = eye_outside ? instances_ : near_;
    target.insert(target.end(), v, v + 8);
    ++stats.drawn;
  }
  if (stats.drawn == 0) return stats;
  const size_t outside = instances_.size() / 8;
  instances_.insert(instances_.end(), near_.begin(), near_.end());

  gl_.BindVertexArray(vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(instances_.size() * sizeof(float)), instances_.data(),
                 GL_STREAM_DRAW);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, distance_texture);
  // Additive: sum of (tau L, tau) is independent of the drawing order.
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_BLEND);
  gl_.BlendEquation(GL_FUNC_ADD);
  gl_.BlendFunc(GL_ONE, GL_ONE);
  stats.fragments += draw_instances(eye_outside_, camera, s, 0, outside, count_fragments);
  stats.fragments += draw_instances(eye_near_, camera, s, outside, stats.drawn - outside, count_fragments);
  gl_.Disable(GL_BLEND);
  gl_.BindVertexArray(0);
  check_gl(gl_, "dust pass");
  return stats;
}

unsigned long long DustPass::draw_instances(const ShaderProgram& program, const Camera& camera,
                                            const RenderSettings& s, size_t first, size_t count,
                                            bool count_fragments) {
  if (count == 0) return 0;
  program.use();
  set_camera_uniforms(program, camera);
  program.set("u_camera_up", Eigen::Vector3f(camera.up.cast<float>()));
  program.set("u_camera_right", Eigen::Vector3f(camera.right().cast<float>()));
  program.set("u_epsilon", s.epsilon);
  program.set("u_near", float(camera.near_m));
  program.set("u_far", float(camera.far_m));
  program.set("u_lit", s.lit ? 1 : 0);
  program.set("u_sun_direction", s.sun_direction);
  program.set("u_sun_color", s.sun_color);
  program.set("u_ambient", s.ambient);
  program.set("u_phase_g", s.phase_g);
  program.set("u_distance", 0);
  // Point the per-instance attributes at this group's first instance.
  for (GLuint a = 0; a < 2; ++a)
    gl_.VertexAttribPointer(a, 4, GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                            reinterpret_cast<const void*>((first * 8 + a * 4) * sizeof(float)));
  if (count_fragments) gl_.BeginQuery(GL_SAMPLES_PASSED, query_);
  gl_.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 8, GLsizei(count));
  unsigned long long samples = 0;
  if (count_fragments) {
    gl_.EndQuery(GL_SAMPLES_PASSED);
    GLuint64 n = 0;
    gl_.GetQueryObjectui64v(query_, GL_QUERY_RESULT, &n);
    samples = n;
  }
  return samples;
}

}  // namespace brownout::render
