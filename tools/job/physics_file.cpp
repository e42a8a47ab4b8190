#include "tools/job/physics_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <sstream>

#include "common/error.h"
#include "render/atomic_file.h"
#include "render/interrupt_cleanup.h"

namespace brownout::tools {
namespace {

// The layout is the machine's own: every platform the project builds on
// (x86-64, arm64) is little-endian, and the format says so.
static_assert(std::endian::native == std::endian::little, "the physics file is little-endian");

constexpr char kMagic[8] = {'B', 'R', 'W', 'N', 'P', 'H', 'Y', 'S'};
constexpr std::uint32_t kFrameMagic = 0x4d415246;  // "FRAM"
constexpr size_t kHeaderBytes = 48;                 // magic, version, sides, frames, 0, fps, fingerprint, checksum
constexpr size_t kRecordHeaderBytes = 24;           // magic, index, payload size, checksum
constexpr size_t kSideFixedBytes = 19 * 8;          // pose (12 doubles), metrics (6 doubles, a count)
// Position, sigma, count, diameter; colour; id, origin, age; detail amplitude, scale.
constexpr size_t kClusterBytes = 6 * 8 + 3 * 4 + 5 * 8 + 2 * 4;
constexpr int kMaxFrames = 10'000'000;              // the scene format's own limit

// FNV-1a, 64 bits: catches torn and flipped bytes, not tampering.
std::uint64_t fnv1a(const char* data, size_t size, std::uint64_t h = 1469598103934665603ull) {
  for (size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

template <class T>
void append(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

// Reads values in order from a record, failing past its end.
class Cursor {
 public:
  Cursor(const std::string& bytes, const std::string& what) : bytes_(bytes), what_(what) {}
  template <class T>
  T take() {
    if (at_ + sizeof(T) > bytes_.size()) throw InputError(what_ + ": a record is shorter than its contents");
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  size_t left() const { return bytes_.size() - at_; }

 private:
  const std::string& bytes_;
  std::string what_;
  size_t at_ = 0;
};

void put_pose(std::string& out, const physics::AircraftState& s) {
  for (int i = 0; i < 3; ++i) append(out, s.position[i]);
  append(out, s.heading);
  append(out, s.pitch);
  append(out, s.roll);
  for (int i = 0; i < 3; ++i) append(out, s.velocity[i]);
  for (int i = 0; i < 3; ++i) append(out, s.acceleration[i]);
}

void put_metrics(std::string& out, const physics::VisibilityMetrics& m) {
  append(out, m.landing_transmittance);
  append(out, m.horizon_transmittance);
  append(out, m.ground_visible_fraction);
  append(out, m.airborne_mass);
  append(out, m.cloud_height);
  append(out, m.cloud_radius);
  append(out, std::uint64_t(m.cluster_count));
}

physics::AircraftState take_pose(Cursor& c) {
  physics::AircraftState s;
  for (int i = 0; i < 3; ++i) s.position[i] = c.take<double>();
  s.heading = c.take<double>();
  s.pitch = c.take<double>();
  s.roll = c.take<double>();
  for (int i = 0; i < 3; ++i) s.velocity[i] = c.take<double>();
  for (int i = 0; i < 3; ++i) s.acceleration[i] = c.take<double>();
  return s;
}

physics::VisibilityMetrics take_metrics(Cursor& c) {
  physics::VisibilityMetrics m;
  m.landing_transmittance = c.take<double>();
  m.horizon_transmittance = c.take<double>();
  m.ground_visible_fraction = c.take<double>();
  m.airborne_mass = c.take<double>();
  m.cloud_height = c.take<double>();
  m.cloud_radius = c.take<double>();
  m.cluster_count = size_t(c.take<std::uint64_t>());
  return m;
}

}  // namespace

std::uint64_t scene_fingerprint(const std::filesystem::path& scene_file) {
  std::ifstream in(scene_file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string bytes = text.str();
  return fnv1a(bytes.data(), bytes.size());
}

PhysicsFileWriter::PhysicsFileWriter(std::filesystem::path path, const PhysicsFileInfo& info)
    : path_(std::move(path)), temp_(render::temporary_sibling(path_)), info_(info) {
  guard_ = std::make_unique<render::ScopedTemporary>(temp_);  // removed on SIGINT/SIGTERM too
  fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) render::throw_os_error(path_, "cannot create the file", errno);
  std::string header(kMagic, sizeof kMagic);
  append(header, kPhysicsFileVersion);
  append(header, std::uint32_t(info.sides));
  append(header, std::uint32_t(info.frame_count));
  append(header, std::uint32_t(0));
  append(header, info.fps);
  append(header, info.scene_fingerprint);
  append(header, fnv1a(header.data(), header.size()));
  put(header);
}

PhysicsFileWriter::~PhysicsFileWriter() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(temp_.c_str());
  }
}

void PhysicsFileWriter::put(const std::string& bytes) {
  const char* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) render::throw_os_error(path_, "cannot write", n < 0 ? errno : ENOSPC);
    p += n;
    left -= size_t(n);
  }
}

void PhysicsFileWriter::write(const PhysicsFrame& frame) {
  // The fixed part first (time, each side's pose and metrics), so opening a
  // file reads the metrics without the clusters; then each side's clusters.
  std::string payload;
  append(payload, frame.t);
  for (const PhysicsSide& s : frame.sides) {
    put_pose(payload, s.pose);
    put_metrics(payload, s.metrics);
  }
  for (const PhysicsSide& s : frame.sides) {
    append(payload, std::uint64_t(s.clusters.size()));
    for (const physics::Cluster& c : s.clusters) {
      for (int i = 0; i < 3; ++i) append(payload, c.position[i]);
      append(payload, c.sigma);
      append(payload, c.count);
      append(payload, c.diameter);
      for (int i = 0; i < 3; ++i) append(payload, c.color[i]);
      append(payload, c.id);
      for (int i = 0; i < 3; ++i) append(payload, c.origin[i]);
      append(payload, c.age);
      append(payload, c.detail_amplitude);
      append(payload, c.detail_scale);
    }
  }
  std::string record;
  append(record, kFrameMagic);
  append(record, std::uint32_t(written_));
  append(record, std::uint64_t(payload.size()));
  append(record, fnv1a(payload.data(), payload.size()));
  put(record + payload);
  ++written_;
}

void PhysicsFileWriter::finish() {
  if (written_ != info_.frame_count)
    throw std::logic_error("physics file: " + std::to_string(written_) + " of " + std::to_string(info_.frame_count) +
                           " frames written");
  if (::fsync(fd_) != 0) render::throw_os_error(path_, "cannot write (sync)", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    render::throw_os_error(path_, "cannot write (close)", err);
  }
  if (::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    render::throw_os_error(path_, "cannot rename the finished file into place", err);
  }
  render::sync_parent_folder(path_);
}

PhysicsFileReader::PhysicsFileReader(const std::filesystem::path& path) : path_(path) {
  const std::string label = path.string();
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || !std::filesystem::is_regular_file(path, ec))
    throw InputError(label + ": cannot read the physics file (" + (ec ? ec.message() : "not a regular file") + ")");
  in_.open(path, std::ios::binary);
  if (!in_) throw InputError(label + ": cannot open the physics file for reading");
  std::string header(kHeaderBytes, '\0');
  if (size < kHeaderBytes || !in_.read(header.data(), kHeaderBytes) ||
      std::memcmp(header.data(), kMagic, sizeof kMagic) != 0)
    throw InputError(label + ": not a brownout physics file (make one with brownout simulate)");
  Cursor c(header, label);
  for (size_t i = 0; i < sizeof kMagic; ++i) c.take<char>();
  const std::uint32_t version = c.take<std::uint32_t>();
  if (version != kPhysicsFileVersion)
    throw InputError(label + ": physics file version " + std::to_string(version) + "; this program reads version " +
                     std::to_string(kPhysicsFileVersion) + " (simulate the scene again)");
  info_.sides = int(c.take<std::uint32_t>());
  info_.frame_count = int(c.take<std::uint32_t>());
  c.take<std::uint32_t>();
  info_.fps = c.take<double>();
  info_.scene_fingerprint = c.take<std::uint64_t>();
  if (c.take<std::uint64_t>() != fnv1a(header.data(), kHeaderBytes - 8))
    throw InputError(label + ": the physics file's header is corrupt (checksum)");
  if ((info_.sides != 1 && info_.sides != 2) || info_.frame_count < 1 || info_.frame_count > kMaxFrames ||
      !(info_.fps > 0) || !std::isfinite(info_.fps))
    throw InputError(label + ": the physics file's header is corrupt (sides, frames or rate out of range)");

