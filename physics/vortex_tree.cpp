#include "physics/vortex_tree.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>

#include "physics/parallel.h"

namespace brownout::physics {
namespace {

using Expansion = VortexExpansion;

// One far node's expansion at (x, y, z) (vortex_tree.h; docs/model.md, The
// tree code): sum s l x K(r - d - t l) over the segments (t along each),
// K(x) = x / |x|^3, to second order in d and l.
[[gnu::always_inline]] inline void add_expansion(const Expansion& e, float x, float y, float z,
                                                 float& ux, float& uy, float& uz) {
  const float rx = x - e.cx, ry = y - e.cy, rz = z - e.cz;
  const float r2 = rx * rx + ry * ry + rz * rz;
  const float inv = 1.0f / std::sqrt(r2);
  const float inv2 = inv * inv;
  const float inv3 = inv2 * inv, inv5 = inv3 * inv2, inv7 = inv5 * inv2;
  // First order: a x r - b; second: (D r - e) x r - Q r.
  const float wx = e.d[0] * rx + e.d[1] * ry + e.d[2] * rz - e.e[0];
  const float wy = e.d[3] * rx + e.d[4] * ry + e.d[5] * rz - e.e[1];
  const float wz = e.d[6] * rx + e.d[7] * ry + e.d[8] * rz - e.e[2];
  const float qx = e.q[0] * rx + e.q[1] * ry + e.q[2] * rz;
  const float qy = e.q[3] * rx + e.q[4] * ry + e.q[5] * rz;
  const float qz = e.q[6] * rx + e.q[7] * ry + e.q[8] * rz;
  // Third: T[r, r] x r.
  const float xx = rx * rx, xy = rx * ry, xz = rx * rz, yy = ry * ry, yz = ry * rz, zz = rz * rz;
  const float* t = e.t;
  const float fx = t[0] * xx + t[1] * xy + t[2] * xz + t[3] * yy + t[4] * yz + t[5] * zz;
  const float fy = t[6] * xx + t[7] * xy + t[8] * xz + t[9] * yy + t[10] * yz + t[11] * zz;
  const float fz = t[12] * xx + t[13] * xy + t[14] * xz + t[15] * yy + t[16] * yz + t[17] * zz;
  ux += inv3 * (e.a[1] * rz - e.a[2] * ry - e.b[0]) + inv5 * (wy * rz - wz * ry - qx) + inv7 * (fy * rz - fz * ry);
  uy += inv3 * (e.a[2] * rx - e.a[0] * rz - e.b[1]) + inv5 * (wz * rx - wx * rz - qy) + inv7 * (fz * rx - fx * rz);
  uz += inv3 * (e.a[0] * ry - e.a[1] * rx - e.b[2]) + inv5 * (wx * ry - wy * rx - qz) + inv7 * (fx * ry - fy * rx);
}

// Every far node at every point of a box, each node with its image (the
// node's expansion at the mirrored point, mirrored back: Biot-Savart of a
// mirrored, reversed vortex). Points are independent lanes, nodes summed in
// list order: the same bits on every instruction set.
__attribute__((target_clones("avx512f", "avx2", "default"))) void add_far(
    const Expansion* __restrict expansions, const int32_t* __restrict far, size_t n_far, const float* __restrict x,
    const float* __restrict y, const float* __restrict z, size_t n, float* __restrict ux, float* __restrict uy,
    float* __restrict uz) {
  for (size_t f = 0; f < n_far; ++f) {
    const Expansion e = expansions[far[f]];
#pragma omp simd
    for (size_t p = 0; p < n; ++p) {
      float vx = 0.0f, vy = 0.0f, vz = 0.0f, wx = 0.0f, wy = 0.0f, wz = 0.0f;
      add_expansion(e, x[p], y[p], z[p], vx, vy, vz);
      add_expansion(e, x[p], y[p], -z[p], wx, wy, wz);
      ux[p] += vx + wx;
      uy[p] += vy + wy;
      uz[p] += vz - wz;
    }
  }
}

// Sorts keys (a 30-bit Morton code above a 32-bit index) by code, then
// index: three stable passes of 10 bits (the indices arrive in order).
// `other` is the passes' second buffer.
void sort_keys(std::vector<uint64_t>& keys, std::vector<uint64_t>& other) {
  other.resize(keys.size());
  for (int pass = 0; pass < 3; ++pass) {
    const int shift = 32 + 10 * pass;
    size_t count[1025] = {};
    for (uint64_t k : keys) ++count[((k >> shift) & 1023) + 1];
    for (size_t b = 0; b < 1024; ++b) count[b + 1] += count[b];
    for (uint64_t k : keys) other[count[(k >> shift) & 1023]++] = k;
    keys.swap(other);
  }
}

// Interleaves the low 10 bits of v with two zero bits between each.
uint32_t spread_bits(uint32_t v) {
  v &= 0x3ff;
  v = (v | (v << 16)) & 0x030000ff;
  v = (v | (v << 8)) & 0x0300f00f;
  v = (v | (v << 4)) & 0x030c30c3;
  v = (v | (v << 2)) & 0x09249249;
  return v;
}

}  // namespace

// A node's moments in double while the tree is built (vortex_tree.h, about
// the node's float centre): a = sum s l, D = sum s l d^T, Q = sum s (l x d) d^T,
// e = sum s (|d|^2 + |l|^2/12) l, T_j = sum s l_j (d d^T + l l^T / 12).
struct VortexTree::Moments {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), e = Eigen::Vector3d::Zero();
  Eigen::Matrix3d d = Eigen::Matrix3d::Zero(), q = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d t[3] = {Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};

