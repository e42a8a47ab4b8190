#include "render/dust_pass.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "physics/obscuration.h"
#include "render/camera_uniforms.h"
#include "render/cluster_lighting.h"
#include "render/cluster_radiance.h"
#include "render/display_transfer.h"
#include "render/dust_detail.h"

namespace brownout::render {
namespace {

// Rays farther than this many sigma ahead of a cluster's closest approach
// see none of its eye-side tail: Phi(-5.5) = 1.9e-8.
constexpr double kTailSigmas = 5.5;
// Corner radius over apothem of the billboard octagon, 1 / cos(pi/8).
constexpr double kOctagonCorner = 1.0823922002923940;
// A cell whose distance range misses a pixel's by less than this fraction
// of the pixel's distance still serves it: a terrain slope continues into
// the next cell.
constexpr float kDepthSlack = 0.02f;
// The level whose nearest distances decide which clusters lie wholly in
// front of the terrain: 16-pixel cells (82 x 47 at 1280 x 720), small to
// read back, fine enough that only clusters near a surface miss out.
constexpr int kUnclippedLevel = 4;

// Frame NDC of a level's target, border cells included, and the map from
// frame NDC to the target's own (dust.vert's u_target_bounds, u_ndc_to_target).
struct LevelMapping {
  Eigen::Vector4f bounds, ndc_to_target;
};

LevelMapping level_mapping(int width, int height, int level) {
  if (level == 0) return {{-1, -1, 1, 1}, {1, 1, 0, 0}};
  const double cell = std::ldexp(1.0, level);
  LevelMapping m;
  const double size[2] = {double(width), double(height)};
  for (int a = 0; a < 2; ++a) {
    const double cells = std::ceil(size[a] / cell);
    const double texels = cells + 2;
    m.bounds[a] = float(-2.0 * cell / size[a] - 1.0);
    m.bounds[2 + a] = float(2.0 * (cells + 1) * cell / size[a] - 1.0);
    const double scale = size[a] / (cell * texels);
    m.ndc_to_target[a] = float(scale);
    m.ndc_to_target[2 + a] = float(scale + 2.0 / texels - 1.0);
  }
  return m;
}

// Whether every ray the billboard of a cluster (centre c, `to_centre` from
// the eye, spread sigma, cutoff b_max) covers meets the terrain past what
// it needs of it.
bool in_front_of_terrain(const TerrainNearest* nearest, const Eigen::Matrix4d& vp, const Camera& camera,
                         const Eigen::Vector3d& c, const Eigen::Vector3d& to_centre, double sigma, double b_max) {
  if (nearest == nullptr || nearest->cells.empty()) return false;
  // The billboard's pixels lie inside the bounding box of its octagon's
  // corners (dust.vert: the octagon itself, or that box clipped to the
  // screen), widened by 1% and a pixel. Eye-outside clusters have every
  // corner between the near and far planes.
  const double L = to_centre.norm();
  const double h = b_max * L / std::sqrt(std::max(L * L - b_max * b_max, 1e-30));
  const Eigen::Vector3d w = to_centre / L;
  Eigen::Vector3d u = w.cross(camera.up);
  if (u.squaredNorm() < 1e-8) u = w.cross(camera.right());
  u.normalize();
  const Eigen::Vector3d v = u.cross(w);
  double lo[2] = {1e30, 1e30}, hi[2] = {-1e30, -1e30};
  for (int k = 0; k < 8; ++k) {
    const double a = (k + 0.5) * std::numbers::pi / 4.0;
    const Eigen::Vector3d p = c + 1.01 * h * kOctagonCorner * (std::cos(a) * u + std::sin(a) * v);
    const Eigen::Vector4d q = vp * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
    if (!(q.w() > camera.near_m)) return false;
    const double px[2] = {(q.x() / q.w() + 1.0) * 0.5 * camera.width, (q.y() / q.w() + 1.0) * 0.5 * camera.height};
    for (int a2 = 0; a2 < 2; ++a2) {
      lo[a2] = std::min(lo[a2], px[a2] - 1.0);
      hi[a2] = std::max(hi[a2], px[a2] + 1.0);
    }
  }
  // Off the screen's edge the shader draws the box clipped to the screen.
  lo[0] = std::max(lo[0], 0.0);
  lo[1] = std::max(lo[1], 0.0);
  hi[0] = std::min(hi[0], double(camera.width) - 1e-3);
  hi[1] = std::min(hi[1], double(camera.height) - 1e-3);
  if (!(hi[0] >= lo[0] && hi[1] >= lo[1])) return false;
  // Every ray it covers has its closest approach at s_c <= L and needs the
  // terrain no nearer than s_c + 5.5 sigma (then Phi(5.5) = 1 - 2e-8 of its
  // line depth is in front): the nearest terrain over the cells must lie
  // beyond L + 5.5 sigma.
  const double cell = std::ldexp(1.0, kUnclippedLevel);
  const int x0 = int(lo[0] / cell) + 1, x1 = int(hi[0] / cell) + 1;
  const int y0 = int(lo[1] / cell) + 1, y1 = int(hi[1] / cell) + 1;
  if ((x1 - x0 + 1) * (y1 - y0 + 1) > 1024) return false;  // a big billboard: not worth the look
  const float needed = float(L + kTailSigmas * sigma);
  for (int y = y0; y <= std::min(y1, nearest->height - 1); ++y)
    for (int x = x0; x <= std::min(x1, nearest->width - 1); ++x) {
      const float d = nearest->cells[size_t(y) * size_t(nearest->width) + size_t(x)];
      if (!(d >= needed)) return false;
    }
  return true;
}

}  // namespace

void clear_accumulation(const Gl& gl) {
  const float zero[4] = {0, 0, 0, 0};
  gl.ClearBufferfv(GL_COLOR, 0, zero);
  gl.ClearBufferfv(GL_COLOR, 1, zero);  // the colour's weights (none in a target without them)
}

bool detail_enabled(const RenderSettings& s) {
  return s.detail == DustDetail::kAll || (s.detail == DustDetail::kLit && s.lit);
}

double dust_samples_per_sigma(double tau0) {
  // Bilinear interpolation at spacing h = sigma / S errs in tau by at most
  // h^2 / 8 |tau''|, and an 8-bit level moves by 255 e^-tau per unit tau:
  // for a Gaussian profile the worst is 255 E(tau0) / (8 S^2) levels, with
  // E(tau0) = max_x |x^2 - 1| tau e^-tau, tau = tau0 e^(-x^2/2), which is
  // at most e^-1 (1 + 2 ln tau0) for tau0 >= 1 (the flank where tau = 1)
  // and below e^-1 under it. Scaling S by the square root keeps the bound
  // where it is at tau0 = 1: 0.73 level at S = 4.
  return kSamplesPerSigma * std::sqrt(1.0 + 2.0 * std::log(std::max(tau0, 1.0)));
}

int dust_level(double sigma, double tau0, double distance, double pixels_per_radian, double lump,
               double cells_per_lump) {
  // The optical depth of a cluster varies across directions on an angular
  // scale sigma / L (the impact parameter L sin theta in the Gaussian, and
  // the eye-side tail Phi(-L cos theta / sigma)), about a radian once the
  // eye is inside (L < sigma). Pixels subtend the most angle at the screen's
  // centre, so this is the fewest pixels per sigma anywhere on screen.
  const double sigma_px = sigma / std::max(distance, sigma) * pixels_per_radian;
  double cells = sigma_px / dust_samples_per_sigma(tau0);
  // The lumps: cells_per_lump cells across the largest (finer lumps than
  // a cell are filtered by the texture's mip levels, not aliased). The
  // nearest point of the cluster is within a sigma of its centroid: lumps
  // there look bigger.
  if (lump > 0.0 && cells_per_lump > 0.0)
    cells = std::min(cells, lump / std::max(distance - sigma, sigma) * pixels_per_radian / cells_per_lump);
  if (!(cells >= 2.0)) return 0;
  return std::min(int(std::floor(std::log2(cells))), kDustLevels - 1);
}

DustPass::DustPass(const Gl& gl, const std::filesystem::path& shader_dir,
                   const std::string& fragment_file, const std::string& vertex_file)
    : gl_(gl),
      eye_outside_(gl, shader_dir, vertex_file, fragment_file, {"EYE_OUTSIDE"}),
      eye_near_(gl, shader_dir, vertex_file, fragment_file),
      unclipped_(gl, shader_dir, vertex_file, fragment_file, {"EYE_OUTSIDE", "UNCLIPPED"}),
      coarse_eye_outside_(gl, shader_dir, vertex_file, "dust.frag", {"EYE_OUTSIDE", "COARSE"}),
      coarse_eye_near_(gl, shader_dir, vertex_file, "dust.frag", {"COARSE"}),
      depth_range_(gl, shader_dir, "fullscreen.vert", "dust_depth_range.frag"),
      upsample_(gl, shader_dir, "fullscreen.vert", "dust_upsample.frag"),
      upsample_detail_(gl, shader_dir, "fullscreen.vert", "dust_upsample.frag", {"DETAIL"}),
      detail_(gl) {
  gl_.GenVertexArrays(1, &vao_);
  gl_.GenVertexArrays(1, &empty_vao_);
  gl_.BindVertexArray(vao_);
  gl_.GenBuffers(1, &instance_buffer_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
  for (GLuint a = 0; a < kInstanceAttributes; ++a) {
    gl_.EnableVertexAttribArray(a);
    gl_.VertexAttribDivisor(a, 1);
  }
  point_attributes(0);
  gl_.BindVertexArray(0);
  gl_.GenQueries(1, &query_);
  check_gl(gl_, "dust pass set-up");
}

DustPass::~DustPass() {
  gl_.DeleteQueries(1, &query_);
  gl_.DeleteBuffers(1, &instance_buffer_);
  gl_.DeleteVertexArrays(1, &empty_vao_);
  gl_.DeleteVertexArrays(1, &vao_);
}

void DustPass::point_attributes(size_t first) const {
  // Per instance: centre and sigma, colour and tau(0), the sun's weights
  // per scattering order, the sky's weight, the extinction where the
  // cluster is seen, the ground's light's weight and the sun's
  // transmittance to the ground (cluster_lighting.h), the detail's two
  // samples (dust_detail.h), the weight of its light in the frame's
  // colour (its transmittance from the eye, dust.frag).
  const int sizes[kInstanceAttributes] = {4, 4, 4, 4, 4, 4, 4},
            offsets[kInstanceAttributes] = {0, 4, 8, 12, 16, 20, 24};
  for (GLuint a = 0; a < kInstanceAttributes; ++a)
    gl_.VertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, kInstanceFloats * sizeof(float),
                            reinterpret_cast<const void*>((first * kInstanceFloats + size_t(offsets[a])) * sizeof(float)));
}

DustDrawStats DustPass::upload(const Camera& camera, const RenderSettings& s,
                               std::span<const physics::Cluster> clusters, bool levels,
                               std::span<const ClusterLight> given_light, const TerrainNearest* nearest) {
  // Keep only clusters whose central optical depth can reach epsilon and
  // that are not wholly behind the eye, and sort them by level and by
  // whether a ray they are drawn for can see their eye-side tail.
  DustDrawStats stats;
  for (auto& v : scratch_) v.clear();
  // Lit: the light reaching each cluster through the others.
  std::vector<ClusterLight> computed;
  if (given_light.size() != clusters.size()) {
    computed = s.lit ? light_clusters(clusters, s.sun_direction.cast<double>(), camera.position,
                                      LightingGrid{s.lighting_cells, s.epsilon})
                     : std::vector<ClusterLight>(clusters.size());
    given_light = computed;
  }
  const std::span<const ClusterLight> light = given_light;
  const bool detail = detail_enabled(s);
  size_t index = 0;
  const double pixels_per_radian = 0.5 * camera.height / std::tan(0.5 * camera.vertical_fov_rad);
  const Eigen::Matrix4d view_projection = camera.view_projection().cast<double>();
  for (const physics::Cluster& c : clusters) {
    const ClusterLight& l = light[index++];
    const double tau0 = physics::central_optical_depth(c);
    if (!(tau0 > s.epsilon)) {
      ++stats.skipped;
      continue;
    }
    const double b_max = physics::cutoff_impact_parameter(c, s.epsilon);
    const Eigen::Vector3d to_centre = c.position - camera.position;
    const double depth = to_centre.dot(camera.forward);
    // Every point of a forward ray is then farther than b_max from the
    // centroid: what it could see is below tau0 Q(b_max / sigma) < epsilon.
    if (depth < -b_max) {
      ++stats.skipped;
      continue;
    }
    // Drawn as a billboard (dust.vert's test, with a 1% margin against float
    // rounding), every ray it covers lies in the cutoff cone in front of
    // the eye, with s_c >= sqrt(L^2 - b_max^2).
    const double L2 = to_centre.squaredNorm();
    const double cone2 = L2 - b_max * b_max;
    bool eye_outside = false;
    if (cone2 > 0.0) {
      const double extent = 1.01 * kOctagonCorner * b_max * std::sqrt(L2 / cone2);
      eye_outside = depth - extent > camera.near_m && depth + extent < camera.far_m &&
                    cone2 > std::pow(kTailSigmas * c.sigma, 2);
    }
    const DetailInstance d = detail ? detail_instance(c) : DetailInstance{};
    // The share of its light that reaches the eye past the dust in front
    // of it (docs/model.md, Rendering: the colour's weights): 1 without a
    // lighting grid, and in unlit frames, which weigh every cluster alike.
    // Past an optical depth of 60 (e^-60 ~ 1e-26, where float still holds
    // it times any tau drawn) no light shows; the floor keeps a ray that
    // meets only such clusters from dividing by zero.
    constexpr double kDeepest = 60.0;
    const double weight = s.lit ? std::exp(-std::min(double(l.eye_depth), kDeepest)) : 1.0;
    // The lumps: a lump of amplitude a changes the cluster's optical depth,
    // and its light, by a share of at most a; the cluster's share of a
    // pixel's light is at most its weight times min(tau, 1) (an opaque
    // cluster's light does not grow with its depth); the display turns a
    // relative change of light L into L d(level)/dL levels
    // (display_transfer.h), small for bright dust under the film's
    // shoulder, large for dark dust under sRGB. The cells across its
    // largest lump then hold all but `detail_tolerance_levels` of that
    // (dust_detail.h).
    double visible = 0.0;
    if (levels && d.first[3] > 0.0f) {  // the exact pass draws every lump at every pixel
      // Unlit frames (tests that force the detail on) are written linear.
      const Eigen::Vector3d radiance = cluster_radiance(c, l, s, camera.position);
      auto contrast_of = [&](double L) { return s.lit ? display_contrast(L) : 255.0 * std::max(L, 0.0); };
      const double contrast =
          std::max({contrast_of(radiance.x()), contrast_of(radiance.y()), contrast_of(radiance.z())});
      visible = double(d.first[3]) * weight * std::min(tau0, 1.0) * contrast;
    }
    const double tolerance = s.detail_tolerance_levels;
    const double cells_per_lump = levels ? detail_cells_per_lump(visible, tolerance) : 0.0;
    const double L = std::sqrt(L2);
    const int level = levels ? dust_level(c.sigma, tau0, L, pixels_per_radian) : 0;
    // No finer than `detail_finest_level` (nor than the cluster's own).
    const int fine = cells_per_lump > 0.0
                         ? std::max(dust_level(c.sigma, tau0, L, pixels_per_radian, double(c.detail_scale),
                                               cells_per_lump),
                                    std::min(s.detail_finest_level, level))
                         : level;
    // 0: unclipped, 1: eye outside, 2: eye near.
    auto kind_at = [&](int at) {
      return !eye_outside ? 2
             : at == 0 && in_front_of_terrain(nearest, view_projection, camera, c.position, to_centre, c.sigma, b_max)
                 ? 0
                 : 1;
    };
    // Lumps that need finer cells than the cluster's size does: the
    // cluster smooth at its own level, and what its lumps add drawn at the
    // finer one, where tau(b) is large enough for them to show (dust.frag:
    // the increments). The window: whole where they can move a pixel by
    // the tolerance, tau(b) >= tolerance min(tau0, 1) / visible, faded out
    // by half that (the lumps left out there move it by less than half the
    // tolerance).
    const bool split = fine < level;
    const float window_whole =
        split ? float(std::max(tolerance * std::min(tau0, 1.0) / visible, double(s.epsilon))) : 0.0f;
    auto add = [&](int at, bool lumps, bool increment) {
      const float whole = increment ? window_whole : 0.0f;
      const float amplitude = lumps ? d.first[3] : 0.0f;
      const float v[kInstanceFloats] = {float(c.position.x()), float(c.position.y()), float(c.position.z()),
                                        float(c.sigma),        c.color.x(),           c.color.y(),
                                        c.color.z(),           float(tau0),           l.sun[0],
                                        l.sun[1],              l.sun[2],              l.sun[3],
                                        l.sky,                 l.extinction,          l.ground,              l.ground_sun,
                                        d.first[0],            d.first[1],
                                        d.first[2],            amplitude,             d.second[0],
                                        d.second[1],           d.second[2],           d.second[3],
                                        float(weight),         0.5f * whole,          whole,                 increment ? 1.0f : 0.0f};
      const int kind = kind_at(at);
      auto& target = scratch_[size_t(3 * at + kind)];
      target.insert(target.end(), v, v + kInstanceFloats);
      ++stats.per_level[size_t(at)];
      if (kind == 0) ++stats.unclipped;
    };
    add(level, !split, false);
    if (split) {
      add(fine, true, true);
      ++stats.detail_increments;
    }
    ++stats.drawn;
  }
  instances_.clear();
  for (int l = 0; l < kDustLevels; ++l) {
    Group& g = groups_[size_t(l)];
    g.first = instances_.size() / kInstanceFloats;
    g.unclipped = scratch_[size_t(3 * l)].size() / kInstanceFloats;
    g.outside = scratch_[size_t(3 * l + 1)].size() / kInstanceFloats;
    g.near = scratch_[size_t(3 * l + 2)].size() / kInstanceFloats;
    for (int k = 0; k < 3; ++k)
      instances_.insert(instances_.end(), scratch_[size_t(3 * l + k)].begin(), scratch_[size_t(3 * l + k)].end());
  }
  if (stats.drawn == 0) return stats;
  gl_.BindVertexArray(vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(instances_.size() * sizeof(float)), instances_.data(),
                 GL_STREAM_DRAW);
  return stats;
}

void DustPass::build_ranges(int first, int last, const Camera& camera, GLuint distance_texture,
                            const std::function<void(int)>& before_level) {
  if (first > last) return;
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_BLEND);
  depth_range_.use();
  depth_range_.set("u_source", 0);
  gl_.BindVertexArray(empty_vao_);
  gl_.ActiveTexture(GL_TEXTURE0);
  for (int l = first; l <= last; ++l) {
    Level& level = levels_[size_t(l)];
    level.range->bind();
    if (before_level) before_level(l);
    const bool from_frame = l == 1;
    gl_.BindTexture(GL_TEXTURE_2D, from_frame ? distance_texture : levels_[size_t(l - 1)].range->color_texture(0));
    depth_range_.set("u_source_is_frame", from_frame ? 1 : 0);
    const Level& below = levels_[size_t(l - 1)];
    depth_range_.set("u_source_cells", from_frame ? Eigen::Vector2f(float(camera.width), float(camera.height))
                                                  : Eigen::Vector2f(float(below.cells_x), float(below.cells_y)));
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  }
  gl_.BindVertexArray(0);
}

