#include "render/aircraft_shadow_map.h"

namespace brownout::render {

AircraftShadowMap::AircraftShadowMap(const Gl& gl, const std::filesystem::path& shader_dir, int size)
    : gl_(gl),
      map_(gl, size, size, {ColorFormat::kRgba32f}, true),
      depth_program_(gl, shader_dir, "aircraft.vert", "depth_only.frag"),
      disc_program_(gl, shader_dir, "aircraft.vert", "rotor_shadow.frag") {
  // The airframes' depth and the blades' light, both filtered over 2 x 2
  // texels; the depth compared in the shader (sampler2DShadow).
  for (const GLuint texture : {map_.depth_texture(), map_.color_texture(0)}) {
    gl_.BindTexture(GL_TEXTURE_2D, texture);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  gl_.BindTexture(GL_TEXTURE_2D, map_.depth_texture());
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  check_gl(gl_, "aircraft shadow map");
}

void AircraftShadowMap::begin(const Eigen::Vector3d& sun_in, const Eigen::Vector3d& centre, double radius) {
  const Eigen::Vector3d sun = sun_in.normalized();
  // The sun's eye 2 radii out: the sphere spans depths 1 to 3 radii.
  const Eigen::Vector3d back = sun;  // the view looks along -sun
  const Eigen::Vector3d helper = std::abs(sun.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d right = helper.cross(back).normalized(), up = back.cross(right);
  const Eigen::Vector3d eye = centre + 2.0 * radius * sun;
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = up.transpose();
  view.block<1, 3>(2, 0) = back.transpose();
  view.block<3, 1>(0, 3) = -view.block<3, 3>(0, 0) * eye;
  // Orthographic: x, y in [-r, r], view depth from r to 3 r to [-1, 1].
  const double n = radius, f = 3.0 * radius;
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = 1.0 / radius;
  ortho(1, 1) = 1.0 / radius;
  ortho(2, 2) = -2.0 / (f - n);
  ortho(2, 3) = -(f + n) / (f - n);
  light_view_projection_ = (ortho * view).cast<float>();
  texel_m_ = float(2.0 * radius / map_.width());
  map_.bind();
  gl_.ClearDepth(1.0);
  gl_.Clear(GL_DEPTH_BUFFER_BIT);
  // No disc: all the sunlight passes (R), at the farthest depth (A).
  const float open[4] = {1, 0, 0, 1};
  gl_.ClearBufferfv(GL_COLOR, 0, open);
  // The airframes write depth only.
  gl_.ColorMaski(0, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  active_ = true;
}

void AircraftShadowMap::begin_discs() {
  // Every disc's cover whatever lies nearer the sun (a receiver compares
  // its depth with the disc's): the light passed multiplies (R: source
  // times destination), the nearest disc's depth is kept (A: MIN).
  gl_.ColorMaski(0, GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_BLEND);
  gl_.BlendEquationSeparate(GL_FUNC_ADD, GL_MIN);
  gl_.BlendFuncSeparate(GL_DST_COLOR, GL_ZERO, GL_ONE, GL_ONE);
}

void AircraftShadowMap::end() {
  gl_.Disable(GL_BLEND);
  gl_.BlendEquation(GL_FUNC_ADD);
  gl_.BlendFunc(GL_ONE, GL_ZERO);
  gl_.ColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl_.Disable(GL_DEPTH_TEST);
}

void AircraftShadowMap::use(const ShaderProgram& program) const {
  program.set("u_aircraft_shadowed", active_ ? 1 : 0);
  // Clip space to texture coordinates and depth in [0, 1].
  Eigen::Matrix4f to_texture = Eigen::Matrix4f::Identity();
  to_texture.topLeftCorner<3, 3>() *= 0.5f;
  to_texture.topRightCorner<3, 1>().setConstant(0.5f);
  program.set("u_aircraft_shadow_from_world", Eigen::Matrix4f(to_texture * light_view_projection_));
  program.set("u_aircraft_shadow", kUnit);
  program.set("u_aircraft_shadow_texel", texel_m_);
  gl_.ActiveTexture(GL_TEXTURE0 + kUnit);
  gl_.BindTexture(GL_TEXTURE_2D, map_.depth_texture());
  program.set("u_rotor_shadow", kRotorUnit);
  gl_.ActiveTexture(GL_TEXTURE0 + kRotorUnit);
  gl_.BindTexture(GL_TEXTURE_2D, map_.color_texture(0));
  gl_.ActiveTexture(GL_TEXTURE0);
}

void AircraftShadowMap::use_or_none(const AircraftShadowMap* map, const ShaderProgram& program) {
  program.set("u_aircraft_shadow", kUnit);
  program.set("u_rotor_shadow", kRotorUnit);
  if (map)
    map->use(program);
  else
    program.set("u_aircraft_shadowed", 0);
}

}  // namespace brownout::render