  Eigen::Vector3d b() const { return {d(1, 2) - d(2, 1), d(2, 0) - d(0, 2), d(0, 1) - d(1, 0)}; }

  // Adds a child's moments, taken about a centre `delta` from this one's
  // (each d becomes d + delta): the shift is exact, so a node's moments are
  // its children's and each segment is summed once, at its leaf.
  void add_shifted(const Moments& m, const Eigen::Vector3d& delta) {
    const Eigen::Vector3d bm = m.b();
    Eigen::Matrix3d cross;  // [delta]x: cross * v = delta x v
    cross << 0, -delta.z(), delta.y(), delta.z(), 0, -delta.x(), -delta.y(), delta.x(), 0;
    a += m.a;
    d += m.d + m.a * delta.transpose();
    // (l x (d + delta)) (d + delta)^T, with l x delta = -[delta]x l.
    q += m.q + bm * delta.transpose() - cross * m.d + m.a.cross(delta) * delta.transpose();
    e += m.e + 2.0 * m.d * delta + delta.squaredNorm() * m.a;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d row = m.d.row(j).transpose();
      t[j] += m.t[j] + row * delta.transpose() + delta * row.transpose() + m.a[j] * delta * delta.transpose();
    }
  }
};

void VortexTree::build(const SegmentSet& s, const VortexTreeOptions& options) {
  options_ = options;
  options_.leaf_size = std::max<size_t>(options_.leaf_size, 1);
  options_.points_per_box = std::max<size_t>(options_.points_per_box, 1);
  nodes_.clear();
  expansions_.clear();
  sorted_.clear();
  const size_t n = s.size();
  if (n == 0) return;
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  nodes_.reserve(4 * n / options_.leaf_size + 2);
  expansions_.reserve(nodes_.capacity());
  std::vector<Moments> moments;
  moments.reserve(nodes_.capacity());
  build_node(s, order, 0, uint32_t(n), moments);
  for (auto* v : {&sorted_.ax, &sorted_.ay, &sorted_.az, &sorted_.bx, &sorted_.by, &sorted_.bz,
                  &sorted_.strength, &sorted_.core})
    v->resize(n);
  for (size_t k = 0; k < n; ++k) {
    const uint32_t i = order[k];
    sorted_.ax[k] = s.ax[i];
    sorted_.ay[k] = s.ay[i];
    sorted_.az[k] = s.az[i];
    sorted_.bx[k] = s.bx[i];
    sorted_.by[k] = s.by[i];
    sorted_.bz[k] = s.bz[i];
    sorted_.strength[k] = s.strength[i];
    sorted_.core[k] = s.core[i];
  }
}


