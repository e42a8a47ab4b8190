#include "render/video_writer.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "common/error.h"
#include "render/atomic_file.h"

extern char** environ;

namespace brownout::render {

std::filesystem::path find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::filesystem::path candidate = std::filesystem::path(dir) / "ffmpeg";
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  }
  return {};
}

bool mp4_is_complete(const std::filesystem::path& path) {
  // ISO/IEC 14496-12, 4.2: a box is a 32-bit big-endian size (1: a 64-bit
  // size follows the type; 0: to the end of the file) and a 4-byte type.
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const std::uintmax_t file_size = std::filesystem::file_size(path, ec);
  if (!in || ec) return false;
  bool ftyp = false, moov = false;
  std::uintmax_t at = 0;
  while (at < file_size) {
    unsigned char head[16];
    if (file_size - at < 8 || !in.seekg(std::streamoff(at)) || !in.read(reinterpret_cast<char*>(head), 8))
      return false;
    std::uintmax_t size = (std::uintmax_t(head[0]) << 24) | (head[1] << 16) | (head[2] << 8) | head[3];
    const std::string type(reinterpret_cast<char*>(head + 4), 4);
    if (size == 1) {
      if (file_size - at < 16 || !in.read(reinterpret_cast<char*>(head + 8), 8)) return false;
      size = 0;
      for (int i = 8; i < 16; ++i) size = (size << 8) | head[i];
    } else if (size == 0) {
      size = file_size - at;
    }
    if (size < 8 || size > file_size - at) return false;
    ftyp |= type == "ftyp";
    moov |= type == "moov";
    at += size;
  }
  return ftyp && moov;
}

VideoWriter::VideoWriter(const std::filesystem::path& path, int width, int height, double fps, int crf)
    : path_(path), width_(width), height_(height) {
  install_interrupt_cleanup();
  const std::filesystem::path ffmpeg = find_ffmpeg();
  if (ffmpeg.empty())
    throw SystemError("video: the ffmpeg program is not on PATH (install it: apt-get install ffmpeg)");
  // The temporary keeps the .mp4 ending: ffmpeg picks the container by it.
  temp_ = temporary_sibling(path).string() + ".mp4";
  temp_guard_ = std::make_unique<ScopedTemporary>(temp_);
  auto number = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  std::vector<std::string> args = {ffmpeg.string(), "-nostdin", "-y", "-loglevel", "error", "-f", "rawvideo",
                                   "-pix_fmt", "rgba", "-s", std::to_string(width) + "x" + std::to_string(height),
                                   "-framerate", number(fps), "-i", "pipe:0", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                   "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", std::to_string(crf),
                                   "-r", number(fps), "-movflags", "+faststart", temp_.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int in[2], err[2];
  if (::pipe2(in, O_CLOEXEC) != 0) throw_os_error(path_, "video: cannot make a pipe to ffmpeg", errno);
  if (::pipe2(err, O_CLOEXEC) != 0) {
    const int e = errno;
    ::close(in[0]);
    ::close(in[1]);
    throw_os_error(path_, "video: cannot make a pipe from ffmpeg", e);
  }
  // ffmpeg's side of its stderr never blocks: should it print more than a
  // pipe holds while we wait to write a frame, the excess is lost rather
  // than both programs waiting on each other.
  ::fcntl(err[1], F_SETFL, ::fcntl(err[1], F_GETFL) | O_NONBLOCK);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in[0]);
  ::close(err[1]);
  input_ = in[1];
  messages_ = err[0];
  if (rc != 0) {
    pid_ = -1;
    ::close(input_);
    ::close(messages_);
    input_ = messages_ = -1;
    throw_os_error(path_, "video: cannot start ffmpeg", rc);
  }
}

VideoWriter::~VideoWriter() {
  if (pid_ > 0) wait_ffmpeg();
  if (messages_ >= 0) ::close(messages_);
  std::error_code ec;
  if (!temp_.empty()) std::filesystem::remove(temp_, ec);
}

int VideoWriter::wait_ffmpeg() {
  if (input_ >= 0) ::close(input_);
  input_ = -1;
  int status = -1;
  while (pid_ > 0 && ::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return status;
}

std::string VideoWriter::ffmpeg_message() {
  std::string text;
  if (messages_ >= 0) {
    char buf[4096];
    for (ssize_t n; (n = ::read(messages_, buf, sizeof buf)) != 0;) {
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) break;
      text.append(buf, size_t(n));
    }
  }
  std::istringstream lines(text);
  std::string line, last;
  while (std::getline(lines, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  while (!last.empty() && (last.back() == '\r' || last.back() == ' ')) last.pop_back();
  if (last.size() > 300) last = last.substr(0, 300) + "...";
  return last;
}

void VideoWriter::fail(const std::string& what) {
  std::string text = "video: " + path_.string() + ": " + what;
  if (pid_ > 0) {
    const int s = wait_ffmpeg();
    if (s != -1 && WIFEXITED(s)) text += " (ffmpeg exit status " + std::to_string(WEXITSTATUS(s)) + ")";
    else if (s != -1 && WIFSIGNALED(s)) text += " (ffmpeg killed by signal " + std::to_string(WTERMSIG(s)) + ")";
  }
  if (const std::string message = ffmpeg_message(); !message.empty()) text += ": ffmpeg: " + message;
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
  throw SystemError(text);
}

void VideoWriter::write(const Image& frame) {
  if (frame.width != width_ || frame.height != height_) fail("frame size changed");
  if (input_ < 0) fail("the video is already finished");
  const char* p = reinterpret_cast<const char*>(frame.rgba.data());
  size_t left = frame.rgba.size();
  while (left > 0) {
    const ssize_t n = ::write(input_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(std::string("ffmpeg stopped reading frames (") + std::strerror(n < 0 ? errno : EPIPE) + ")");
    p += n;
    left -= size_t(n);
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (pid_ <= 0) fail("the video is already finished");
  const int status = wait_ffmpeg();
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string text = "ffmpeg failed";
    if (status != -1 && WIFEXITED(status)) text += " (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
    else if (status != -1 && WIFSIGNALED(status)) text += " (killed by signal " + std::to_string(WTERMSIG(status)) + ")";
    fail(text);
  }
  // ffmpeg's exit status alone is not trusted: a file cut short by a full
  // disk has no index (moov) and does not play.
  if (!mp4_is_complete(temp_)) fail("ffmpeg wrote an incomplete MP4");
  const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    fail(std::string("cannot write (sync: ") + std::strerror(err) + ")");
  }
  ::close(fd);
  if (::rename(temp_.c_str(), path_.c_str()) != 0)
    fail(std::string("cannot rename the finished video into place (") + std::strerror(errno) + ")");
  temp_.clear();
  sync_parent_folder(path_);
}

}  // namespace brownout::render
