#pragma once
// PNG encoding on a writer thread, so that it overlaps the next frame's
// physics and rendering (2 cores: one encodes while llvmpipe and the
// physics use the other). The queue is bounded: the renderer waits when
// the writer is behind, so memory stays at a few frames.

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "render/image.h"

namespace brownout::tools {

class PngWriteQueue {
 public:
  explicit PngWriteQueue(size_t capacity = 2);
  // Joins the thread; a write error not yet reported by finish() is dropped
  // (the caller is already unwinding).
  ~PngWriteQueue();
  PngWriteQueue(const PngWriteQueue&) = delete;
  PngWriteQueue& operator=(const PngWriteQueue&) = delete;

  // Queues `image` for render::write_png_atomic(path, image); waits while
  // the queue is full. Rethrows the error of an earlier write, if any.
  void push(const std::filesystem::path& path, render::Image image);
  // Waits until every queued image is written; rethrows the first error.
  void finish();
  // Seconds the writer spent encoding, and the caller waiting in push().
  double encode_seconds() const;
  double wait_seconds() const { return wait_seconds_; }

 private:
  void run();
  void rethrow_locked();

  struct Job {
    std::filesystem::path path;
    render::Image image;
  };
  const size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;
  bool busy_ = false, stop_ = false;
  std::exception_ptr error_;
  double encode_seconds_ = 0, wait_seconds_ = 0;
  std::thread thread_;
};

}  // namespace brownout::tools
