#pragma once
// The aircraft as chase and observer views see it: the airframe's outline
// (a cabin, a tapering tail boom with a fin, masts and pylons) lit like
// the terrain, and each rotor as a disc as opaque as its turning blades
// covered it while the shutter was open (render/rotor_blur.h). Writes ray distance like the terrain, so dust
// behind the aircraft is clipped. The discs, mostly see-through, go to a
// layer of their own (premultiplied colour and opacity, and their ray
// distance): the frame sees them through the dust in front of them and
// the dust behind them through them (frame_renderer.cpp).

#include <array>
#include <filesystem>
#include <vector>

#include "physics/aircraft_state.h"
#include "physics/rotor.h"
#include "render/camera.h"
#include "render/render_settings.h"
#include "render/shader_program.h"
#include "render/airframe.h"
#include "render/aircraft_shadow_map.h"
#include "render/sun_shadow_texture.h"
#include "render/triangle_mesh.h"

namespace brownout::render {

// A rotor's disc among AircraftMesh::disc_positions: its triangles, its
// blades and where it turns, in the body frame.
struct RotorDisc {
  int first = 0, count = 0;  // vertices
  physics::RotorSpec rotor;  // blades, chord, speed, direction, radius
  Eigen::Vector3d hub_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_body = -Eigen::Vector3d::UnitZ();  // unit, up through the disc (rotor.direction: which way about it)
};

// The outline's triangles in the body frame (x forward, y right, z down), m.
struct AircraftMesh {
  std::vector<Eigen::Vector3f> positions, normals;  // solid parts, triangles
  std::vector<Eigen::Vector3f> disc_positions;      // rotor discs, triangles
  std::vector<RotorDisc> discs;                     // which rotor each run of disc_positions is
  std::vector<Eigen::Vector3f> cockpit_positions, cockpit_normals;  // the cockpit's frame, triangles
};
AircraftMesh build_aircraft_mesh(const physics::AircraftSpec& aircraft, const Airframe& airframe);

class AircraftPass {
 public:
  // `model` (may be null) replaces the built outline: a mesh read with
  // assimp whose axes, once loaded z up, are x forward, y left, z up, with
  // its origin at the wheels' contact point (the body origin). Its colours
  // are its own; the rotor discs are still drawn.
  AircraftPass(const Gl& gl, const std::filesystem::path& shader_dir, const physics::AircraftSpec& aircraft,
               const Airframe& airframe, const TriangleMesh* model = nullptr);
  ~AircraftPass();
  AircraftPass(const AircraftPass&) = delete;
  AircraftPass& operator=(const AircraftPass&) = delete;
  // Draws the airframe into the scene target (colour, ray distance, depth).
  // `shadow`: the clouds' shadow on the sunlit airframe (none when null);
  // `aircraft_shadow`: this frame's airframes' and blades' shadow map, for
  // the airframe's shadow on itself (and another's, and the blades').
  void draw(const Camera& camera, const RenderSettings& settings, const physics::AircraftState& pose,
            const SunShadowTexture* shadow = nullptr, const AircraftShadowMap* aircraft_shadow = nullptr) const;
  // Draws the cockpit's frame (Airframe::cockpit) into the scene target
  // like the airframe: for the aircraft's own cockpit view, whose eye is
  // inside the airframe (which that view does not draw). Its ray distance
  // (under a metre) keeps the dust behind it. Nothing when it has none.
  void draw_cockpit(const Camera& camera, const RenderSettings& settings, const physics::AircraftState& pose,
                    const SunShadowTexture* shadow = nullptr) const;
  // Draws the rotor discs into the bound disc layer (premultiplied RGBA,
  // ray distance), depth-tested against the scene, writing no depth: the
  // blades as a shutter open from `time_s` for settings.shutter_s saw them.
  void draw_discs(const Camera& camera, const RenderSettings& settings, const physics::AircraftState& pose,
                  double time_s, const SunShadowTexture* shadow = nullptr) const;
  // Where the discs can be on the screen: the pixels they can cover, {x0,
  // y0, x1, y1} from the bottom-left (GL's rows), clamped to the screen,
  // empty (x1 <= x0) when none is in front of the eye; and the farthest
  // distance from the eye of any of their points.
  struct DiscExtent {
    std::array<int, 4> rect{0, 0, 0, 0};
    double farthest_m = 0;
  };
  DiscExtent disc_extent(const Camera& camera, const physics::AircraftState& pose) const;
  // The airframe's depth into the bound shadow map, with the map's program.
  void draw_depth(const ShaderProgram& depth_program, const Eigen::Matrix4f& light_view_projection,
                  const physics::AircraftState& pose) const;
  // The rotor discs into the bound shadow map, with its disc program
  // (AircraftShadowMap::begin_discs): the same blades draw_discs draws.
  void draw_disc_shadows(const ShaderProgram& disc_program, const Eigen::Matrix4f& light_view_projection,
                         const physics::AircraftState& pose, double time_s, double shutter_s) const;
  // A sphere about the body origin that holds the airframe and the discs, m.
  double bounding_radius() const { return bounding_radius_; }

 private:
  const Gl& gl_;
  ShaderProgram program_;
  GLuint vao_[3] = {0, 0, 0};
  GLuint buffers_[3] = {0, 0, 0};
  GLsizei solid_count_ = 0, cockpit_count_ = 0;
  std::vector<Eigen::Vector3f> disc_positions_;  // body frame, for disc_extent
  std::vector<RotorDisc> discs_;
  double bounding_radius_ = 0;
  // Draws part `part` (0 the airframe, 2 the cockpit frame) opaque, depth
  // tested and written, with the uniforms already set.
  void draw_opaque(int part, GLsizei count) const;
  // Model matrix and the shared uniforms of both parts.
  void set_uniforms(const Camera& camera, const RenderSettings& s, const physics::AircraftState& pose,
                    const SunShadowTexture* shadow, const AircraftShadowMap* aircraft_shadow = nullptr) const;
  // Sets each disc's blades on `program` (rotor_blur.glsl) and draws it.
  void draw_each_disc(const ShaderProgram& program, const physics::AircraftState& pose, double time_s,
                      double shutter_s) const;
};

}  // namespace brownout::render
