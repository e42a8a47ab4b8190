#pragma once
// MP4 output through the ffmpeg program (DESIGN.md, Rendering): raw RGBA
// frames on a pipe, H.264 (libx264), yuv420p, crf 18, +faststart; odd sizes
// are padded by one pixel (yuv420p needs even dimensions). The file is
// written under a temporary name and renamed when ffmpeg has finished.

#include <cstdio>
#include <filesystem>
#include <string>

#include "render/image.h"

namespace brownout::render {

// The ffmpeg program on PATH, or empty.
std::filesystem::path find_ffmpeg();

class VideoWriter {
 public:
  // Starts ffmpeg; throws SystemError if it cannot.
  VideoWriter(const std::filesystem::path& path, int width, int height, double fps, int crf = 18);
  ~VideoWriter();  // an unfinished video is discarded
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const Image& frame);
  // Waits for ffmpeg and renames the file into place; throws on failure.
  void finish();
  int frames() const { return frames_; }

 private:
  std::filesystem::path path_, temp_;
  int width_, height_, frames_ = 0;
  FILE* pipe_ = nullptr;
};

}  // namespace brownout::render
