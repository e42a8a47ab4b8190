#include "physics/ground_cover_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace brownout::physics {

bool CoverRegion::contains(const Eigen::Vector2d& p) const {
  switch (kind) {
    case Kind::kEverywhere:
      return true;
    case Kind::kCircle:
      return (p - centre).norm() <= radius;
    case Kind::kPolygon: {
      // Even-odd rule.
      bool inside = false;
      for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Eigen::Vector2d& a = polygon[i];
        const Eigen::Vector2d& b = polygon[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
          inside = !inside;
      }
      return inside;
    }
  }
  return false;
}

GroundCoverMap::GroundCoverMap(GroundCover everywhere)
    : covers_{std::move(everywhere)}, lookup_([](const Eigen::Vector2d&) { return 0; }) {}

GroundCoverMap::GroundCoverMap(GroundCover cover, CoverRegion region)
    : covers_{std::move(cover)}, lookup_([region = std::move(region)](const Eigen::Vector2d& p) {
        return region.contains(p) ? 0 : kBare;
      }) {}

GroundCoverMap::GroundCoverMap(std::vector<GroundCover> covers, Lookup lookup)
    : covers_(std::move(covers)), lookup_(std::move(lookup)) {
  if (covers_.empty()) throw std::invalid_argument("ground cover map: no covers");
  if (!lookup_) throw std::invalid_argument("ground cover map: no lookup");
}

int GroundCoverMap::cover_at(const Eigen::Vector2d& xy) const {
  const int c = lookup_(xy);
  // A lookup is built by the host from its own tables: an index past them
  // is a programming error, not bad input.
  if (c != kBare && (c < 0 || c >= int(covers_.size())))
    throw std::logic_error("ground cover map: cover " + std::to_string(c) + " of " +
                           std::to_string(covers_.size()));
  return c;
}

GroundCoverMap::Lookup GroundCoverMap::by_triangle(std::shared_ptr<const TerrainRaycast> terrain,
                                                   std::vector<int> cover_of_triangle,
                                                   int off_mesh) {
  if (!terrain || cover_of_triangle.size() != terrain->triangle_count())
    throw std::invalid_argument("ground cover map: one cover per triangle of the terrain");
  return [terrain = std::move(terrain), covers = std::move(cover_of_triangle),
          off_mesh](const Eigen::Vector2d& p) {
    const std::optional<size_t> t = terrain->triangle_at(p.x(), p.y());
    return t ? covers[*t] : off_mesh;
  };
}

GroundCoverMap::Lookup GroundCoverMap::by_raster(CoverRaster raster) {
  if (raster.width < 1 || raster.height < 1 ||
      raster.cover.size() != size_t(raster.width) * raster.height ||
      !(raster.max.x() > raster.min.x() && raster.max.y() > raster.min.y()))
    throw std::invalid_argument(
        "ground cover map: a raster needs width x height covers over an extent");
  return [r = std::move(raster)](const Eigen::Vector2d& p) {
    if (!(p.x() >= r.min.x() && p.x() <= r.max.x() && p.y() >= r.min.y() && p.y() <= r.max.y()))
      return kBare;
    // The pixel whose square holds the point; the north and east edges
    // belong to the last row and column.
    const int i =
        std::min(int((p.x() - r.min.x()) / (r.max.x() - r.min.x()) * r.width), r.width - 1);
    const int j =
        std::min(int((p.y() - r.min.y()) / (r.max.y() - r.min.y()) * r.height), r.height - 1);
    return int(r.cover[size_t(j) * r.width + i]);
  };
}

}  // namespace brownout::physics