int32_t VortexTree::build_node(const SegmentSet& s, std::vector<uint32_t>& order, uint32_t first,
                               uint32_t count, std::vector<Moments>& moments) {
  // The centre of the box around the segments' ends; the radius reaches
  // every end (so every point of every segment).
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  Eigen::Vector3d mid_lo = lo, mid_hi = hi;
  auto end_a = [&](uint32_t i) { return Eigen::Vector3d(s.ax[i], s.ay[i], s.az[i]); };
  auto end_b = [&](uint32_t i) { return Eigen::Vector3d(s.bx[i], s.by[i], s.bz[i]); };
  for (uint32_t k = first; k < first + count; ++k) {
    const uint32_t i = order[k];
    const Eigen::Vector3d a = end_a(i), b = end_b(i), m = 0.5 * (a + b);
    lo = lo.cwiseMin(a).cwiseMin(b);
    hi = hi.cwiseMax(a).cwiseMax(b);
    mid_lo = mid_lo.cwiseMin(m);
    mid_hi = mid_hi.cwiseMax(m);
  }
  const Eigen::Vector3d c = 0.5 * (lo + hi);
  Node node{};
  Expansion x{};
  x.cx = float(c.x());
  x.cy = float(c.y());
  x.cz = float(c.z());
  // Moments about the centre as stored in float (the point loop measures r
  // from the float centre).
  const Eigen::Vector3d cf(x.cx, x.cy, x.cz);
  double radius = 0, core = 0;
  for (uint32_t k = first; k < first + count; ++k) {
    const uint32_t i = order[k];
    radius = std::max({radius, (end_a(i) - cf).norm(), (end_b(i) - cf).norm()});
  }
  node.radius = float(radius * (1.0 + 1e-6));  // rounding to float never shrinks it
  node.first = first;
  node.count = count;
  const int32_t index = int32_t(nodes_.size());
  nodes_.push_back(node);
  expansions_.push_back(x);
  moments.emplace_back();
  if (count <= options_.leaf_size) {
    Moments m;
    for (uint32_t k = first; k < first + count; ++k) {
      const uint32_t i = order[k];
      const Eigen::Vector3d a = end_a(i), b = end_b(i), l = b - a, d = 0.5 * (a + b) - cf;
      // core = r_c^4 |l|^4 (biot_savart.h).
      const double len2 = l.squaredNorm();
      if (len2 > 0) core = std::max(core, std::sqrt(std::sqrt(double(s.core[i])) / len2));
      const double str = s.strength[i];
      m.a += str * l;
      m.d += str * l * d.transpose();
      m.q += str * l.cross(d) * d.transpose();
      // The segment's own length enters the second moments as l l / 12 (the
      // mean of t^2 over t in [-1/2, 1/2]).
      const Eigen::Matrix3d second = d * d.transpose() + l * l.transpose() / 12.0;
      m.e += str * second.trace() * l;
      for (int j = 0; j < 3; ++j) m.t[j] += str * l[j] * second;
    }
    moments[size_t(index)] = m;
  } else {
    // Split at the median midpoint along the longest side (ties by index:
    // the same tree for the same segments).
    int axis = 0;
    (mid_hi - mid_lo).maxCoeff(&axis);
    auto coord = [&](uint32_t i) {
      return axis == 0 ? s.ax[i] + s.bx[i] : axis == 1 ? s.ay[i] + s.by[i] : s.az[i] + s.bz[i];
    };
    const uint32_t half = count / 2;
    std::nth_element(order.begin() + first, order.begin() + first + half, order.begin() + first + count,
                     [&](uint32_t p, uint32_t q) {
                       const float cp = coord(p), cq = coord(q);
                       return cp < cq || (cp == cq && p < q);
                     });
    const int32_t left = build_node(s, order, first, half, moments);
    const int32_t right = build_node(s, order, first + half, count - half, moments);
    Moments m;
    for (const int32_t child : {left, right}) {
      const Expansion& ch = expansions_[size_t(child)];
      m.add_shifted(moments[size_t(child)], Eigen::Vector3d(ch.cx, ch.cy, ch.cz) - cf);
      core = std::max(core, double(nodes_[size_t(child)].core));
    }
    moments[size_t(index)] = m;
    nodes_[size_t(index)].left = left;
    nodes_[size_t(index)].right = right;
  }
  // The float expansion, with the series' constants folded in.
  nodes_[size_t(index)].core = float(core);
  Expansion& e = expansions_[size_t(index)];
  const Moments& m = moments[size_t(index)];
  const Eigen::Vector3d b = m.b();
  for (int j = 0; j < 3; ++j) {
    e.a[j] = float(m.a[j]);
    e.b[j] = float(b[j]);
    e.e[j] = float(1.5 * m.e[j]);
    for (int k = 0; k < 3; ++k) {
      e.d[3 * j + k] = float(3.0 * m.d(j, k));
      e.q[3 * j + k] = float(3.0 * m.q(j, k));
    }
    const Eigen::Matrix3d& tj = m.t[j];
    const double sym[6] = {tj(0, 0), 2 * tj(0, 1), 2 * tj(0, 2), tj(1, 1), 2 * tj(1, 2), tj(2, 2)};
    for (int k = 0; k < 6; ++k) e.t[6 * j + k] = float(7.5 * sym[k]);
  }
  return index;
}

