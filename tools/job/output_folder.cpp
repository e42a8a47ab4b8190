#include "tools/job/output_folder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "common/error.h"
#include "render/atomic_file.h"
#include "render/interrupt_cleanup.h"

namespace brownout::tools {

void prepare_output_folder(const std::filesystem::path& folder, const char* option) {
  const std::string label = std::string("command line: ") + option + ": " + folder.string();
  std::error_code ec;
  if (std::filesystem::exists(folder, ec) && !std::filesystem::is_directory(folder, ec))
    throw InputError(label + ": exists and is not a folder");
  // The outermost folder this call creates: removed again (with the ones
  // inside it, all empty) when the folder turns out unusable.
  std::filesystem::path created;
  for (std::filesystem::path p = std::filesystem::absolute(folder, ec); !ec && !p.empty();
       p = p.parent_path()) {
    if (std::filesystem::exists(p, ec)) break;
    created = p;
    if (p == p.parent_path()) break;
  }
  std::filesystem::create_directories(folder, ec);
  if (ec) throw InputError(label + ": cannot create the folder (" + ec.message() + ")");
  // Prove we can create, write and remove a file there (permissions,
  // read-only mounts, a full disk) rather than trusting mode bits, which
  // root ignores. The probe is removed whatever happens.
  const std::filesystem::path probe = folder / (".brownout-write-test-" + std::to_string(getpid()));
  const render::ScopedTemporary guard(probe);
  int err = 0;
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    err = errno;
  } else {
    if (::write(fd, "x", 1) != 1) err = errno ? errno : ENOSPC;
    if (!err && ::fsync(fd) != 0) err = errno;
    if (::close(fd) != 0 && !err) err = errno;
    ::unlink(probe.c_str());
  }
  if (!err) return;
  if (!created.empty())
    for (std::filesystem::path p = std::filesystem::absolute(folder, ec); !p.empty(); p = p.parent_path()) {
      if (!std::filesystem::remove(p, ec) || p == created) break;
    }
  // Permissions and read-only mounts are the user's to fix (bad input); a
  // full disk or a quota is the machine's (a write that failed, exit 3).
  if (err == EACCES || err == EPERM || err == EROFS)
    throw InputError(label + ": the folder is not writable (" + std::strerror(err) + ")");
  throw SystemError(label + ": cannot write there (" + std::strerror(err) + ")");
}

void write_text_atomic(const std::filesystem::path& path, const std::string& text) {
  render::write_file_atomic(path, text.data(), text.size());
}

}  // namespace brownout::tools
