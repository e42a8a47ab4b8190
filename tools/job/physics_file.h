#pragma once
// A flight's physics stored frame by frame (docs/physics-file.md): what the
// renderer reads of the simulation at each output frame — the aircraft's
// pose, the visibility metrics and the dust clusters, for each side of a
// comparison — so frames render in any order, on any rank, without
// re-simulating. One versioned binary file: a header naming the scene it
// was simulated from, then one record a frame, each with its checksum.
// Values are stored as the simulation holds them (doubles, the colours'
// floats), little-endian, so a frame drawn from the file is bit-identical
// to one drawn straight from the simulation.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "physics/aircraft_state.h"
#include "physics/cluster.h"
#include "physics/visibility.h"

namespace brownout::render {
class ScopedTemporary;
}

namespace brownout::tools {

inline constexpr std::uint32_t kPhysicsFileVersion = 2;  // 2: clusters carry id, origin, age and detail

// One aircraft's physics at one frame.
struct PhysicsSide {
  physics::AircraftState pose;
  physics::VisibilityMetrics metrics;
  std::vector<physics::Cluster> clusters;  // the simulation's render clusters
};

struct PhysicsFrame {
  double t = 0;                    // k / fps, s
  std::vector<PhysicsSide> sides;  // one, or two when comparing
};

// What the header says: the file belongs to the scene it names.
struct PhysicsFileInfo {
  std::uint64_t scene_fingerprint = 0;  // hash of the scene file's text
  int frame_count = 0;
  double fps = 0;
  int sides = 1;
};

// The fingerprint a scene file's text gives (FNV-1a, 64 bits).
std::uint64_t scene_fingerprint(const std::filesystem::path& scene_file);

// Writes a physics file through a temporary sibling; every write checked
// (SystemError naming the path). The file appears under its name only
// when finish() has written every frame.
class PhysicsFileWriter {
 public:
  PhysicsFileWriter(std::filesystem::path path, const PhysicsFileInfo& info);
  ~PhysicsFileWriter();  // an unfinished file's temporary is removed
  void write(const PhysicsFrame& frame);  // frames 0, 1, ... in order
  void finish();

 private:
  void put(const std::string& bytes);
  std::filesystem::path path_, temp_;
  std::unique_ptr<render::ScopedTemporary> guard_;
  PhysicsFileInfo info_;
  int fd_ = -1;
  int written_ = 0;
};

// Reads a physics file. Opening checks the header and walks the records:
// a file that is not one (foreign), of another version, truncated, with
// a frame out of place or bytes after the last is an InputError naming the
// file (exit 2), before any frame is drawn.
class PhysicsFileReader {
 public:
  explicit PhysicsFileReader(const std::filesystem::path& path);
  const PhysicsFileInfo& info() const { return info_; }
  // Verifies the checksums of frames [first, last): InputError at the
  // first that does not match.
  void verify(int first, int last);
  // Frame k (checksum verified).
  PhysicsFrame frame(int k);
  // The landing transmittance of side `side` at every frame (a comparison's
  // strip draws its history), read when the file was opened.
  const std::vector<double>& landing_transmittance(int side) const { return transmittance_[size_t(side)]; }

 private:
  std::string read_record(int k);
  std::filesystem::path path_;
  std::ifstream in_;
  PhysicsFileInfo info_;
  std::vector<std::uint64_t> offsets_;  // each frame's record
  std::vector<std::vector<double>> transmittance_;
};

}  // namespace brownout::tools
