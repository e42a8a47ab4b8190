#pragma once
#include <vector>

#include <Eigen/Dense>

namespace brownout::render {

// One bar of the cockpit's frame as the pilot sees it (a canopy post, a
// windshield bow, the glare shield's edge): straight, square in section,
// from `from` to `to` in the body frame (x forward, y right, z down), in
// metres from the pilot's eye. One face looks at the eye.
struct CockpitBar {
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
  double width = 0.08;  // m
};

// The airframe's outline: a cabin and a tail boom, sized from public
// figures. The cabin is an ellipsoid by default; `cabin_squareness` and
// `cabin_bluntness` make it a box-like hull (a tandem's long fuselage),
// and `pylons` raises a fairing under each rotor whose hub stands clear of
// the roof (a tandem's aft pylon). Drawn in chase and observer views; the physics does
// not use it (no fuselage download or blockage is modelled), so it lives
// here, beside the physics' AircraftSpec (tools/scene/aircraft_file.h reads
// both from one aircraft file).
struct Airframe {
  double cabin_length = 9.0;   // m, along body x, centred at cabin_x
  double cabin_width = 2.36;   // m
  double cabin_height = 2.0;   // m, its bottom at cabin_floor above the wheels
  double cabin_x = 0.5;        // m forward of the body origin
  double cabin_floor = 0.5;    // m above the wheels
  double tail_length = 7.0;    // m of boom behind the cabin (0: none)
  // The cabin's cross-section |y/a|^p + |z/b|^p = 1 with p = squareness
  // (2: an ellipse, 4 and up: a box with rounded corners), and its outline
  // along its length, half-width (1 - |s|^q)^(1/q) at s = -1..1 with
  // q = bluntness (2: an ellipsoid's, higher: flat sides, rounded ends).
  double cabin_squareness = 2.0;
  double cabin_bluntness = 2.0;
  bool pylons = false;
  Eigen::Vector3f color = Eigen::Vector3f(0.20f, 0.22f, 0.15f);  // linear albedo
  // The cockpit's frame, drawn in the aircraft's own cockpit view (none: no
  // frame), and its albedo: dark paint, seen mostly against the light.
  std::vector<CockpitBar> cockpit;
  Eigen::Vector3f cockpit_color = Eigen::Vector3f(0.03f, 0.03f, 0.03f);
};

}  // namespace brownout::render
