#include "render/sky_pass.h"

#include <cmath>

#include "render/camera_uniforms.h"

namespace brownout::render {

SkyPass::SkyPass(const Gl& gl, const std::filesystem::path& shader_dir)
    : gl_(gl), program_(gl, shader_dir, "fullscreen.vert", "sky.frag") {
  gl_.GenVertexArrays(1, &vao_);
}

SkyPass::~SkyPass() { gl_.DeleteVertexArrays(1, &vao_); }

void SkyPass::draw(const Camera& camera, const RenderSettings& s) const {
  program_.use();
  set_camera_uniforms(program_, camera);
  program_.set("u_lit", s.lit ? 1 : 0);
  program_.set("u_background", s.background);
  program_.set("u_zenith", s.sky_zenith);
  program_.set("u_horizon", s.sky_horizon);
  // Below the horizon (beyond the terrain's edge): the horizon haze over
  // a ground of middling albedo.
  program_.set("u_ground_haze", Eigen::Vector3f(s.sky_horizon * 0.7f));
  program_.set("u_sun_direction", s.sun_direction);
  program_.set("u_sun_color", s.sun_color);
  program_.set("u_sun_cos_radius", s.sun_disc ? std::cos(s.sun_angular_radius_rad) : 2.0f);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.DepthMask(GL_FALSE);
  gl_.BindVertexArray(vao_);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  gl_.DepthMask(GL_TRUE);
}

}  // namespace brownout::render
