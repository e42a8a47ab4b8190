#include "physics/biot_savart.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace brownout::physics {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(BiotSavart, StraightSegmentMatchesClosedForm) {
  // Segment on the z axis from -1 to 3, point at distance h on x:
  // |v| = Gamma / (4 pi h) (cos theta1 - cos theta2), along +y (right hand).
  const double gamma = 7.0, h = 0.8;
  const Eigen::Vector3d a(0, 0, -1), b(0, 0, 3), p(h, 0, 0);
  const double cos1 = 1.0 / std::hypot(1.0, h), cos2 = -3.0 / std::hypot(3.0, h);
  const double expected = gamma / (4 * kPi * h) * (cos1 - cos2);
  // A core far smaller than h: the Vatistas factor is 1 - O((rc/h)^4).
  const Eigen::Vector3d v = segment_velocity(a, b, gamma, 1e-4, p);
  EXPECT_NEAR(v.y() / expected, 1.0, 1e-9);
  EXPECT_NEAR(v.x(), 0.0, 1e-12);
  EXPECT_NEAR(v.z(), 0.0, 1e-12);
}

TEST(BiotSavart, VatistasCoreIsFiniteAndMatchesItsProfile) {
  // Long segment: nearly a 2-D vortex, V(h) = Gamma/(2 pi) h / sqrt(rc^4 + h^4).
  const double gamma = 10.0, rc = 0.3;
  for (double h : {0.0, 0.05, 0.3, 1.0}) {
    const Eigen::Vector3d v =
        segment_velocity({0, 0, -1e4}, {0, 0, 1e4}, gamma, rc, Eigen::Vector3d(h, 0, 0));
    const double expected = gamma / (2 * kPi) * h / std::sqrt(rc * rc * rc * rc + h * h * h * h);
    EXPECT_NEAR(v.y(), expected, 1e-6 * std::max(1.0, expected)) << "h = " << h;
  }
}

// Ring of radius a in the plane z = 0, counter-clockwise about +z, as
// `sides` straight segments.
Eigen::Vector3d ring_velocity(double a, double gamma, int sides, const Eigen::Vector3d& p) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int k = 0; k < sides; ++k) {
    const double t0 = 2 * kPi * k / sides, t1 = 2 * kPi * (k + 1) / sides;
    v += segment_velocity({a * std::cos(t0), a * std::sin(t0), 0},
                          {a * std::cos(t1), a * std::sin(t1), 0}, gamma, 1e-6, p);
  }
  return v;
}

TEST(BiotSavart, RingMatchesClosedFormOnAndOffAxis) {
  // 4000 sides: the polygon's error is ~ (pi/N)^2 / 3 = 2e-7.
  const double a = 2.0, gamma = 5.0;
  const int sides = 4000;
  // On the axis: w = Gamma a^2 / (2 (a^2 + z^2)^1.5).
  for (double z : {0.0, 0.7, 3.0}) {
    const Eigen::Vector3d v = ring_velocity(a, gamma, sides, {0, 0, z});
    EXPECT_NEAR(v.z() / (gamma * a * a / (2 * std::pow(a * a + z * z, 1.5))), 1.0, 1e-6);
  }
  // Off the axis, with complete elliptic integrals K(k), E(k):
  // u_z = Gamma/(2 pi) / sqrt((a+r)^2+z^2) [K + (a^2-r^2-z^2)/((a-r)^2+z^2) E]
  // u_r = Gamma/(2 pi) z / (r sqrt((a+r)^2+z^2)) [-K + (a^2+r^2+z^2)/((a-r)^2+z^2) E]
  const double r = 1.1, z = 0.6;
  const double q = (a + r) * (a + r) + z * z, d = (a - r) * (a - r) + z * z;
  const double k = std::sqrt(4 * a * r / q);
  const double K = std::comp_ellint_1(k), E = std::comp_ellint_2(k);
  const double uz = gamma / (2 * kPi) / std::sqrt(q) * (K + (a * a - r * r - z * z) / d * E);
  const double ur = gamma / (2 * kPi) * z / (r * std::sqrt(q)) * (-K + (a * a + r * r + z * z) / d * E);
  const Eigen::Vector3d v = ring_velocity(a, gamma, sides, {r, 0, z});
  EXPECT_NEAR(v.z() / uz, 1.0, 1e-6);
  EXPECT_NEAR(v.x() / ur, 1.0, 1e-6);
}

