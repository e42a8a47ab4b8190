#include "tools/job/png_write_queue.h"

#include <chrono>

#include "render/png_writer.h"

namespace brownout::tools {

PngWriteQueue::PngWriteQueue(size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {
  thread_ = std::thread([this] { run(); });
}

PngWriteQueue::~PngWriteQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void PngWriteQueue::rethrow_locked() {
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void PngWriteQueue::push(const std::filesystem::path& path, render::Image image) {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return jobs_.size() < capacity_ || error_; });
  wait_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rethrow_locked();
  jobs_.push_back({path, std::move(image)});
  lock.unlock();
  changed_.notify_all();
}

void PngWriteQueue::finish() {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return (jobs_.empty() && !busy_) || error_; });
  wait_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rethrow_locked();
}

double PngWriteQueue::encode_seconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return encode_seconds_;
}

void PngWriteQueue::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return !jobs_.empty() || stop_; });
    if (jobs_.empty()) return;  // stopping, nothing left
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    busy_ = true;
    lock.unlock();
    changed_.notify_all();
    const auto t0 = std::chrono::steady_clock::now();
    std::exception_ptr failed;
    try {
      render::write_png_atomic(job.path, job.image);
    } catch (...) {
      failed = std::current_exception();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    lock.lock();
    encode_seconds_ += seconds;
    busy_ = false;
    if (failed) {
      // The first error stands; nothing queued after it is written, so no
      // frame past a failed one is left behind as if the run had gone on.
      if (!error_) error_ = failed;
      jobs_.clear();
    }
    changed_.notify_all();
  }
}

}  // namespace brownout::tools
