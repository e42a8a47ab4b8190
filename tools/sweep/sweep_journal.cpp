#include "tools/sweep/sweep_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "render/atomic_file.h"

namespace brownout::tools {
namespace {

std::string header_line(std::uint64_t fingerprint, size_t case_count) {
  char text[96];
  std::snprintf(text, sizeof text, "brownout sweep journal 1 %016" PRIx64 " %zu\n", fingerprint, case_count);
  return text;
}

// write(2) until done; SystemError naming the journal otherwise.
void write_all(int fd, const std::filesystem::path& path, const std::string& text) {
  const char* p = text.data();
  size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) render::throw_os_error(path, "cannot write", n < 0 ? errno : ENOSPC);
    p += n;
    left -= size_t(n);
  }
  if (::fsync(fd) != 0) render::throw_os_error(path, "cannot write (sync)", errno);
}

}  // namespace

std::filesystem::path SweepJournal::beside(const std::filesystem::path& csv) {
  std::filesystem::path p = csv;
  p += ".journal";
  return p;
}

SweepJournal::SweepJournal(std::filesystem::path path, std::uint64_t fingerprint, size_t case_count, bool resume)
    : path_(std::move(path)) {
  const std::string header = header_line(fingerprint, case_count);
  std::error_code ec;
  const bool exists = std::filesystem::exists(path_, ec);
  if (resume && exists) {
    std::ifstream in(path_, std::ios::binary);
    std::ostringstream all;
    all << in.rdbuf();
    const std::string text = all.str();
    const std::string label = "--resume: " + path_.string();
    if (text.compare(0, 23, "brownout sweep journal ") != 0)
      throw InputError(label + ": not a sweep journal; remove it or run without --resume");
    if (text.compare(0, header.size(), header) != 0)
      throw InputError(label + ": belongs to another sweep (the sweep or its scene changed since); "
                       "run without --resume to start over");
    // Each complete line is "CASE ROW"; a last line without its newline was
    // being written when the run stopped, and that case runs again.
    size_t at = header.size(), line_number = 2;
    for (size_t end; (end = text.find('\n', at)) != std::string::npos; at = end + 1, ++line_number) {
      const std::string line = text.substr(at, end - at);
      size_t index = 0;
      const auto [p, e] = std::from_chars(line.data(), line.data() + line.size(), index);
      if (e != std::errc() || p == line.data() + line.size() || *p != ' ' || index >= case_count)
        throw InputError(label + ":" + std::to_string(line_number) + ": not a journal line; remove the journal "
                         "or run without --resume");
      finished_[index] = line.substr(size_t(p - line.data()) + 1);
    }
    // The partial line is cut off, so later lines start on their own.
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) render::throw_os_error(path_, "cannot open the journal", errno);
    if (::ftruncate(fd_, off_t(at)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0) {
      const int err = errno;
      ::close(fd_);
      render::throw_os_error(path_, "cannot write", err);
    }
    return;
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) render::throw_os_error(path_, "cannot create the journal", errno);
  try {
    write_all(fd_, path_, header);
    render::sync_parent_folder(path_);
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

SweepJournal::~SweepJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void SweepJournal::append(size_t index, const std::string& row) {
  const std::lock_guard<std::mutex> lock(mutex_);
  write_all(fd_, path_, std::to_string(index) + " " + row + "\n");
}

void SweepJournal::remove() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ >= 0 && ::close(fd_) != 0) {
    fd_ = -1;
    render::throw_os_error(path_, "cannot write (close)", errno);
  }
  fd_ = -1;
  if (::unlink(path_.c_str()) != 0 && errno != ENOENT) render::throw_os_error(path_, "cannot remove the journal", errno);
}

}  // namespace brownout::tools
