#include "render/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/error.h"
#include "render/interrupt_cleanup.h"

namespace brownout::render {

std::filesystem::path temporary_sibling(const std::filesystem::path& path) {
  std::string name = ".";
  name += path.filename().string();
  name += ".tmp";
  name += std::to_string(getpid());
  return path.parent_path() / name;
}

std::optional<TemporaryName> parse_temporary_name(const std::string& file_name) {
  if (file_name.size() < 6 || file_name[0] != '.') return std::nullopt;
  // The last ".tmp" followed by digits: the final name may itself hold ".tmp".
  for (size_t at = file_name.rfind(".tmp"); at != std::string::npos && at > 1;
       at = file_name.rfind(".tmp", at - 1)) {
    size_t end = at + 4;
    while (end < file_name.size() && file_name[end] >= '0' && file_name[end] <= '9') ++end;
    const size_t digits = end - (at + 4);
    if (digits == 0 || digits > 9 || (end < file_name.size() && file_name[end] != '.')) continue;
    return TemporaryName{file_name.substr(1, at - 1), pid_t(std::stol(file_name.substr(at + 4, digits)))};
  }
  return std::nullopt;
}

bool temporary_is_stale(const TemporaryName& temporary) {
  if (temporary.owner == getpid()) return true;
  if (temporary.owner <= 0) return false;
  // EPERM: it runs (as another user); only ESRCH says it is gone.
  return kill(temporary.owner, 0) == -1 && errno == ESRCH;
}

void throw_os_error(const std::filesystem::path& path, const std::string& what, int err) {
  throw SystemError(path.string() + ": " + what + " (" + std::strerror(err) + ")");
}

void sync_parent_folder(const std::filesystem::path& path) {
  const std::filesystem::path parent = path.parent_path().empty() ? "." : path.parent_path();
  const int fd = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0 && err != EINVAL && err != EROFS) throw_os_error(parent, "cannot sync the folder", err);
}

void write_file_atomic(const std::filesystem::path& path, const void* data, size_t size) {
  const std::filesystem::path temp = temporary_sibling(path);
  const ScopedTemporary guard(temp);  // removed on SIGINT/SIGTERM too
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw_os_error(path, "cannot create the file", errno);
  auto fail = [&](const char* what, int err, bool close_fd) {
    if (close_fd) ::close(fd);
    ::unlink(temp.c_str());
    throw_os_error(path, what, err);
  };
  const char* p = static_cast<const char*>(data);
  size_t left = size;
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    // A write that makes no progress (a file-size limit with SIGXFSZ
    // ignored gives EFBIG; a full disk ENOSPC) is the end.
    if (n <= 0) fail("cannot write", n < 0 ? errno : ENOSPC, true);
    p += n;
    left -= size_t(n);
  }
  if (::fsync(fd) != 0) fail("cannot write (sync)", errno, true);
  if (::close(fd) != 0) fail("cannot write (close)", errno, false);
  if (::rename(temp.c_str(), path.c_str()) != 0) fail("cannot rename the finished file into place", errno, false);
  sync_parent_folder(path);
}

}  // namespace brownout::render
