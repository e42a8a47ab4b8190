#pragma once
// Where each ground cover lies (docs/model.md, Entrainment): the scene's
// covers and, for any point of the ground, which of them is there, or none
// (bare ground: rock, a concrete pad, beyond the mapped area). One cover
// lies everywhere or inside a region typed into the scene; several come from
// the terrain database itself, as the seed method names for future work:
// the terrain mesh's materials (a cover per triangle) or a cover mask image
// over the terrain (a cover per pixel). Physics never sees the files: the
// host hands over triangles and their covers, or the decoded raster.

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "physics/ground_cover.h"
#include "physics/terrain_raycast.h"

namespace brownout::physics {

// Where a single cover lies: everywhere, inside a circle, or inside a polygon.
struct CoverRegion {
  enum class Kind { kEverywhere, kCircle, kPolygon } kind = Kind::kEverywhere;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // circle centre, m
  double radius = 0.0;                               // circle radius, m
  std::vector<Eigen::Vector2d> polygon;              // vertices, m
  bool contains(const Eigen::Vector2d& p) const;
};

// A cover per pixel over a rectangle of the ground (a decoded mask image).
struct CoverRaster {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();  // south-west corner, m
  Eigen::Vector2d max = Eigen::Vector2d::Zero();  // north-east corner, m
  int width = 0, height = 0;                      // pixels along x and y
  // Cover index per pixel, row 0 at the south edge (min y); kBare allowed.
  std::vector<std::int16_t> cover;
};

class GroundCoverMap {
 public:
  static constexpr int kBare = -1;  // no loose material here
  // Index into covers() (or kBare) of the cover at a point (x, y), m.
  using Lookup = std::function<int(const Eigen::Vector2d&)>;

  // fine_dust everywhere (GroundCover's defaults).
  GroundCoverMap() : GroundCoverMap(GroundCover{}) {}
  explicit GroundCoverMap(GroundCover everywhere);
  // One cover inside `region`, bare ground outside.
  GroundCoverMap(GroundCover cover, CoverRegion region);
  // Several covers and where each lies. `lookup` must give the same answer
  // for the same point every time (a cell asks once, when created).
  GroundCoverMap(std::vector<GroundCover> covers, Lookup lookup);

  // The cover under (x, y): an index into covers(), or kBare.
  int cover_at(const Eigen::Vector2d& xy) const;
  const std::vector<GroundCover>& covers() const { return covers_; }

  // The cover of the highest triangle under each point, by the same ray
  // cast as the height above terrain; `off_mesh` where no triangle is.
  // `cover_of_triangle` holds one index (or kBare) per triangle of the cast.
  static Lookup by_triangle(std::shared_ptr<const TerrainRaycast> terrain,
                            std::vector<int> cover_of_triangle, int off_mesh);
  // The cover of the raster's pixel under each point; kBare off the raster.
  static Lookup by_raster(CoverRaster raster);

 private:
  std::vector<GroundCover> covers_;
  Lookup lookup_;
};

}  // namespace brownout::physics