VortexTreeCounts VortexTree::add_velocity(const PointSet& points, PointSet& u, unsigned threads,
                                          VortexTreeScratch* scratch) const {
  const size_t n = points.size();
  if (n == 0 || nodes_.empty()) return {};
  VortexTreeScratch own;
  VortexTreeScratch& buffers = scratch ? *scratch : own;
  // Boxes of neighbours: the points along a Morton curve over their cube.
  float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  const std::vector<float>* coords[3] = {&points.x, &points.y, &points.z};
  for (int a = 0; a < 3; ++a)
    for (float v : *coords[a]) {
      lo[a] = std::min(lo[a], v);
      hi[a] = std::max(hi[a], v);
    }
  const float extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-3f});
  std::vector<uint64_t>& keys = buffers.keys;
  keys.resize(n);
  for (size_t k = 0; k < n; ++k) {
    uint32_t code = 0;
    for (int a = 0; a < 3; ++a) {
      // (A point that is not finite sorts first rather than overflow the cast.)
      const float f = ((*coords[a])[k] - lo[a]) / extent * 1023.0f;
      const float q = f > 0.0f ? std::min(f, 1023.0f) : 0.0f;
      code |= spread_bits(uint32_t(q)) << a;
    }
    keys[k] = (uint64_t(code) << 32) | k;
  }
  sort_keys(keys, buffers.sorting);

  const size_t per_box = options_.points_per_box;
  const size_t boxes = (n + per_box - 1) / per_box;
  const float theta = float(options_.theta), clearance = float(options_.core_clearance);
  // Boxes beside the vortices cost many times those far from them: the
  // threads take them two at a time as they finish (each box's sums are
  // its own, in a fixed order, whichever thread takes it).
  const unsigned workers = threads ? threads : default_thread_count();
  if (buffers.threads.size() < workers) buffers.threads.resize(workers);
  std::atomic<size_t> near_pairs{0}, far_terms{0};
  parallel_for_dynamic(boxes, workers, 2, [&](unsigned thread, size_t b0, size_t b1) {
    VortexTreeScratch::Thread& t = buffers.threads[thread];
    PointSet &bp = t.points, &bu = t.u;
    auto& near = t.near;  // runs of segments in sorted_, [first, last)
    auto &far = t.far, &stack = t.stack;
    SegmentSet& gathered = t.gathered;
    size_t chunk_near = 0, chunk_far = 0;
    for (size_t box = b0; box < b1; ++box) {
      const size_t first = box * per_box, count = std::min(per_box, n - first);
      bp.resize(count);
      bu.resize(count);
      float blo[3] = {INFINITY, INFINITY, INFINITY}, bhi[3] = {-INFINITY, -INFINITY, -INFINITY};
      for (size_t k = 0; k < count; ++k) {
        const size_t i = size_t(keys[first + k] & 0xffffffffu);
        bp.x[k] = points.x[i];
        bp.y[k] = points.y[i];
        bp.z[k] = points.z[i];
        bu.x[k] = bu.y[k] = bu.z[k] = 0.0f;
        const float c[3] = {bp.x[k], bp.y[k], bp.z[k]};
        for (int a = 0; a < 3; ++a) {
          blo[a] = std::min(blo[a], c[a]);
          bhi[a] = std::max(bhi[a], c[a]);
        }
      }
      // The walk: near and far from the box and its mirror image together.
      near.clear();
      far.clear();
      stack.assign(1, 0);
      size_t near_segments = 0;
      while (!stack.empty()) {
        const int32_t index = stack.back();
        const Node& nd = nodes_[size_t(index)];
        const Expansion& c = expansions_[size_t(index)];
        stack.pop_back();
        const float dx = std::max({blo[0] - c.cx, 0.0f, c.cx - bhi[0]});
        const float dy = std::max({blo[1] - c.cy, 0.0f, c.cy - bhi[1]});
        const float dz = std::min(std::max({blo[2] - c.cz, 0.0f, c.cz - bhi[2]}),
                                  std::max({-bhi[2] - c.cz, 0.0f, c.cz + blo[2]}));
        const float dist = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (dist * theta > nd.radius && dist > nd.radius + clearance * nd.core) {
          far.push_back(index);
        } else if (nd.left < 0) {
          // Leaves come left to right: a run of neighbours is one sum.
          if (!near.empty() && near.back().second == nd.first)
            near.back().second += nd.count;
          else
            near.emplace_back(nd.first, nd.first + nd.count);
          near_segments += nd.count;
        } else {
          stack.push_back(nd.right);
          stack.push_back(nd.left);
        }
      }
      // The near segments gathered into one set, padded with segments of no
      // strength to whole vectors of the kernel (each adds exactly zero).
      if (near_segments > 0) {
        // A unit segment far below the ground, of zero strength (ax ... core).
        static constexpr float kPad[8] = {0.0f, 0.0f, -1e6f, 1.0f, 0.0f, -1e6f, 0.0f, 1.0f};
        const size_t padded = (near_segments + 15) / 16 * 16;
        std::vector<float>* to[8] = {&gathered.ax, &gathered.ay, &gathered.az, &gathered.bx,
                                     &gathered.by, &gathered.bz, &gathered.strength, &gathered.core};
        const std::vector<float>* from[8] = {&sorted_.ax, &sorted_.ay, &sorted_.az, &sorted_.bx,
                                             &sorted_.by, &sorted_.bz, &sorted_.strength, &sorted_.core};
        for (int f = 0; f < 8; ++f) {
          to[f]->resize(padded);
          float* out = to[f]->data();
          for (const auto& [s0, s1] : near) out = std::copy(from[f]->data() + s0, from[f]->data() + s1, out);
          std::fill(out, to[f]->data() + padded, kPad[f]);
        }
        add_induced_velocity(gathered, true, bp, 0, count, bu);
      }
      add_far(expansions_.data(), far.data(), far.size(), bp.x.data(), bp.y.data(), bp.z.data(), count,
              bu.x.data(), bu.y.data(), bu.z.data());
      for (size_t k = 0; k < count; ++k) {
        const size_t i = size_t(keys[first + k] & 0xffffffffu);
        u.x[i] += bu.x[k];
        u.y[i] += bu.y[k];
        u.z[i] += bu.z[k];
      }
      chunk_near += count * near_segments;
      chunk_far += count * far.size();
    }
    near_pairs += chunk_near;
    far_terms += chunk_far;
  });
  return {near_pairs.load(), far_terms.load()};
}

}  // namespace brownout::physics
