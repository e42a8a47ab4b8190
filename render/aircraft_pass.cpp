#include "render/aircraft_pass.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/camera_uniforms.h"
#include "render/rotor_blur.h"
#include "render/surface_lighting.h"

namespace brownout::render {
namespace {

constexpr double kPi = std::numbers::pi;

struct Builder {
  AircraftMesh& mesh;
  void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                const Eigen::Vector3d& na, const Eigen::Vector3d& nb, const Eigen::Vector3d& nc) {
    for (const auto& [p, n] : {std::pair{a, na}, std::pair{b, nb}, std::pair{c, nc}}) {
      mesh.positions.push_back(p.cast<float>());
      mesh.normals.push_back(n.normalized().cast<float>());
    }
  }
  void flat(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d n = (b - a).cross(c - a);
    triangle(a, b, c, n, n, n);
  }
  // Ellipsoid with semi-axes `r` at `centre`.
  void ellipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& r, int slices, int stacks) {
    auto point = [&](int i, int j, Eigen::Vector3d* n) {
      const double th = kPi * j / stacks, ph = 2 * kPi * i / slices;
      const Eigen::Vector3d u(std::cos(th), std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph));
      *n = u.cwiseQuotient(r);  // the normal of an ellipsoid: the gradient of sum (x/r)^2
      return Eigen::Vector3d(centre + u.cwiseProduct(r));
    };
    for (int j = 0; j < stacks; ++j)
      for (int i = 0; i < slices; ++i) {
        Eigen::Vector3d n[4];
        const Eigen::Vector3d p0 = point(i, j, &n[0]), p1 = point(i + 1, j, &n[1]);
        const Eigen::Vector3d p2 = point(i + 1, j + 1, &n[2]), p3 = point(i, j + 1, &n[3]);
        triangle(p0, p1, p2, n[0], n[1], n[2]);
        triangle(p0, p2, p3, n[0], n[2], n[3]);
      }
  }
  // A hull about `centre` with semi-axes `r`: at s = -1..1 along x the
  // section |y/a|^p + |z/b|^p = 1 (p = squareness) scaled by the outline
  // (1 - |s|^q)^(1/q) (q = bluntness). Vertex normals from the grid's
  // central differences (the surface is smooth: no creases to keep).
  void hull(const Eigen::Vector3d& centre, const Eigen::Vector3d& r, double p, double q, int slices, int stations) {
    auto superellipse = [](double angle, double exponent) {
      const double c = std::cos(angle), s = std::sin(angle);
      return Eigen::Vector2d(std::copysign(std::pow(std::abs(c), 2.0 / exponent), c),
                             std::copysign(std::pow(std::abs(s), 2.0 / exponent), s));
    };
    auto point = [&](int i, int j) {
      // Stations bunched toward the ends, where the outline turns.
      const double s = -std::cos(kPi * j / stations);
      const double scale = std::pow(std::max(0.0, 1.0 - std::pow(std::abs(s), q)), 1.0 / q);
      const Eigen::Vector2d e = superellipse(2 * kPi * i / slices, p);
      return Eigen::Vector3d(centre + Eigen::Vector3d(s * r.x(), scale * e.x() * r.y(), scale * e.y() * r.z()));
    };
    auto normal = [&](int i, int j) {
      if (j == 0 || j == stations) return Eigen::Vector3d(j == 0 ? -1.0 : 1.0, 0, 0);  // the tips
      return Eigen::Vector3d((point(i + 1, j) - point(i - 1, j)).cross(point(i, j + 1) - point(i, j - 1)));
    };
    for (int j = 0; j < stations; ++j)
      for (int i = 0; i < slices; ++i) {
        const Eigen::Vector3d p0 = point(i, j), p1 = point(i + 1, j), p2 = point(i + 1, j + 1), p3 = point(i, j + 1);
        const Eigen::Vector3d n0 = normal(i, j), n1 = normal(i + 1, j), n2 = normal(i + 1, j + 1),
                              n3 = normal(i, j + 1);
        triangle(p0, p1, p2, n0, n1, n2);  // counter-clockwise seen from outside
        triangle(p0, p2, p3, n0, n2, n3);
      }
  }
  // A tube along `axis` (unit) from `a` (radius ra) to `b` (radius rb).
  void tube(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ra, double rb, int sides) {
    const Eigen::Vector3d axis = (b - a).normalized();
    const Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
    for (int i = 0; i < sides; ++i) {
      const double p0 = 2 * kPi * i / sides, p1 = 2 * kPi * (i + 1) / sides;
      const Eigen::Vector3d d0 = e1 * std::cos(p0) + e2 * std::sin(p0);
      const Eigen::Vector3d d1 = e1 * std::cos(p1) + e2 * std::sin(p1);
      triangle(a + ra * d0, b + rb * d0, b + rb * d1, d0, d0, d1);
      triangle(a + ra * d0, b + rb * d1, a + ra * d1, d0, d1, d1);
    }
  }
};