TEST(BiotSavart, FloatKernelWithImagesMatchesDoubleReference) {
  // Pseudo-random segments above the ground and points around them.
  auto u01 = [](int i) { return std::fmod(std::sin(i * 12.9898) * 43758.5453, 1.0) * 0.5 + 0.5; };
  SegmentSet segments;
  std::vector<std::array<Eigen::Vector3d, 2>> ends;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d a(10 * u01(6 * i), 10 * u01(6 * i + 1), 0.1 + 5 * u01(6 * i + 2));
    const Eigen::Vector3d b = a + Eigen::Vector3d(u01(6 * i + 3), u01(6 * i + 4), u01(6 * i + 5)) - Eigen::Vector3d(0.5, 0.5, 0.5);
    segments.add(a, b, 3.0, 0.2);
    ends.push_back({a, b});
  }
  PointSet points, u;
  const int n = 64;
  points.resize(n);
  u.resize(n);
  for (int k = 0; k < n; ++k) {
    points.x[k] = float(10 * u01(1000 + 3 * k));
    points.y[k] = float(10 * u01(1001 + 3 * k));
    points.z[k] = float(5 * u01(1002 + 3 * k));
    u.x[k] = u.y[k] = u.z[k] = 0;
  }
  add_induced_velocity(segments, true, points, 0, n, u);
  double worst = 0, scale = 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d p(points.x[k], points.y[k], points.z[k]);
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    for (const auto& e : ends) {
      const Eigen::Vector3d ma(e[0].x(), e[0].y(), -e[0].z()), mb(e[1].x(), e[1].y(), -e[1].z());
      expected += segment_velocity(e[0], e[1], 3.0, 0.2, p) - segment_velocity(ma, mb, 3.0, 0.2, p);
    }
    worst = std::max(worst, (Eigen::Vector3d(u.x[k], u.y[k], u.z[k]) - expected).norm());
    scale = std::max(scale, expected.norm());
  }
  // Float arithmetic over 600 terms: about 1e-6 of the largest velocity.
  EXPECT_LT(worst, 1e-5 * scale) << "kernel: " << induced_velocity_isa();
}

TEST(BiotSavart, EveryInstructionSetGivesBitIdenticalVelocities) {
  // 1,000 + 7 segments (a ragged tail for the lanes) about a ring, points
  // around and on the ground; the dispatched kernel (AVX-512, AVX2 or SSE2
  // here) against the plain scalar sum in the same lane order.
  SegmentSet s;
  std::uint32_t seed = 7;
  auto next = [&seed] { seed = seed * 1664525u + 1013904223u; return double(seed) / 4294967296.0 - 0.5; };
  for (int i = 0; i < 1007; ++i) {
    const Eigen::Vector3d a(8 * next(), 8 * next(), 4 + 3 * next());
    s.add(a, a + Eigen::Vector3d(next(), next(), next()), 200 * next(), 0.2);
  }
  PointSet points, fast, slow;
  for (int i = 0; i < 64; ++i) {
    points.x.push_back(float(10 * next()));
    points.y.push_back(float(10 * next()));
    points.z.push_back(i % 4 ? float(5 + 5 * next()) : 0.0f);
  }
  for (bool images : {false, true}) {
    fast = PointSet();
    slow = PointSet();
    fast.resize(points.size());
    slow.resize(points.size());
    add_induced_velocity(s, images, points, 0, points.size(), fast);
    add_induced_velocity_scalar(s, images, points, 0, points.size(), slow);
    for (size_t p = 0; p < points.size(); ++p) {
      EXPECT_EQ(fast.x[p], slow.x[p]) << p << " images " << images << " (" << induced_velocity_isa() << ")";
      EXPECT_EQ(fast.y[p], slow.y[p]) << p;
      EXPECT_EQ(fast.z[p], slow.z[p]) << p;
    }
  }
}

TEST(BiotSavart, ImagesCancelNormalVelocityOnTheGroundExactly) {
  SegmentSet segments;
  segments.add({0, 0, 1}, {1, 0.5, 2}, 4.0, 0.1);
  segments.add({1, 0.5, 2}, {-1, 2, 0.3}, -2.0, 0.1);
  PointSet points, u;
  points.resize(3);
  u.resize(3);
  for (int k = 0; k < 3; ++k) {
    points.x[k] = 0.3f * k;
    points.y[k] = 0.7f * k - 0.2f;
    points.z[k] = 0.0f;
    u.x[k] = u.y[k] = u.z[k] = 0.0f;
  }
  add_induced_velocity(segments, true, points, 0, 3, u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(u.z[k], 0.0f);
    EXPECT_NE(u.x[k], 0.0f);  // tangential flow doubles instead
  }
}

}  // namespace
}  // namespace brownout::physics