  // Walk the records: each in its place, none cut short, nothing after.
  const size_t fixed = 8 + size_t(info_.sides) * kSideFixedBytes;
  transmittance_.assign(size_t(info_.sides), {});
  std::uintmax_t at = kHeaderBytes;
  std::string record(kRecordHeaderBytes, '\0'), head(fixed, '\0');
  for (int k = 0; k < info_.frame_count; ++k) {
    const std::string where = label + ": frame " + std::to_string(k) + " of " + std::to_string(info_.frame_count);
    if (at + kRecordHeaderBytes > size) throw InputError(where + " is missing (the file is truncated)");
    in_.seekg(std::streamoff(at));
    if (!in_.read(record.data(), kRecordHeaderBytes)) throw InputError(where + ": cannot read it");
    Cursor r(record, where);
    const std::uint32_t magic = r.take<std::uint32_t>(), index = r.take<std::uint32_t>();
    const std::uint64_t payload = r.take<std::uint64_t>();
    if (magic != kFrameMagic || index != std::uint32_t(k)) throw InputError(where + ": the record is corrupt");
    if (payload < fixed) throw InputError(where + ": the record is corrupt (too short)");
    if (payload > size - at - kRecordHeaderBytes) throw InputError(where + " is cut short (the file is truncated)");
    if (!in_.read(head.data(), std::streamsize(fixed))) throw InputError(where + ": cannot read it");
    Cursor h(head, where);
    h.take<double>();
    for (int s = 0; s < info_.sides; ++s) {
      take_pose(h);
      transmittance_[size_t(s)].push_back(take_metrics(h).landing_transmittance);
    }
    offsets_.push_back(at);
    at += kRecordHeaderBytes + payload;
  }
  if (at != size)
    throw InputError(label + ": " + std::to_string(size - at) + " byte(s) after the last frame (not one physics file)");
}