// A rotor's disc about `centre` with unit normal `n` (its axis), as triangles.
void disc(AircraftMesh* mesh, const physics::RotorSpec& rotor, const Eigen::Vector3d& centre, const Eigen::Vector3d& n) {
  std::vector<Eigen::Vector3f>* out = &mesh->disc_positions;
  mesh->discs.push_back({int(out->size()), 0, rotor, centre, n});
  const double r = rotor.radius;
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  // The disc's polygon holds a circle 5% wider than the rotor: the shaders
  // cut the disc at the blades' tips themselves, each rim pixel covered in
  // proportion (rotor_blur.glsl, disc_rim), and what lies past the fade
  // is discarded.
  constexpr int kSegments = 48;
  const double out_radius = 1.05 * r / std::cos(kPi / kSegments);
  for (int i = 0; i < kSegments; ++i) {
    const double a0 = 2 * kPi * i / kSegments, a1 = 2 * kPi * (i + 1) / kSegments;
    out->push_back(centre.cast<float>());
    out->push_back((centre + out_radius * (e1 * std::cos(a0) + e2 * std::sin(a0))).cast<float>());
    out->push_back((centre + out_radius * (e1 * std::cos(a1) + e2 * std::sin(a1))).cast<float>());
  }
  mesh->discs.back().count = int(out->size()) - mesh->discs.back().first;
}

GLuint upload(const Gl& gl, GLuint vao, GLuint buffer, const std::vector<float>& data, int attributes) {
  gl.BindVertexArray(vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
  gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  for (int a = 0; a < attributes; ++a) {
    gl.EnableVertexAttribArray(GLuint(a));
    gl.VertexAttribPointer(GLuint(a), 3, GL_FLOAT, GL_FALSE, GLsizei(attributes * 3 * sizeof(float)),
                           reinterpret_cast<const void*>(size_t(a) * 3 * sizeof(float)));
  }
  gl.BindVertexArray(0);
  return vao;
}

// Body frame to world for the pose.
Eigen::Matrix4f model_matrix(const physics::AircraftState& pose) {
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  model.topLeftCorner<3, 3>() = pose.world_from_body().cast<float>();
  model.topRightCorner<3, 1>() = pose.position.cast<float>();
  return model;
}

}  // namespace

