#pragma once
// Dust: optical-depth accumulation through instanced billboards, order
// independent (docs/model.md, Rendering). Adds (w a L, tau) per pixel into
// an RGBA32F target and w a into an R32F one (w each cluster's
// transmittance from the eye, a its opacity on the ray: the colour's
// weights, dust.frag), exactly at every
// pixel, or each cluster at the resolution its footprint needs and
// upsampled along the terrain distance, its lumps again at finer cells
// where they can show (docs/model.md, Rendering).

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "physics/cluster.h"
#include "render/camera.h"
#include "render/aircraft_shadow_map.h"
#include "render/cluster_lighting.h"
#include "render/dust_detail_texture.h"
#include "render/framebuffer.h"
#include "render/render_settings.h"
#include "render/shader_program.h"

namespace brownout::render {

// Multi-resolution (draw_multiresolution): each cluster is shaded at the
// coarsest level whose cells still put enough samples across the angular
// scale on which its optical depth varies; level l has cells of 2^l x 2^l
// pixels. Samples per sigma: kSamplesPerSigma for tau(0) <= 1, more for
// thicker clusters, whose flanks are steeper (docs/model.md, Rendering,
// gives the error bound these come from).
inline constexpr int kDustLevels = 6;  // 0 (full) to 5 (1/32)
inline constexpr double kSamplesPerSigma = 4.0;

// Whether the settings draw the dust's sub-cluster detail.
bool detail_enabled(const RenderSettings& settings);

// Clears the bound dust target: its sums (w a L, tau) and, where it has
// them, the colour's weights (a second attachment, R32F: the sum of w a,
// dust.frag).
void clear_accumulation(const Gl& gl);

// Samples per sigma for a cluster of central optical depth tau0.
double dust_samples_per_sigma(double tau0);
// The level a cluster of spread `sigma` (m) and central optical depth
// `tau0`, its centroid `distance` (m) from the eye, is shaded at, for
// `pixels_per_radian` at the screen's centre. `lump` (m, > 0 with detail
// on: the cluster's largest lumps, dust_detail.h) also needs
// `cells_per_lump` cells across each lump (detail_cells_per_lump in
// dust_detail.h).
int dust_level(double sigma, double tau0, double distance, double pixels_per_radian, double lump = 0.0,
               double cells_per_lump = 0.0);

// The nearest terrain distance (m along the ray; -1: no surface) over
// cells of 16 x 16 pixels of a frame, a border cell on every side,
// row-major from the bottom (DustPass::read_terrain_nearest).
struct TerrainNearest {
  int frame_width = 0, frame_height = 0;  // pixels of the frame it was read for
  int width = 0, height = 0;              // cells, borders included
  std::vector<float> cells;
};

struct DustDrawStats {
  size_t drawn = 0;                     // clusters with tau(0) > epsilon
  size_t skipped = 0;                   // clusters too faint to matter or behind the eye
  std::array<size_t, kDustLevels> per_level{};  // instances drawn at each level (0: full resolution)
  size_t detail_increments = 0;         // clusters whose lumps are drawn again at finer cells (dust.frag)
  size_t unclipped = 0;                 // drawn without reading the terrain (wholly in front of it)
  unsigned long long fragments = 0;     // fragments that reached the target (when counted)
};

class DustPass {
 public:
  // `fragment_file` is dust.frag; benchmarks swap in their own shaders.
  DustPass(const Gl& gl, const std::filesystem::path& shader_dir,
           const std::string& fragment_file = "dust.frag",
           const std::string& vertex_file = "dust.vert");
  ~DustPass();

  // The airframes' depth from the sun for the frames to come (none: null):
  // lit dust in their shadow loses its single-scattered sun (dust.frag).
  void set_aircraft_shadow(const AircraftShadowMap* map) { aircraft_shadow_ = map; }

  // The nearest terrain distance over the 16-pixel cells of a frame (from
  // its `distance_texture`), read back: with it, draw finds the clusters
  // wholly in front of the terrain under them and draws them without
  // reading the distance (same result; the bench's exact pass 18% faster).
  // Call before binding and clearing draw's target: on llvmpipe (Mesa
  // 22.3) another target drawn between a target's clear and its dust costs
  // more than it saves (measured: the dust pass 1.7x slower).
  TerrainNearest read_terrain_nearest(const Camera& camera, GLuint distance_texture);

