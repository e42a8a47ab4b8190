#pragma once
// A tree code for the velocity the wake's vortex segments (and their ground
// images) induce at many points (docs/model.md, The tree code).
//
// The direct sum costs points x segments x 2 evaluations; the tree groups
// segments into a binary tree of boxes and, for a group far enough from the
// points, replaces its segments by one expansion: the group's total vortex
// moment a = sum s l and its first moment D = sum s l (x) d about the
// group's centre (s = Gamma / 4 pi, l = B - A, d the segment's midpoint
// from the centre) and its second moments: the Biot-Savart law of the
// segments expanded to second order in d / r and l / r (the error falls
// as theta^3). A group is far when its radius over its distance
// from the points is below theta AND its nearest segment is more than
// `core_clearance` core radii away (the expansion is of the singular law;
// the Vatistas factor differs from 1 by < 0.1% beyond five core radii).
// Everything nearer is summed directly with the Biot-Savart kernel.
//
// Points are taken in boxes of neighbours (sorted along a Morton curve):
// one walk of the tree per box decides near and far for all its points, the
// near segments are summed with the vectorised kernel, the far expansions
// in a loop over the box's points. The walk uses the box together with its
// mirror image, so a segment group and its image are near or far together:
// on the ground the normal velocity of the two cancels to the bit, as in
// the direct sum.
//
// Deterministic: the tree and the boxes depend only on the segments and
// the points; each box's sums run in a fixed order whichever thread takes
// it, and in IEEE single precision without fused multiply-adds, so every
// thread count and instruction set gives the same bits.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "physics/biot_savart.h"

namespace brownout::physics {

struct VortexTreeOptions {
  // Opening angle: node radius / distance below which a node's expansion
  // stands in for its segments. The convergence study (docs/model.md, The
  // tree code; VortexTree.ErrorFallsAsThetaTightens, each point walking the
  // tree alone) puts the default where the worst of 1,200 points near the
  // tip-vortex cores and in the dust is within 1% of the direct sum (0.75%;
  // 1.8% at 0.3), 0.012% RMS.
  double theta = 0.25;
  // Leaf and box sizes set the cost, not the accuracy (theta does): over
  // leaves of 4-32 segments and boxes of 32-64 points the RMS error at
  // 20,000 points around a hovering UH-60M stays within 0.005-0.009%;
  // 8 and 64 were the fastest there.
  size_t leaf_size = 8;          // segments per leaf at most
  double core_clearance = 5.0;   // core radii between a far node's segments and the points
  size_t points_per_box = 64;    // points sharing one walk of the tree
};

// What an evaluation did, for tests and benchmarks.
struct VortexTreeCounts {
  size_t near_pairs = 0;  // point x segment direct evaluations (each with its image)
  size_t far_terms = 0;   // point x node expansions (each with its image)
};

// A node's expansion about its centre c, with the constants of the
// series folded in (docs/model.md, The tree code): at r = p - c,
//   u = (a x r - b) / |r|^3 + ((D r - e) x r - Q r) / |r|^5 + (T[r, r] x r) / |r|^7.
struct VortexExpansion {
  float cx, cy, cz;
  float a[3];   // sum s l, m^3/s
  float b[3];   // sum s l x d, m^4/s
  float d[9];   // 3 sum s l_j d_k, row-major j, k, m^4/s
  float e[3];   // 1.5 sum s (|d|^2 + |l|^2 / 12) l, m^5/s
  float q[9];   // 3 sum s (l x d)_j d_k, m^5/s
  float t[18];  // 7.5 sum s l_j (d_k d_m + l_k l_m / 12), (k, m) as xx 2xy 2xz yy 2yz zz, m^6/s
};

// Buffers a tree evaluation reuses (they keep their capacity from call to
// call): the caller's, one per evaluation running at a time. What they
// hold between calls changes no result.
struct VortexTreeScratch {
  struct Thread {
    PointSet points, u;                                 // a box's points and their sums
    std::vector<std::pair<uint32_t, uint32_t>> near;    // runs of near segments
    std::vector<int32_t> far, stack;                    // far nodes; the walk's stack
    SegmentSet gathered;                                // the near segments, padded
  };
  std::vector<uint64_t> keys, sorting;  // Morton keys of the points; the sort's second buffer
  std::vector<Thread> threads;   // one per thread
};

class VortexTree {
 public:
  // Builds the tree over `segments` (ground-relative, as for the kernel).
  void build(const SegmentSet& segments, const VortexTreeOptions& options);

  // Adds to u the velocity induced at every point by every segment and its
  // image, `threads` threads (0: all cores), in `scratch`'s buffers (if
  // null, its own). Returns what it evaluated.
  VortexTreeCounts add_velocity(const PointSet& points, PointSet& u, unsigned threads,
                                VortexTreeScratch* scratch = nullptr) const;

  size_t segment_count() const { return sorted_.size(); }
  size_t node_count() const { return nodes_.size(); }

 private:
  // A node's geometry; its expansion is expansions_ at the same index.
  struct Node {
    float radius;           // every segment end lies within it of the centre, m
    float core;             // largest core radius among its segments, m
    uint32_t first, count;  // its segments in sorted_
    int32_t left = -1, right = -1;  // children, -1 for a leaf
  };
  struct Moments;  // a node's moments in double while building
  int32_t build_node(const SegmentSet& s, std::vector<uint32_t>& order, uint32_t first, uint32_t count,
                     std::vector<Moments>& moments);

  VortexTreeOptions options_;
  SegmentSet sorted_;  // in leaf order
  std::vector<Node> nodes_;
  std::vector<VortexExpansion> expansions_;  // one per node, packed for the point loop
};

}  // namespace brownout::physics
