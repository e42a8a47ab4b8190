// The camera's frame test: what the overlay uses to decide whether the
// landing point is in view.
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera.h"

namespace brownout::render {
namespace {

TEST(Camera, SeesWhatIsInsideTheFrameOnly) {
  // Looking north, level, 60 deg vertical field of view, 2:1 frame: the
  // frame spans +-30 deg up and down and +-49.1 deg left and right.
  Camera c = look_at({0, 0, 10}, {0, 100, 10});
  c.vertical_fov_rad = 60.0 * M_PI / 180.0;
  c.width = 200;
  c.height = 100;
  auto at = [&](double azimuth_deg, double elevation_deg) {
    const double a = azimuth_deg * M_PI / 180.0, e = elevation_deg * M_PI / 180.0;
    // Offsets on a plane 50 m ahead, so the angles are the frame's own.
    return Eigen::Vector3d(50.0 * std::tan(a), 50.0, 10.0 + 50.0 * std::tan(e));
  };
  EXPECT_TRUE(c.sees(at(0, 0)));
  EXPECT_TRUE(c.sees(at(0, -29)));
  EXPECT_FALSE(c.sees(at(0, -31)));
  EXPECT_TRUE(c.sees(at(48, 0)));
  EXPECT_FALSE(c.sees(at(50, 0)));
  // Straight below the eye (the landing point under a hovering cockpit)
  // and behind it.
  EXPECT_FALSE(c.sees({0, 0, 0}));
  EXPECT_FALSE(c.sees({0, -50, 10}));
}

}  // namespace
}  // namespace brownout::render