std::string PhysicsFileReader::read_record(int k) {
  const std::string where = path_.string() + ": frame " + std::to_string(k);
  in_.clear();
  in_.seekg(std::streamoff(offsets_[size_t(k)]));
  std::string record(kRecordHeaderBytes, '\0');
  if (!in_.read(record.data(), kRecordHeaderBytes)) throw InputError(where + ": cannot read it");
  Cursor r(record, where);
  r.take<std::uint32_t>();
  r.take<std::uint32_t>();
  const std::uint64_t size = r.take<std::uint64_t>(), checksum = r.take<std::uint64_t>();
  std::string payload(size, '\0');
  if (!in_.read(payload.data(), std::streamsize(size))) throw InputError(where + ": cannot read it");
  if (fnv1a(payload.data(), payload.size()) != checksum)
    throw InputError(where + ": the record is corrupt (checksum); simulate the scene again");
  return payload;
}

void PhysicsFileReader::verify(int first, int last) {
  for (int k = first; k < last; ++k) read_record(k);
}

PhysicsFrame PhysicsFileReader::frame(int k) {
  const std::string payload = read_record(k);
  const std::string where = path_.string() + ": frame " + std::to_string(k);
  Cursor c(payload, where);
  PhysicsFrame f;
  f.t = c.take<double>();
  f.sides.resize(size_t(info_.sides));
  for (PhysicsSide& s : f.sides) {
    s.pose = take_pose(c);
    s.metrics = take_metrics(c);
  }
  for (PhysicsSide& s : f.sides) {
    const std::uint64_t n = c.take<std::uint64_t>();
    if (n > c.left() / kClusterBytes) throw InputError(where + ": the record is corrupt (cluster count)");
    s.clusters.resize(size_t(n));
    for (physics::Cluster& cl : s.clusters) {
      for (int i = 0; i < 3; ++i) cl.position[i] = c.take<double>();
      cl.sigma = c.take<double>();
      cl.count = c.take<double>();
      cl.diameter = c.take<double>();
      for (int i = 0; i < 3; ++i) cl.color[i] = c.take<float>();
      cl.id = c.take<std::uint64_t>();
      for (int i = 0; i < 3; ++i) cl.origin[i] = c.take<double>();
      cl.age = c.take<double>();
      cl.detail_amplitude = c.take<float>();
      cl.detail_scale = c.take<float>();
    }
  }
  if (c.left() != 0) throw InputError(where + ": the record is corrupt (bytes left over)");
  return f;
}

}  // namespace brownout::tools
