// The PNG writer thread: every queued frame is on disk, complete, after
// finish(); a failed write is reported, not swallowed.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "common/error.h"
#include "render/png_writer.h"
#include "tools/job/png_write_queue.h"

namespace brownout::tools {
namespace {

namespace fs = std::filesystem;

render::Image gradient(int w, int h, int seed) {
  render::Image image{w, h, std::vector<std::uint8_t>(size_t(w) * h * 4)};
  for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = std::uint8_t((i * 7 + seed) % 251);
  return image;
}

fs::path frame_name(int k) {
  char name[32];
  std::snprintf(name, sizeof name, "f%d.png", k);
  return name;
}

fs::path fresh_dir(const char* name) {
  const fs::path dir = fs::path(BROWNOUT_TEST_BINARY_DIR) / "png_write_queue" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(PngWriteQueue, EveryQueuedFrameIsWrittenLosslessly) {
  const fs::path dir = fresh_dir("all");
  {
    PngWriteQueue queue(2);
    for (int k = 0; k < 6; ++k) queue.push(dir / frame_name(k), gradient(37, 21, k));
    queue.finish();
  }
  for (int k = 0; k < 6; ++k) {
    const render::Image back = render::read_png(dir / frame_name(k));
    EXPECT_EQ(back.rgba, gradient(37, 21, k).rgba) << k;
  }
}

TEST(PngWriteQueue, AFailedWriteIsRethrown) {
  const fs::path dir = fresh_dir("fail");
  PngWriteQueue queue(1);
  queue.push(dir / "missing_folder" / "f.png", gradient(8, 8, 0));
  EXPECT_THROW(
      {
        // The error surfaces at the next push or, at the latest, at finish().
        queue.push(dir / "g.png", gradient(8, 8, 1));
        queue.finish();
      },
      SystemError);
}

}  // namespace
}  // namespace brownout::tools
