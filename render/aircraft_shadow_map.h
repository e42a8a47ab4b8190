#pragma once
// The aircraft's shadow on the terrain and the dust: a depth map of the
// airframes seen from the sun (an orthographic view of a sphere around
// them), which the terrain and dust shaders compare their own depth against
// (shaders/aircraft_shadow.glsl), and beside it the turning blades' shadow:
// the sunlight the rotor discs pass over the shutter (the product of 1 -
// each's blade cover, rotor_blur.h) with the nearest disc's depth. A pilot judges height from
// the own aircraft's shadow on the ground; it is lost when the dust covers
// it, which the frame must show.

#include <filesystem>

#include <Eigen/Dense>

#include "render/framebuffer.h"
#include "render/shader_program.h"

namespace brownout::render {

class AircraftShadowMap {
 public:
  // Texels a side: 2 cm each over the UH-60M's 21 m sphere. The shadow's
  // area (the blades' with it) converges with the size (its edge is
  // within a texel): -1.56%, -1.02% and -0.33% from 4096's at 256, 512 and
  // 1024 (tests/render/aircraft_shadow_test.cpp).
  static constexpr int kSize = 1024;
  static constexpr int kUnit = 4;       // texture unit the terrain shader reads it from
  static constexpr int kRotorUnit = 6;  // ... and the blades' shadow

  AircraftShadowMap(const Gl& gl, const std::filesystem::path& shader_dir, int size = kSize);
  int size() const { return map_.width(); }

  // Starts a frame's map: the view along `sun` (unit, towards the sun) of
  // the sphere (centre, radius), bound and cleared. Draw each airframe with
  // depth_program() and light_view_projection(); then call begin_discs()
  // and draw each rotor disc with disc_program() (its blades' uniforms
  // set, AircraftPass::draw_disc_shadows); then end().
  void begin(const Eigen::Vector3d& sun, const Eigen::Vector3d& centre, double radius);
  void begin_discs();
  void end();
  // A frame without aircraft: casts nothing.
  void clear() { active_ = false; }

  const ShaderProgram& depth_program() const { return depth_program_; }
  const ShaderProgram& disc_program() const { return disc_program_; }
  const Eigen::Matrix4f& light_view_projection() const { return light_view_projection_; }
  // Binds the maps to kUnit and kRotorUnit and sets u_aircraft_shadowed,
  // u_aircraft_shadow_from_world, u_aircraft_shadow, u_rotor_shadow and
  // u_aircraft_shadow_texel on the bound program.
  void use(const ShaderProgram& program) const;
  // What every program that reads aircraft_shadow.glsl calls: both samplers
  // on their own units whether or not a map is read (two sampler types on
  // one unit make a draw an error), then `map`'s use(), or no shadow when
  // null.
  static void use_or_none(const AircraftShadowMap* map, const ShaderProgram& program);

 private:
  const Gl& gl_;
  Framebuffer map_;
  ShaderProgram depth_program_;
  ShaderProgram disc_program_;
  Eigen::Matrix4f light_view_projection_ = Eigen::Matrix4f::Identity();
  float texel_m_ = 0.0f;  // a texel's side, m
  bool active_ = false;
};

}  // namespace brownout::render