  // The exact pass: uploads the clusters that matter and draws each at
  // every pixel it covers, into the bound target. `distance_texture` holds
  // each pixel's ray parameter of the terrain (1e30 for sky).
  // Lit, each cluster takes `light` (light_clusters' for these clusters),
  // or computes it when `light` is empty. `nearest`: read_terrain_nearest's
  // for this frame's distances (none where they are not a whole frame's,
  // such as the discs' layer with its "no surface" pixels).
  DustDrawStats draw(const Camera& camera, const RenderSettings& settings,
                     std::span<const physics::Cluster> clusters, GLuint distance_texture,
                     bool count_fragments = false, std::span<const ClusterLight> light = {},
                     const TerrainNearest* nearest = nullptr);

  // The fast pass: clusters shaded at their level (dust_level), the coarse
  // levels upsampled into `target` (full resolution; cleared here, after
  // the coarse levels are drawn: on llvmpipe a target bound away from
  // between its clear and its draws makes them slower, measured 15-25% of
  // the in-cloud frame) along the terrain distance. Leaves `target` bound.
  // `region` (frame pixels {x0, y0, x1, y1} from the bottom-left), when
  // given: only the target's pixels inside it are needed (every level is
  // scissored to it with a margin for the upsampling; the rest of the
  // target is undefined).
  DustDrawStats draw_multiresolution(const Camera& camera, const RenderSettings& settings,
                                     std::span<const physics::Cluster> clusters,
                                     GLuint distance_texture, const Framebuffer& target,
                                     bool count_fragments = false, std::span<const ClusterLight> light = {},
                                     const std::array<int, 4>* region = nullptr);

 private:
  // Sorts the clusters that matter into instances_ by level and, within a
  // level, eye-outside ones first; fills groups_. `levels` false: all at 0.
  // `nearest` (may be null): clusters at level 0 wholly in front of the
  // terrain go into their own group, drawn unclipped.
  DustDrawStats upload(const Camera& camera, const RenderSettings& settings,
                       std::span<const physics::Cluster> clusters, bool levels,
                       std::span<const ClusterLight> light, const TerrainNearest* nearest);
  // Builds the distance ranges of levels [first, last] (each from the one
  // below; level 1 from `distance_texture`); `before_level(l)`, when given,
  // runs with level l's target bound (a scissor).
  void build_ranges(int first, int last, const Camera& camera, GLuint distance_texture,
                    const std::function<void(int)>& before_level = {});
  // Draws level l's groups with the bound target spanning that level.
  unsigned long long draw_level(int level, const Camera& camera, const RenderSettings& settings,
                                bool count_fragments);
  // Points the instance attributes at instance `first` of the bound buffer.
  void point_attributes(size_t first) const;
  static constexpr size_t kInstanceFloats = 28;
  static constexpr GLuint kInstanceAttributes = 7;
  // Coarse targets for a frame size (made on first use, remade on a change).
  void ensure_levels(int width, int height, int top);

  // Draws instances [first, first + count) of the uploaded buffer.
  unsigned long long draw_instances(const ShaderProgram& program, const Camera& camera,
                                    const RenderSettings& settings, int level, size_t first,
                                    size_t count, bool count_fragments);

  const Gl& gl_;
  // Two builds of one shader: clusters well ahead of the eye need only the
  // terrain end of their visible segment; the rest need both ends.
  ShaderProgram eye_outside_;
  ShaderProgram eye_near_;
  // Eye outside and wholly in front of the terrain: no distance to read.
  ShaderProgram unclipped_;
  // The same for coarse levels: optical depth to a cell's nearest and
  // farthest terrain, into two targets.
  ShaderProgram coarse_eye_outside_;
  ShaderProgram coarse_eye_near_;
  ShaderProgram depth_range_;
  ShaderProgram upsample_;
  ShaderProgram upsample_detail_;  // with the detail's factors (dust_upsample.frag)
  DustDetailTexture detail_;
  const AircraftShadowMap* aircraft_shadow_ = nullptr;
  GLuint vao_ = 0;
  GLuint empty_vao_ = 0;  // for full-screen triangles
  GLuint instance_buffer_ = 0;
  GLuint query_ = 0;
  struct Group {
    size_t first = 0, unclipped = 0, outside = 0, near = 0;  // instance ranges in instances_, in this order
  };
  std::array<Group, kDustLevels> groups_;
  // Instance floats per level and kind (unclipped, eye outside, eye near).
  std::array<std::vector<float>, 3 * kDustLevels> scratch_;
  std::vector<float> instances_;
  struct Level {
    int cells_x = 0, cells_y = 0;  // on-screen cells; the targets have a border cell more each side
    std::unique_ptr<Framebuffer> range;         // RG32F: nearest, farthest terrain distance
    std::unique_ptr<Framebuffer> accumulation;  // three RGBA32F: sums to nearest and farthest, and without detail
  };
  std::array<Level, kDustLevels> levels_;
  int level_width_ = 0, level_height_ = 0;
};

}  // namespace brownout::render