AircraftMesh build_aircraft_mesh(const physics::AircraftSpec& aircraft, const Airframe& f) {
  AircraftMesh mesh;
  Builder b{mesh};
  // Body z is down: the cabin's centre is above the wheels.
  const Eigen::Vector3d cabin(f.cabin_x, 0, -(f.cabin_floor + 0.5 * f.cabin_height));
  const Eigen::Vector3d half(0.5 * f.cabin_length, 0.5 * f.cabin_width, 0.5 * f.cabin_height);
  if (f.cabin_squareness == 2.0 && f.cabin_bluntness == 2.0)
    b.ellipsoid(cabin, half, 32, 16);
  else
    b.hull(cabin, half, f.cabin_squareness, f.cabin_bluntness, 32, 32);
  if (f.tail_length > 0) {
    // The boom leaves the cabin's upper rear and tapers to the fin.
    const Eigen::Vector3d root = cabin + Eigen::Vector3d(-0.35 * f.cabin_length, 0, -0.2 * f.cabin_height);
    const Eigen::Vector3d tip = cabin + Eigen::Vector3d(-half.x() - f.tail_length, 0, -0.3 * f.cabin_height);
    b.tube(root, tip, 0.28 * f.cabin_height, 0.08 * f.cabin_height, 10);
    // Fin: a swept plate at the tip, both faces.
    const double fin = 0.7 * f.cabin_height;
    const Eigen::Vector3d top = tip + Eigen::Vector3d(-0.4 * fin, 0, -fin);
    const Eigen::Vector3d front = tip + Eigen::Vector3d(0.6 * fin, 0, 0);
    b.flat(tip, front, top);
    // Tail rotor of a single-rotor helicopter: on the fin's side, about a
    // fifth of the main rotor (UH-60: 5.5 ft against 26.8 ft).
    if (aircraft.rotors.size() == 1)
      disc(&mesh, tail_rotor(aircraft.rotors[0]), top + Eigen::Vector3d(0.2 * fin, -0.3, 0.3 * fin),
           Eigen::Vector3d::UnitY());
  }
  for (const physics::RotorSpec& r : aircraft.rotors) {
    // Mast from the cabin roof to the hub, then the disc, normal along the
    // shaft (tilted forward by its tilt).
    const Eigen::Vector3d roof(r.hub_body.x(), 0, -(f.cabin_floor + f.cabin_height) + 0.3);
    const double clear = roof.z() - r.hub_body.z();  // hub above the roof, m
    if (f.pylons && clear > 0.8) {
      // A fairing from the roof to just under the hub: a rounded box a
      // fifth of the cabin long and not half as wide (the CH-47's aft
      // pylon, estimated: unverified).
      const Eigen::Vector3d foot = roof + Eigen::Vector3d(0, 0, 0.3), head = r.hub_body + Eigen::Vector3d(0, 0, 0.35);
      const Eigen::Vector3d middle = 0.5 * (foot + head);
      const double height = foot.z() - head.z();
      b.hull(middle, Eigen::Vector3d(0.1 * f.cabin_length, 0.22 * f.cabin_width, 0.5 * height), 4.0, 8.0, 16, 16);
      b.tube(head, r.hub_body, 0.25, 0.2, 8);
    } else if (r.hub_body.z() < roof.z()) {
      b.tube(roof, r.hub_body, 0.18, 0.15, 8);
    }
    disc(&mesh, r, r.hub_body, physics::shaft_axis_body(r));  // about the axis the wake has
  }
  // The cockpit's frame: a box per bar about the eye, one face towards it.
  AircraftMesh cockpit;
  Builder c{cockpit};
  for (const CockpitBar& eye_bar : f.cockpit) {
    // The line of sight from the eye, and the bar from the body origin.
    const Eigen::Vector3d axis = eye_bar.to - eye_bar.from, middle = 0.5 * (eye_bar.from + eye_bar.to);
    const CockpitBar bar{aircraft.pilot_eye_body + eye_bar.from, aircraft.pilot_eye_body + eye_bar.to, eye_bar.width};
    Eigen::Vector3d across = axis.cross(middle);  // perpendicular to the bar and the line of sight
    if (across.squaredNorm() < 1e-12 * axis.squaredNorm() * middle.squaredNorm())
      across = axis.unitOrthogonal();
    across = 0.5 * bar.width * across.normalized();
    const Eigen::Vector3d deep = 0.5 * bar.width * axis.cross(across).normalized();
    // Corners of the section, going round; each face a quad of two triangles.
    const Eigen::Vector3d section[4] = {across + deep, -across + deep, -across - deep, across - deep};
    auto quad = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& cc,
                    const Eigen::Vector3d& d, const Eigen::Vector3d& outward) {
      c.triangle(a, b, cc, outward, outward, outward);
      c.triangle(a, cc, d, outward, outward, outward);
    };
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d& s0 = section[k];
      const Eigen::Vector3d& s1 = section[(k + 1) % 4];
      quad(bar.from + s0, bar.to + s0, bar.to + s1, bar.from + s1, s0 + s1);
    }
    quad(bar.from + section[0], bar.from + section[1], bar.from + section[2], bar.from + section[3], -axis);
    quad(bar.to + section[0], bar.to + section[1], bar.to + section[2], bar.to + section[3], axis);
  }
  mesh.cockpit_positions = std::move(cockpit.positions);
  mesh.cockpit_normals = std::move(cockpit.normals);
  return mesh;
}

