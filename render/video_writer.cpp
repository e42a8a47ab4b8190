#include "render/video_writer.h"

#include <sys/wait.h>

#include <cstdlib>
#include <sstream>
#include <system_error>

#include "physics/error.h"
#include "render/atomic_file.h"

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

namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

VideoWriter::VideoWriter(const std::filesystem::path& path, int width, int height, double fps, int crf)
    : path_(path), width_(width), height_(height) {
  const std::filesystem::path ffmpeg = find_ffmpeg();
  if (ffmpeg.empty())
    throw SystemError("video: the ffmpeg program is not on PATH (install it: apt-get install ffmpeg)");
  // The temporary keeps the .mp4 ending: ffmpeg picks the container by it.
  temp_ = temporary_sibling(path).string() + ".mp4";
  std::ostringstream cmd;
  cmd << quoted(ffmpeg.string()) << " -y -loglevel error -f rawvideo -pix_fmt rgba -s " << width << "x"
      << height << " -framerate " << fps << " -i - -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p -crf "
      << crf << " -r " << fps << " -movflags +faststart " << quoted(temp_.string());
  pipe_ = popen(cmd.str().c_str(), "w");
  if (!pipe_) throw SystemError("video: cannot start ffmpeg");
}

VideoWriter::~VideoWriter() {
  if (pipe_) {
    pclose(pipe_);
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void VideoWriter::write(const Image& frame) {
  if (frame.width != width_ || frame.height != height_) throw SystemError("video: frame size changed");
  if (std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe_) != frame.rgba.size())
    throw SystemError("video: ffmpeg stopped reading frames (" + path_.string() + ")");
  ++frames_;
}

void VideoWriter::finish() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(temp_, ec);
    throw SystemError("video: ffmpeg failed writing " + path_.string());
  }
  std::filesystem::rename(temp_, path_, ec);
  if (ec) throw SystemError("video: cannot rename the finished " + path_.string());
}

}  // namespace brownout::render
