// One unlit frame of one cluster through the installed C++ renderer: the
// pixel through the cluster's centre must show its exact transmittance.
//
// usage: cxx_host SHADER_DIR
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "physics/obscuration.h"
#include "render/frame_renderer.h"
#include "render/gl_context.h"

int main(int argc, char** argv) {
  using namespace brownout;
  if (argc != 2) {
    std::fprintf(stderr, "usage: cxx_host SHADER_DIR\n");
    return 2;
  }
  // A cluster 20 m ahead with optical depth 1 through its centre (eq. 5:
  // tau0 = Q a^2 N / (2 sigma^2)), white.
  physics::Cluster cluster;
  cluster.position = {0, 20, 0};
  cluster.sigma = 2;
  const double a = 0.5 * cluster.diameter;
  cluster.count = 1.0 * 2 * cluster.sigma * cluster.sigma / (physics::kExtinctionEfficiency * a * a);
  cluster.color = {1, 1, 1};
  const double tau0 = physics::central_optical_depth(cluster);

  // Unlit: pixel = background T + colour (1 - T), linear, background black.
  const int side = 33;  // odd: the middle pixel's ray goes through the centre
  auto context = render::create_gl_context(render::GlBackend::kOsmesa);
  render::FrameRenderer frames(*context, argv[1], side, side, nullptr);
  render::Camera camera = render::look_at({0, 0, 0}, cluster.position);
  camera.width = camera.height = side;
  render::RenderSettings unlit;
  unlit.lit = false;
  unlit.exact_dust = true;  // the reference pass: every pixel shaded at full resolution
  const std::vector<physics::Cluster> clusters{cluster};
  const render::Image image = frames.render(camera, unlit, clusters);
  const int red = image.pixel(side / 2, side / 2)[0];
  const double expected = 255 * (1 - std::exp(-tau0));
  std::printf("tau0 %.4f: centre pixel %d, expected %.1f\n", tau0, red, expected);
  // One 8-bit level of rounding.
  return std::abs(red - expected) <= 1.0 ? 0 : 1;
}
