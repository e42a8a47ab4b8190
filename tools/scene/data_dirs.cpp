#include "tools/scene/data_dirs.h"

#include <dlfcn.h>

#include <cstdlib>
#include <system_error>

namespace brownout::tools {
namespace {

// The file this code was loaded from: libbrownout.so when a host links the
// library, the executable itself when the code is linked into it
// statically (glibc's dladdr names the main program as it was started,
// often a relative argv[0], so /proc/self/exe is read instead).
std::filesystem::path loaded_from(bool* is_program) {
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
  Dl_info info{};
  const std::filesystem::path module =
      dladdr(reinterpret_cast<void*>(&installed_data_dir), &info) && info.dli_fname
          ? std::filesystem::path(info.dli_fname)
          : std::filesystem::path();
  // A name that no longer resolves (a relative argv[0] after a change of
  // folder) can only be the program's.
  *is_program = module.empty() || std::filesystem::equivalent(module, program, ec) || ec;
  if (*is_program) return program;
  return std::filesystem::absolute(module, ec);
}

std::filesystem::path from_environment(const char* name) {
  const char* value = std::getenv(name);
  return value && *value ? std::filesystem::path(value) : std::filesystem::path();
}

}  // namespace

std::filesystem::path installed_data_dir() {
  // The install keeps the data at the same relative place from bin/ and
  // lib/ under any prefix (cmake/install.cmake sets both paths).
  bool is_program = false;
  const std::filesystem::path file = loaded_from(&is_program);
  if (file.empty()) return {};
  const std::filesystem::path data =
      (file.parent_path() / (is_program ? BROWNOUT_DATA_FROM_BINDIR : BROWNOUT_DATA_FROM_LIBDIR))
          .lexically_normal();
  std::error_code ec;
  return std::filesystem::is_regular_file(data / "shaders" / "dust.frag", ec)
             ? data
             : std::filesystem::path();
}

std::filesystem::path data_dir() {
  const std::filesystem::path installed = installed_data_dir();
  return installed.empty() ? std::filesystem::path(BROWNOUT_SOURCE_DATA_DIR) : installed;
}

std::filesystem::path default_shader_dir() {
  const std::filesystem::path env = from_environment("BROWNOUT_SHADER_DIR");
  return env.empty() ? data_dir() / "shaders" : env;
}

std::filesystem::path default_assets_dir() {
  const std::filesystem::path env = from_environment("BROWNOUT_ASSET_DIR");
  return env.empty() ? data_dir() / "assets" : env;
}

}  // namespace brownout::tools
