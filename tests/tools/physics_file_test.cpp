// The stored physics (brownout simulate, render --physics): frames drawn
// from it are bit-identical to frames drawn from the simulation, on one
// process or split over MPI ranks, and a file that is truncated, corrupt,
// of another version or another scene's is refused with exit 2 before any
// output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_program.h"
#include "tools/job/physics_file.h"

namespace brownout {
namespace {

namespace fs = std::filesystem;
using testing::run_brownout;

fs::path fresh_dir(const std::string& name) { return testing::fresh_dir("physics-file-out", name); }

// Frames a and b hold the same PNG files, byte for byte (at least one).
void expect_same_frames(const fs::path& a, const fs::path& b) {
  int compared = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    const fs::path other = b / e.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(testing::file_bytes(e.path()), testing::file_bytes(other)) << e.path().filename();
    ++compared;
  }
  EXPECT_GT(compared, 0);
  EXPECT_EQ(compared, std::distance(fs::directory_iterator(b), fs::directory_iterator()));
}

// flight_small's physics, simulated into a folder of the test's own (ctest
// runs tests in parallel).
fs::path small_physics(const std::string& test) {
  const fs::path dir = fresh_dir("small-" + test);
  fs::create_directories(dir);
  const auto r = run_brownout("simulate tests/data/flight_small.yaml --quiet --out " + (dir / "p.bin").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir / "p.bin";
}

TEST(PhysicsFile, ValuesRoundTripExactly) {
  const fs::path dir = fresh_dir("values");
  fs::create_directories(dir);
  tools::PhysicsFrame frame;
  frame.t = 1.0 / 3.0;
  tools::PhysicsSide side;
  side.pose.position = {1.0 / 7.0, -2e5, 3.25};
  side.pose.heading = -0.1;
  side.pose.velocity = {1e-300, 0, -4};
  side.metrics.landing_transmittance = 0.123456789012345;
  side.metrics.cluster_count = 2;
  side.metrics.cloud_radius = 17.5;
  physics::Cluster c;
  c.position = {0.1, 0.2, 0.3};
  c.sigma = 2.0 / 3.0;
  c.count = 1e12;
  c.color = {0.1f, 0.2f, 0.3f};
  c.id = 0xFEDCBA9876543210ull;
  c.origin = {-7.5, 1.0 / 3.0, 0.25};
  c.age = 12.0 / 7.0;
  c.detail_amplitude = 0.35f;
  c.detail_scale = 0.7f;
  side.clusters = {c, c};
  side.clusters[1].diameter = 5e-5;
  frame.sides = {side};
  {
    tools::PhysicsFileWriter w(dir / "v.bin", {42, 2, 30.0, 1});
    w.write(frame);
    frame.t = 2.0 / 3.0;
    w.write(frame);
    w.finish();
  }
  tools::PhysicsFileReader r(dir / "v.bin");
  EXPECT_EQ(r.info().scene_fingerprint, 42u);
  EXPECT_EQ(r.info().frame_count, 2);
  const tools::PhysicsFrame back = r.frame(1);
  EXPECT_EQ(back.t, 2.0 / 3.0);
  ASSERT_EQ(back.sides.size(), 1u);
  const tools::PhysicsSide& s = back.sides[0];
  EXPECT_EQ(s.pose.position, side.pose.position);
  EXPECT_EQ(s.pose.heading, side.pose.heading);
  EXPECT_EQ(s.pose.velocity, side.pose.velocity);
  EXPECT_EQ(s.metrics.landing_transmittance, side.metrics.landing_transmittance);
  EXPECT_EQ(s.metrics.cluster_count, 2u);
  EXPECT_EQ(s.metrics.cloud_radius, 17.5);
  ASSERT_EQ(s.clusters.size(), 2u);
  EXPECT_EQ(s.clusters[0].position, c.position);
  EXPECT_EQ(s.clusters[0].sigma, c.sigma);
  EXPECT_EQ(s.clusters[0].count, c.count);
  EXPECT_EQ(s.clusters[0].color, c.color);
  EXPECT_EQ(s.clusters[0].id, c.id);
  EXPECT_EQ(s.clusters[0].origin, c.origin);
  EXPECT_EQ(s.clusters[0].age, c.age);
  EXPECT_EQ(s.clusters[0].detail_amplitude, c.detail_amplitude);
  EXPECT_EQ(s.clusters[0].detail_scale, c.detail_scale);
  EXPECT_EQ(s.clusters[1].diameter, 5e-5);
  EXPECT_EQ(r.landing_transmittance(0), (std::vector<double>{0.123456789012345, 0.123456789012345}));
}

TEST(PhysicsFile, FramesFromTheFileAreBitIdenticalToADirectRender) {
  const fs::path direct = fresh_dir("direct"), stored = fresh_dir("stored");
  ASSERT_EQ(run_brownout("render tests/data/flight_small.yaml --quiet --frames 40:60 --out " + direct.string()).exit_code, 0);
  const auto r = run_brownout("render tests/data/flight_small.yaml --quiet --frames 40:60 --physics " +
                              small_physics("direct").string() + " --out " + stored.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_frames(direct, stored);
}

TEST(PhysicsFile, ComparisonAndOverlayFromTheFileAreBitIdentical) {
  // Both sides' clusters, the overlay's metrics and the strip's history of
  // every frame before come from the file.
  const fs::path dir = fresh_dir("compare"), direct = dir / "direct", stored = dir / "stored";
  fs::create_directories(dir);
  ASSERT_EQ(run_brownout("simulate tests/data/compare_tiny.yaml --quiet --out " + (dir / "c.bin").string()).exit_code, 0);
  tools::PhysicsFileReader file(dir / "c.bin");
  ASSERT_EQ(file.info().sides, 2);
  const tools::PhysicsFrame last = file.frame(file.info().frame_count - 1);
  EXPECT_GT(last.sides[0].clusters.size(), 0u);
  EXPECT_GT(last.sides[1].clusters.size(), 0u);
  ASSERT_EQ(run_brownout("render tests/data/compare_tiny.yaml --quiet --out " + direct.string()).exit_code, 0);
  ASSERT_EQ(run_brownout("render tests/data/compare_tiny.yaml --quiet --frames 6:12 --physics " +
                         (dir / "c.bin").string() + " --out " + stored.string()).exit_code, 0);
  for (int k = 0; k < 6; ++k) fs::remove(direct / ("frame_00000" + std::to_string(k) + ".png"));
  expect_same_frames(direct, stored);
}

TEST(PhysicsFile, ResumeDrawsTheMissingFramesFromTheFile) {
  const fs::path out = fresh_dir("resume");
  const std::string args = "render tests/data/flight_small.yaml --frames 50:60 --physics " + small_physics("resume").string() + " --out " + out.string();
  ASSERT_EQ(run_brownout(args + " --quiet").exit_code, 0);
  const std::string kept = testing::file_bytes(out / "frame_000055.png");
  fs::remove(out / "frame_000055.png");
  const auto r = run_brownout(args + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("kept 9 complete frame(s)"), std::string::npos) << r.output;
  EXPECT_EQ(testing::file_bytes(out / "frame_000055.png"), kept);
}

TEST(PhysicsFile, MpiRanksSplitTheFramesAndDrawTheSame) {
  if (testing::run_command("command -v mpirun >/dev/null 2>&1").exit_code != 0)
    GTEST_SKIP() << "mpirun is not installed (tools/setup.sh installs Open MPI)";
  const fs::path one = fresh_dir("one"), two = fresh_dir("two");
  const std::string scene_and_file = "render tests/data/flight_small.yaml --frames 30:42 --physics " + small_physics("mpi").string();
  ASSERT_EQ(run_brownout(scene_and_file + " --quiet --out " + one.string()).exit_code, 0);
  // Open MPI's own allocations at exit are not ours to report under ASan;
  // a launcher that hangs (no usable network, say) fails within minutes.
  const auto r = testing::run_in_source_dir("ASAN_OPTIONS=detect_leaks=0 timeout 300 mpirun --allow-run-as-root -np 2 --oversubscribe '" BROWNOUT_PROGRAM "' " +
                                            scene_and_file + " --out " + two.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rendered 12 frame(s)"), std::string::npos) << r.output;
  expect_same_frames(one, two);
}

TEST(PhysicsFile, TruncatedCorruptForeignAndOtherScenesFilesAreRefused) {
  const fs::path dir = fresh_dir("bad");
  fs::create_directories(dir);
  const std::string good = testing::file_bytes(small_physics("bad"));
  auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return (dir / name).string();
  };
  std::string corrupt = good, version = good;
  corrupt[corrupt.size() - 100] ^= 0x20;  // a cluster of the last frame
  version[8] = 9;
  ASSERT_EQ(run_brownout("simulate tests/data/sweep_base.yaml --quiet --out " + (dir / "other.bin").string()).exit_code, 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {write("truncated.bin", good.substr(0, good.size() / 2)), "truncated"},
      {write("cut_header.bin", good.substr(0, 20)), "not a brownout physics file"},
      {write("corrupt.bin", corrupt), "corrupt (checksum)"},
      {write("version.bin", version), "version 9"},
      {write("longer.bin", good + "x"), "after the last frame"},
      {"tests/data/quad.obj", "not a brownout physics file"},
      {(dir / "other.bin").string(), "another scene"},
  };
  for (const auto& [file, message] : cases) {
    const fs::path out = dir / "out";
    fs::remove_all(out);
    const auto r = run_brownout("render tests/data/flight_small.yaml --quiet --physics " + file + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << file << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << file << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << file;
  }
}

}  // namespace
}  // namespace brownout
