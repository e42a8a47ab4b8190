#pragma once
// A flight's visibility metrics at each of its frames (t = k / fps), and
// the figures a sweep reduces a flight to. `brownout metrics` writes the
// series; `brownout sweep` writes one summary a case.

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/cli/metrics_plot.h"
#include "tools/scene/scene.h"

namespace brownout::tools {

// Thrown by fly_and_measure when its wall-time deadline passes.
class FlightTimeLimit : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Flies the scene (flow and dust sections) and measures every frame. With
// a deadline, checked after each frame but the last, FlightTimeLimit once
// it has passed.
std::vector<MetricsRow> fly_and_measure(
    const Scene& scene, std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt);

// A CSV column name for each cover: airborne_kg_ and its name with anything
// but letters, digits, '_' and '-' made '_' (a material name may hold
// commas), unique.
std::vector<std::string> cover_columns(const physics::GroundCoverMap& covers);

// The per-frame CSV of `brownout metrics` (header and one line a row), the
// airborne mass by cover last under `cover_columns`.
std::string metrics_csv(const std::vector<MetricsRow>& rows, const std::vector<std::string>& cover_columns);

// When the ground-visible fraction first fell below a threshold.
struct Crossing {
  double t_s = 0;               // the first frame's time below it, s
  double radar_altitude_m = 0;  // the aircraft's height above the terrain then, m
};

struct FlightSummary {
  std::optional<Crossing> below_half;   // ground-visible fraction < 0.5
  std::optional<Crossing> below_tenth;  // ground-visible fraction < 0.1
  double min_visible_fraction = 1;
  // Frames below 0.5 times the frame interval 1 / fps: the time the pilot
  // had less than half the lower field of view, s.
  double time_below_half_s = 0;
  double peak_airborne_mass_kg = 0;
  double peak_cloud_height_m = 0;
  double peak_cloud_radius_m = 0;
};

// The reduction of a flight's frames; `fps` is the scene's frame rate.
FlightSummary summarize_flight(const std::vector<MetricsRow>& rows, double fps);

}  // namespace brownout::tools
