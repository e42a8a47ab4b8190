#include "physics/dust_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/entrainment.h"

namespace brownout::physics {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

DustModel build_dust_model(const AircraftSpec& aircraft, double mass_kg, GroundCoverMap covers,
                           const SimulationOptions& options) {
  require(!aircraft.rotors.empty(), "aircraft: no rotors");
  require(mass_kg > 0 && std::isfinite(mass_kg), "mass must be > 0 kg");
  for (const GroundCover& cover : covers.covers()) {
    const std::string name = "ground cover " + cover.name + ": ";
    require(cover.diameter > 0, name + "diameter must be > 0");
    const std::vector<SizeBin> bins = cover.bins();
    require(bins.size() <= size_t(kMaxSizeBins), name + "at most 8 size bins");
    double sum = 0;
    for (const SizeBin& b : bins) {
      require(b.diameter > 0 && b.fraction >= 0, name + "size bins: diameter > 0, fraction >= 0");
      sum += b.fraction;
    }
    require(std::abs(sum - 1.0) < 1e-6, name + "size bin fractions must sum to 1");
    require(cover.particle_density > 0, name + "particle density must be > 0");
    require(cover.friction > 0, name + "friction coefficient must be > 0");
    require(cover.surface_loading >= 0, name + "surface loading must be >= 0");
    require(cover.roughness > 0 && cover.displacement_height > 0,
            name + "roughness and displacement height must be > 0");
  }
  require(options.cluster_budget >= 1 && options.cluster_budget <= 10'000'000,
          "cluster budget must be 1 to 10,000,000 (about 100 bytes each)");
  DustModel m;
  m.covers = std::move(covers);
  m.options = options;
  m.reference_radius = aircraft.rotors[0].radius;
  for (const auto& r : aircraft.rotors) m.reference_radius = std::max(m.reference_radius, r.radius);
  m.cell_size = options.cell_size > 0 ? options.cell_size : 0.5 * m.reference_radius;
  for (size_t c = 0; c < m.covers.covers().size(); ++c) {
    const GroundCover& cover = m.covers.covers()[c];
    m.first_class.push_back(m.classes.size());
    for (const SizeBin& b : cover.bins()) {
      const double vt = terminal_speed(b.diameter, cover.particle_density, options.air);
      const GroundCover at_size = cover.with_diameter(b.diameter);
      m.classes.push_back({int(c), b.diameter, vt, response_time(b.diameter, cover.particle_density, vt, options.air),
                           at_size, threshold_friction_velocity(at_size, options.air)});
    }
  }
  m.first_class.push_back(m.classes.size());  // past the last cover's: a cover's count is the difference
  return m;
}

}  // namespace brownout::physics