AircraftPass::AircraftPass(const Gl& gl, const std::filesystem::path& shader_dir,
                           const physics::AircraftSpec& aircraft, const Airframe& airframe,
                           const TriangleMesh* model)
    : gl_(gl), program_(gl, shader_dir, "aircraft.vert", "aircraft.frag") {
  const AircraftMesh mesh = build_aircraft_mesh(aircraft, airframe);
  // Interleaved position, normal, colour (9 floats a vertex).
  std::vector<float> solid, discs;
  auto vertex = [](std::vector<float>* out, const Eigen::Vector3f& p, const Eigen::Vector3f& n,
                   const Eigen::Vector3f& c) {
    for (const Eigen::Vector3f* v : {&p, &n, &c}) out->insert(out->end(), v->data(), v->data() + 3);
  };
  if (model) {
    // Model axes (x forward, y left, z up) to the body's (x forward, y right, z down).
    const Eigen::Vector3f flip(1, -1, -1);
    for (std::uint32_t i : model->indices)
      vertex(&solid, model->positions[i].cwiseProduct(flip), model->normals[i].cwiseProduct(flip), model->colors[i]);
    solid_count_ = GLsizei(model->indices.size());
  } else {
    for (size_t i = 0; i < mesh.positions.size(); ++i)
      vertex(&solid, mesh.positions[i], mesh.normals[i], airframe.color);
    solid_count_ = GLsizei(mesh.positions.size());
  }
  // The blades: dark paint (their opacity is the shutter's, rotor_blur.h).
  for (const RotorDisc& d : mesh.discs)
    for (int v = d.first; v < d.first + d.count; ++v)
      vertex(&discs, mesh.disc_positions[size_t(v)], d.axis_body.cast<float>(), Eigen::Vector3f(0.03f, 0.03f, 0.03f));
  disc_positions_ = mesh.disc_positions;
  discs_ = mesh.discs;
  // The discs reach the blades' tips (the polygon's margin past them is
  // discarded).
  for (const RotorDisc& d : mesh.discs)
    for (int v = d.first; v < d.first + d.count; ++v) {
      const Eigen::Vector3d q = mesh.disc_positions[size_t(v)].cast<double>() - d.hub_body;
      const Eigen::Vector3d tip = q.norm() > 0.0 ? Eigen::Vector3d(d.hub_body + q * (d.rotor.radius / q.norm())) : d.hub_body;
      bounding_radius_ = std::max(bounding_radius_, tip.norm());
    }
  for (size_t i = 0; i + 2 < solid.size(); i += 9)
    bounding_radius_ = std::max(bounding_radius_, double(Eigen::Vector3f(solid[i], solid[i + 1], solid[i + 2]).norm()));
  std::vector<float> cockpit;
  for (size_t i = 0; i < mesh.cockpit_positions.size(); ++i)
    vertex(&cockpit, mesh.cockpit_positions[i], mesh.cockpit_normals[i], airframe.cockpit_color);
  cockpit_count_ = GLsizei(mesh.cockpit_positions.size());
  gl_.GenVertexArrays(3, vao_);
  gl_.GenBuffers(3, buffers_);
  upload(gl_, vao_[0], buffers_[0], solid, 3);
  upload(gl_, vao_[1], buffers_[1], discs, 3);
  upload(gl_, vao_[2], buffers_[2], cockpit, 3);
  check_gl(gl_, "aircraft upload");
}

