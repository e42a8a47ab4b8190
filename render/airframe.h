#pragma once
#include <Eigen/Dense>

namespace brownout::render {

// The airframe's outline: a cabin (an ellipsoid) and a tail boom, sized
// from public figures. Drawn in chase and observer views; the physics does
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
  Eigen::Vector3f color = Eigen::Vector3f(0.20f, 0.22f, 0.15f);  // linear albedo
};

}  // namespace brownout::render
