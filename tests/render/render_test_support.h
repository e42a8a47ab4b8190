#pragma once
// Helpers for render tests: one OSMesa context per test binary, a flat
// ground mesh, and reading transmittance back from unlit pixels.

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "physics/cluster.h"
#include "physics/obscuration.h"
#include "render/camera.h"
#include "render/cluster_lighting.h"
#include "render/frame_renderer.h"
#include "render/image.h"
#include "render/gl_context.h"
#include "render/triangle_mesh.h"

namespace brownout::testing {

// A cluster of 10 um particles whose optical depth through its centre is
// tau0 (eq. 5: tau0 = Q a^2 N / (2 sigma^2)).
inline physics::Cluster cluster_with_depth(Eigen::Vector3d position, double sigma, double tau0,
                                           Eigen::Vector3f color) {
  physics::Cluster c;
  c.position = position;
  c.origin = position;  // released where it is: its detail lumps lie fixed in the world
  c.sigma = sigma;
  c.diameter = 10e-6;
  const double a = 0.5 * c.diameter;
  c.count = tau0 * 2.0 * sigma * sigma / (physics::kExtinctionEfficiency * a * a);
  c.color = color;
  return c;
}

inline const char* shader_dir() { return BROWNOUT_TEST_SOURCE_DIR "/shaders"; }

// The context lives for the whole binary: creating one per test costs time.
inline render::GlContext& shared_context() {
  static std::unique_ptr<render::GlContext> context =
      render::create_gl_context(render::GlBackend::kOsmesa);
  return *context;
}

// A square of side 2 * half at height z, colour `color`, two triangles.
inline render::TriangleMesh flat_ground(double half, double z, Eigen::Vector3f color) {
  render::TriangleMesh m;
  const float h = float(half), fz = float(z);
  m.positions = {{-h, -h, fz}, {h, -h, fz}, {h, h, fz}, {-h, h, fz}};
  m.normals.assign(4, Eigen::Vector3f::UnitZ());
  m.colors.assign(4, color);
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// A camera at `eye` looking at `target`, width x height pixels,
// `fov_deg` degrees from the top of the frame to the bottom.
inline render::Camera framed_camera(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, int width, int height,
                                    double fov_deg) {
  render::Camera camera = render::look_at(eye, target);
  camera.width = width;
  camera.height = height;
  camera.vertical_fov_rad = fov_deg * M_PI / 180.0;
  return camera;
}

// The pixel (column, row from the top, as Image stores them) whose centre
// region holds the world point's projection.
inline Eigen::Vector2i pixel_of(const render::Camera& camera, const Eigen::Vector3d& world) {
  const Eigen::Vector4f clip = camera.view_projection() * world.cast<float>().homogeneous();
  return {int((clip.x() / clip.w() + 1.0f) * 0.5f * float(camera.width)),
          int((1.0f - clip.y() / clip.w()) * 0.5f * float(camera.height))};
}

// An 8-bit sRGB level (lit frames) as linear light, 0..1.
inline double srgb_to_linear(double level) {
  const double v = level / 255.0;
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// Mean linear brightness (lit, sRGB-encoded frames) of the 5 pixels of the
// row around a world point: on grazing ground a pixel is much longer along
// the view than across it, so a row keeps a shadow's profile unblurred.
inline double row_brightness(const render::Image& im, const render::Camera& camera, const Eigen::Vector3d& world) {
  const Eigen::Vector2i p = pixel_of(camera, world);
  double sum = 0;
  for (int x = p.x() - 2; x <= p.x() + 2; ++x)
    for (int c = 0; c < 3; ++c) sum += srgb_to_linear(im.rgba[(size_t(p.y()) * size_t(im.width) + size_t(x)) * 4 + size_t(c)]);
  return sum / 15.0;
}

// Unlit settings: black background, so a white cluster's pixel is 255 (1 - T).
// The exact dust pass: these are the checks against the closed form.
inline render::RenderSettings unlit_settings(float epsilon = 1e-3f) {
  render::RenderSettings s;
  s.exact_dust = true;
  s.lit = false;
  s.background = Eigen::Vector3f::Zero();
  s.epsilon = epsilon;
  return s;
}

// An airframe out of the way: one small triangle at the body origin
// (aircraft.model), so that only the rotor discs are seen and cast shadows.
inline render::TriangleMesh speck_mesh(const Eigen::Vector3f& color) {
  render::TriangleMesh speck;
  speck.positions = {{0, 0, 0}, {0.01f, 0, 0}, {0, 0.01f, 0}};
  speck.normals.assign(3, Eigen::Vector3f::UnitZ());
  speck.colors.assign(3, color);
  speck.indices = {0, 1, 2};
  return speck;
}

// A lit dust pixel's own light, linear red: the frame's at the world
// point's pixel less the same pixel of `sky`, the frame without the dust
// (L (1 - T) over a black sky).
inline double dust_light(const render::Image& im, const render::Image& sky, const render::Camera& camera,
                         const Eigen::Vector3d& world) {
  const Eigen::Vector2i px = pixel_of(camera, world);
  const size_t i = (size_t(px.y()) * size_t(im.width) + size_t(px.x())) * 4;
  return srgb_to_linear(im.rgba[i]) - srgb_to_linear(sky.rgba[i]);
}

// What cluster k's red radiance keeps without its single-scattered sun, as
// a fraction (dust.vert's terms: the sky's light, the ground's light and
// the sun's scattering orders, from the cluster's light through the
// others).
inline double without_single_scattered_sun(const std::vector<physics::Cluster>& clusters, size_t k,
                                           const render::Camera& camera, const render::RenderSettings& s) {
  const Eigen::Vector3d sun = s.sun_direction.cast<double>().normalized();
  // The ground at z = 0, as the renderer takes it from the tests' flat
  // meshes (their lowest point).
  render::LightingGrid grid{s.lighting_cells, s.epsilon};
  grid.ground_height = [](double, double) { return 0.0; };
  const std::vector<render::ClusterLight> light = render::light_clusters(clusters, sun, camera.position, grid);
  const double cos_theta = (clusters[k].position - camera.position).normalized().dot(sun);
  double g = s.phase_g, total_sun = 0, direct = 0;
  for (int i = 0; i < 4; ++i) {
    const double p = (1 - g * g) / std::pow(1 + g * g - 2 * g * cos_theta, 1.5);
    total_sun += p * light[k].sun[size_t(i)];
    if (i == 0) direct = p * light[k].sun[0];
    g *= render::kOctaveEccentricity;
  }
  const double bulk = std::clamp(double(clusters[k].color.x()), 0.0, 1.0);
  const double ground = bulk *
                        (s.ambient.x() + s.sun_color.x() * std::max(double(s.sun_direction.z()), 0.0) *
                                             light[k].ground_sun) *
                        light[k].ground;
  return 1.0 - s.sun_color.x() * direct /
                   (s.ambient.x() * light[k].sky + ground + s.sun_color.x() * total_sun);
}

// Over the 16 x 16 blocks from row `first_row` down: the mean grey level
// and the median of the blocks' grey-level standard deviations (the
// measure of structure #11 asks for).
struct BlockStats {
  double mean = 0, median_deviation = 0;
};
inline BlockStats block_stats(const render::Image& im, int first_row = 0) {
  std::vector<double> deviations;
  double sum = 0;
  long n = 0;
  for (int by = first_row; by + 16 <= im.height; by += 16)
    for (int bx = 0; bx + 16 <= im.width; bx += 16) {
      double s = 0, s2 = 0;
      for (int y = by; y < by + 16; ++y)
        for (int x = bx; x < bx + 16; ++x) {
          const std::uint8_t* p = im.pixel(x, y);
          const double grey = (double(p[0]) + p[1] + p[2]) / 3.0;
          s += grey;
          s2 += grey * grey;
        }
      sum += s;
      n += 256;
      const double m = s / 256.0;
      deviations.push_back(std::sqrt(std::max(0.0, s2 / 256.0 - m * m)));
    }
  std::nth_element(deviations.begin(), deviations.begin() + long(deviations.size() / 2), deviations.end());
  return {sum / double(n), deviations[deviations.size() / 2]};
}

}  // namespace brownout::testing