TerrainNearest DustPass::read_terrain_nearest(const Camera& camera, GLuint distance_texture) {
  ensure_levels(camera.width, camera.height, kUnclippedLevel);
  build_ranges(1, kUnclippedLevel, camera, distance_texture);
  const Framebuffer& f = *levels_[size_t(kUnclippedLevel)].range;
  const std::vector<float> rgba = f.read_rgba32f(0);
  TerrainNearest t;
  t.frame_width = camera.width;
  t.frame_height = camera.height;
  t.width = f.width();
  t.height = f.height();
  t.cells.resize(size_t(t.width) * size_t(t.height));
  for (size_t i = 0; i < t.cells.size(); ++i) t.cells[i] = rgba[4 * i];  // R: nearest (-1: no surface)
  return t;
}

DustDrawStats DustPass::draw(const Camera& camera, const RenderSettings& s,
                             std::span<const physics::Cluster> clusters, GLuint distance_texture,
                             bool count_fragments, std::span<const ClusterLight> light,
                             const TerrainNearest* nearest) {
  if (nearest && (nearest->frame_width != camera.width || nearest->frame_height != camera.height))
    nearest = nullptr;
  DustDrawStats stats = upload(camera, s, clusters, false, light, nearest);
  if (stats.drawn == 0) return stats;
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, distance_texture);
  stats.fragments += draw_level(0, camera, s, count_fragments);
  gl_.BindVertexArray(0);
  check_gl(gl_, "dust pass");
  return stats;
}