AircraftPass::~AircraftPass() {
  gl_.DeleteBuffers(3, buffers_);
  gl_.DeleteVertexArrays(3, vao_);
}

void AircraftPass::set_uniforms(const Camera& camera, const RenderSettings& s, const physics::AircraftState& pose,
                                const SunShadowTexture* shadow, const AircraftShadowMap* aircraft_shadow) const {
  const Eigen::Matrix4f model = model_matrix(pose);
  program_.use();
  set_camera_uniforms(program_, camera);
  program_.set("u_model", model);
  set_surface_lighting_uniforms(program_, s);
  program_.set("u_sun_depth", SunShadowTexture::kUnit);  // its own unit, shadow or not
  program_.set("u_terrain_horizon", SunShadowTexture::kTerrainUnit);
  program_.set("u_no_distance", 0);
  program_.set("u_blades", 0);
  program_.set("u_hub_body", Eigen::Vector3f(0, 0, 0));
  if (shadow) {
    shadow->use(program_);
  } else {
    program_.set("u_shadowed", 0);
    program_.set("u_terrain_shadowed", 0);
  }
  AircraftShadowMap::use_or_none(s.lit ? aircraft_shadow : nullptr, program_);
}

void AircraftPass::draw_opaque(int part, GLsizei count) const {
  // Solid parts: colour and ray distance, depth written.
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  gl_.BindVertexArray(vao_[part]);
  gl_.DrawArrays(GL_TRIANGLES, 0, count);
  gl_.BindVertexArray(0);
  gl_.Disable(GL_DEPTH_TEST);
}

void AircraftPass::draw(const Camera& camera, const RenderSettings& s, const physics::AircraftState& pose,
                        const SunShadowTexture* shadow, const AircraftShadowMap* aircraft_shadow) const {
  set_uniforms(camera, s, pose, shadow, aircraft_shadow);
  draw_opaque(0, solid_count_);
}

void AircraftPass::draw_cockpit(const Camera& camera, const RenderSettings& s, const physics::AircraftState& pose,
                                const SunShadowTexture* shadow) const {
  if (cockpit_count_ == 0) return;
  set_uniforms(camera, s, pose, shadow);
  // Nothing lies between the frame and the eye: for the dust it is no
  // surface. Given its distance (a metre), a coarse cell holding a post and
  // the ground beyond would span both and serve an object between them
  // (a rock 60 m out) with the dust linear between the two: measured up to
  // 67 levels off the exact pass beside the posts.
  program_.set("u_no_distance", 1);
  draw_opaque(2, cockpit_count_);
}

void AircraftPass::draw_discs(const Camera& camera, const RenderSettings& s, const physics::AircraftState& pose,
                              double time_s, const SunShadowTexture* shadow) const {
  set_uniforms(camera, s, pose, shadow);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  // Premultiplied "over" into the layer's colour; the distance is the
  // nearest disc's where two overlap only when drawn last (rare: the
  // tandem discs seen from the side). Where no blade passed, nothing.
  gl_.DepthMask(GL_FALSE);
  gl_.Enablei(GL_BLEND, 0);
  gl_.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  draw_each_disc(program_, pose, time_s, s.shutter_s);
  program_.set("u_blades", 0);
  gl_.Disablei(GL_BLEND, 0);
  gl_.DepthMask(GL_TRUE);
  gl_.BindVertexArray(0);
  gl_.Disable(GL_DEPTH_TEST);
}