void DustPass::ensure_levels(int width, int height, int top) {
  if (width != level_width_ || height != level_height_) {
    for (Level& l : levels_) l = Level{};
    level_width_ = width;
    level_height_ = height;
  }
  for (int l = 1; l <= top; ++l) {
    Level& level = levels_[size_t(l)];
    if (level.range) continue;
    const double cell = std::ldexp(1.0, l);
    level.cells_x = int(std::ceil(width / cell));
    level.cells_y = int(std::ceil(height / cell));
    const int w = level.cells_x + 2, h = level.cells_y + 2;
    level.range = std::make_unique<Framebuffer>(gl_, w, h, std::vector<ColorFormat>{ColorFormat::kRg32f}, false);
    level.accumulation = std::make_unique<Framebuffer>(
        gl_, w, h,
        std::vector<ColorFormat>{ColorFormat::kRgba32f, ColorFormat::kRgba32f, ColorFormat::kRgba32f,
                                 ColorFormat::kRgba32f},
        false);
  }
}

DustDrawStats DustPass::draw_multiresolution(const Camera& camera, const RenderSettings& s,
                                             std::span<const physics::Cluster> clusters,
                                             GLuint distance_texture, const Framebuffer& target,
                                             bool count_fragments, std::span<const ClusterLight> light,
                                             const std::array<int, 4>* region) {
  DustDrawStats stats = upload(camera, s, clusters, true, light, nullptr);
  const bool detail = detail_enabled(s);
  // The target is cleared here, after the coarse levels and right before
  // its own draws (see the header).
  const float zero[4] = {0, 0, 0, 0};
  if (stats.drawn == 0) {
    target.bind();
    clear_accumulation(gl_);
    return stats;
  }
  int top = 0;
  for (int l = 0; l < kDustLevels; ++l)
    if (stats.per_level[size_t(l)] > 0) top = l;
  ensure_levels(camera.width, camera.height, top);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_BLEND);
  // The region at level l: its cells (frame cell i at texel i + 1, past
  // the border) widened by two, which hold every source cell the
  // bilinear upsampling of the finer level's region reads.
  auto scissor = [&](int l) {
    if (!region) return;
    const auto& r = *region;
    if (l == 0) {
      gl_.Scissor(r[0], r[1], r[2] - r[0], r[3] - r[1]);
      return;
    }
    const double cell = std::ldexp(1.0, l);
    const Level& level = levels_[size_t(l)];
    const int x0 = std::max(0, int(std::floor(r[0] / cell)) + 1 - 2),
              y0 = std::max(0, int(std::floor(r[1] / cell)) + 1 - 2);
    const int x1 = std::min(level.cells_x + 2, int(std::ceil(r[2] / cell)) + 1 + 2),
              y1 = std::min(level.cells_y + 2, int(std::ceil(r[3] / cell)) + 1 + 2);
    gl_.Scissor(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
  };
  if (region) gl_.Enable(GL_SCISSOR_TEST);

  // Distance ranges, each level from the one below. With a region, each
  // level's range pass reads twice its margin from the level below, past
  // that level's own scissor: every range starts as "no surface" (-1),
  // right outside the region, where the region's own surfaces (the discs)
  // are not.
  if (region) {
    gl_.Disable(GL_SCISSOR_TEST);
    const float none[4] = {-1, -1, -1, -1};
    for (int l = 1; l <= top; ++l) {
      levels_[size_t(l)].range->bind();
      gl_.ClearBufferfv(GL_COLOR, 0, none);
    }
    gl_.Enable(GL_SCISSOR_TEST);
  }
  build_ranges(1, top, camera, distance_texture, scissor);

  // Coarse levels with clusters, then the full-resolution one into the
  // target. A level without clusters is neither cleared nor read.
  for (int l = 1; l <= top; ++l) {
    if (stats.per_level[size_t(l)] == 0) continue;
    Level& level = levels_[size_t(l)];
    level.accumulation->bind();
    // Cleared whole: no cell keeps another frame's dust.
    if (region) gl_.Disable(GL_SCISSOR_TEST);
    for (int a = 0; a < 4; ++a) gl_.ClearBufferfv(GL_COLOR, a, zero);
    if (region) gl_.Enable(GL_SCISSOR_TEST);
    scissor(l);
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(GL_TEXTURE_2D, level.range->color_texture(0));
    // The sums without detail serve only the detail's factors.
    if (!detail) gl_.ColorMaski(2, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    stats.fragments += draw_level(l, camera, s, count_fragments);
    if (!detail) gl_.ColorMaski(2, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }
  target.bind();
  if (region) gl_.Disable(GL_SCISSOR_TEST);
  clear_accumulation(gl_);
  if (region) gl_.Enable(GL_SCISSOR_TEST);
  scissor(0);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, distance_texture);
  stats.fragments += draw_level(0, camera, s, count_fragments);

  // Upsampling, coarsest first: each level with clusters added into the
  // next finer one with clusters, the finest into the target, so the
  // frame's pixels are visited once however many levels there are. A level
  // without clusters is passed over (the demo's cloud has none at 1/2:
  // that pass cost 10 ms of the frame); a cell's distance range covers
  // those of all its descendants, so the shader's weights hold across any
  // step of levels.
  gl_.Enable(GL_BLEND);
  gl_.BlendEquation(GL_FUNC_ADD);
  gl_.BlendFunc(GL_ONE, GL_ONE);
  const ShaderProgram& upsample = detail ? upsample_detail_ : upsample_;
  upsample.use();
  upsample.set("u_near", 0);
  upsample.set("u_far", 1);
  upsample.set("u_range", 2);
  upsample.set("u_target_range", 3);
  if (detail) upsample.set("u_plain", 4);
  upsample.set("u_weight", 5);
  upsample.set("u_depth_slack", kDepthSlack);
  gl_.BindVertexArray(empty_vao_);
  for (int l = top; l >= 1;) {
    int into = l - 1;
    while (into >= 1 && stats.per_level[size_t(into)] == 0) --into;
    const Level& source = levels_[size_t(l)];
    const bool to_frame = into == 0;
    if (to_frame)
      target.bind();
    else
      levels_[size_t(into)].accumulation->bind();
    scissor(into);
    upsample.set("u_coarse_target", to_frame ? 0 : 1);
    upsample.set("u_target_cell", float(std::ldexp(1.0, into)));
    upsample.set("u_source_cell", float(std::ldexp(1.0, l)));
    const GLuint textures[6] = {source.accumulation->color_texture(0), source.accumulation->color_texture(1),
                                source.range->color_texture(0),
                                to_frame ? distance_texture : levels_[size_t(into)].range->color_texture(0),
                                source.accumulation->color_texture(2), source.accumulation->color_texture(3)};
    for (int t = 0; t < 6; ++t) {
      gl_.ActiveTexture(GLenum(GL_TEXTURE0 + t));
      gl_.BindTexture(GL_TEXTURE_2D, textures[t]);
    }
    if (!detail && !to_frame) gl_.ColorMaski(2, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    if (!detail && !to_frame) gl_.ColorMaski(2, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    l = into;
  }
  // The levels' textures leave the units: the next frame draws into them,
  // and unit 4 is the airframes' shadow map's (a depth texture).
  for (int t = 1; t < 6; ++t) {
    gl_.ActiveTexture(GLenum(GL_TEXTURE0 + t));
    gl_.BindTexture(GL_TEXTURE_2D, 0);
  }
  target.bind();
  if (region) gl_.Disable(GL_SCISSOR_TEST);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.Disable(GL_BLEND);
  gl_.BindVertexArray(0);
  check_gl(gl_, "multi-resolution dust pass");
  return stats;
}

unsigned long long DustPass::draw_level(int level, const Camera& camera, const RenderSettings& s,
                                        bool count_fragments) {
  const Group& g = groups_[size_t(level)];
  if (g.unclipped + g.outside + g.near == 0) return 0;
  gl_.BindVertexArray(vao_);
  // Additive: sum of (tau L, tau) is independent of the drawing order.
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_BLEND);
  gl_.BlendEquation(GL_FUNC_ADD);
  gl_.BlendFunc(GL_ONE, GL_ONE);
  const bool coarse = level > 0;
  unsigned long long n = 0;
  n += draw_instances(unclipped_, camera, s, level, g.first, g.unclipped, count_fragments);
  n += draw_instances(coarse ? coarse_eye_outside_ : eye_outside_, camera, s, level, g.first + g.unclipped,
                      g.outside, count_fragments);
  n += draw_instances(coarse ? coarse_eye_near_ : eye_near_, camera, s, level,
                      g.first + g.unclipped + g.outside, g.near, count_fragments);
  gl_.Disable(GL_BLEND);
  return n;
}

unsigned long long DustPass::draw_instances(const ShaderProgram& program, const Camera& camera,
                                            const RenderSettings& s, int level, size_t first,
                                            size_t count, bool count_fragments) {
  if (count == 0) return 0;
  program.use();
  set_camera_uniforms(program, camera);
  program.set("u_camera_up", Eigen::Vector3f(camera.up.cast<float>()));
  program.set("u_camera_right", Eigen::Vector3f(camera.right().cast<float>()));
  program.set("u_epsilon", s.epsilon);
  program.set("u_near", float(camera.near_m));
  program.set("u_far", float(camera.far_m));
  program.set("u_lit", s.lit ? 1 : 0);
  program.set("u_detail_second", Eigen::Vector2f(float(kDetailSecondScale), float(kDetailSecondWeight)));
  detail_.use(program);
  program.set("u_sun_direction", s.sun_direction);
  program.set("u_sun_color", s.sun_color);
  program.set("u_ambient", s.ambient);
  program.set("u_phase_g", s.phase_g);
  program.set("u_octave_eccentricity", float(kOctaveEccentricity));
  program.set("u_distance", 0);
  AircraftShadowMap::use_or_none(s.lit && s.lighting_cells > 0 ? aircraft_shadow_ : nullptr, program);
  const LevelMapping m = level_mapping(camera.width, camera.height, level);
  program.set("u_target_bounds", m.bounds);
  program.set("u_ndc_to_target", m.ndc_to_target);
  point_attributes(first);
  if (count_fragments) gl_.BeginQuery(GL_SAMPLES_PASSED, query_);
  gl_.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 8, GLsizei(count));
  unsigned long long samples = 0;
  if (count_fragments) {
    gl_.EndQuery(GL_SAMPLES_PASSED);
    GLuint64 n = 0;
    gl_.GetQueryObjectui64v(query_, GL_QUERY_RESULT, &n);
    samples = n;
  }
  return samples;
}

}  // namespace brownout::render