void AircraftPass::draw_each_disc(const ShaderProgram& program, const physics::AircraftState& pose, double time_s,
                                  double shutter_s) const {
  gl_.BindVertexArray(vao_[1]);
  const Eigen::Matrix3d world = pose.world_from_body();
  const Eigen::Vector3d forward = world.col(0);
  for (const RotorDisc& d : discs_) {
    // The azimuth origin: the body's forward axis on the disc, as the wake
    // has it (free_wake.cpp, tip); a quarter turn on, counter-clockwise
    // about the axis, or clockwise for a rotor turning that way.
    const Eigen::Vector3d axis = world * d.axis_body;
    Eigen::Vector3d x = forward - forward.dot(axis) * axis;
    x = x.squaredNorm() > 1e-12 ? x.normalized() : Eigen::Vector3d(axis.unitOrthogonal());
    const Eigen::Vector3d y = d.rotor.direction * axis.cross(x);
    const BladeSweep sweep = blade_sweep(d.rotor, time_s, shutter_s);
    program.set("u_blades", sweep.blades);
    program.set("u_hub_body", Eigen::Vector3f(d.hub_body.cast<float>()));
    program.set("u_azimuth_x", Eigen::Vector3f(x.cast<float>()));
    program.set("u_azimuth_y", Eigen::Vector3f(y.cast<float>()));
    program.set("u_half_chord", float(0.5 * sweep.chord_m));
    program.set("u_rotor_radius", float(d.rotor.radius));
    program.set("u_blade_phase", float(sweep.phase_rad));
    program.set("u_blade_swept", float(sweep.swept_rad));
    gl_.DrawArrays(GL_TRIANGLES, d.first, d.count);
  }
}

void AircraftPass::draw_disc_shadows(const ShaderProgram& disc_program, const Eigen::Matrix4f& light_view_projection,
                                     const physics::AircraftState& pose, double time_s, double shutter_s) const {
  disc_program.use();
  disc_program.set("u_model", model_matrix(pose));
  disc_program.set("u_view_projection", light_view_projection);
  draw_each_disc(disc_program, pose, time_s, shutter_s);
  gl_.BindVertexArray(0);
}

void AircraftPass::draw_depth(const ShaderProgram& depth_program, const Eigen::Matrix4f& light_view_projection,
                              const physics::AircraftState& pose) const {
  depth_program.use();
  depth_program.set("u_model", model_matrix(pose));
  depth_program.set("u_view_projection", light_view_projection);
  gl_.BindVertexArray(vao_[0]);
  gl_.DrawArrays(GL_TRIANGLES, 0, solid_count_);
  gl_.BindVertexArray(0);
}

AircraftPass::DiscExtent AircraftPass::disc_extent(const Camera& camera, const physics::AircraftState& pose) const {
  DiscExtent out;
  const Eigen::Matrix4f vp = camera.view_projection();
  const Eigen::Matrix3d r = pose.world_from_body();
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  bool behind = false, any = false;
  for (const Eigen::Vector3f& p : disc_positions_) {
    const Eigen::Vector3d world = pose.position + r * p.cast<double>();
    out.farthest_m = std::max(out.farthest_m, (world - camera.position).norm());
    const Eigen::Vector4f clip = vp * world.cast<float>().homogeneous();
    // A vertex behind the near plane: its projection says nothing; the
    // disc may then cover any part of the screen.
    if (clip.w() < float(camera.near_m)) {
      behind = true;
      continue;
    }
    any = true;
    const float px = (clip.x() / clip.w() + 1.0f) * 0.5f * float(camera.width);
    const float py = (clip.y() / clip.w() + 1.0f) * 0.5f * float(camera.height);
    x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
  }
  if (behind && any) {
    out.rect = {0, 0, camera.width, camera.height};
  } else if (any) {
    auto clamp = [](float v, int hi) { return int(std::clamp(v, 0.0f, float(hi))); };
    // A pixel of margin for rasterisation at the edges.
    out.rect = {clamp(std::floor(x0) - 1, camera.width), clamp(std::floor(y0) - 1, camera.height),
                clamp(std::ceil(x1) + 1, camera.width), clamp(std::ceil(y1) + 1, camera.height)};
  }
  return out;
}

}  // namespace brownout::render
