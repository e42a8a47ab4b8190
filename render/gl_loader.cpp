#include "render/gl_loader.h"

#include <string>

#include "common/error.h"

namespace brownout::render {

Gl load_gl(ProcAddressFn get_proc_address) {
  Gl gl;
#define BROWNOUT_GL_LOAD(name, type)                                                  \
  gl.name = reinterpret_cast<PFNGL##type##PROC>(get_proc_address("gl" #name));        \
  if (gl.name == nullptr) throw SystemError("OpenGL entry point gl" #name " is missing");
  BROWNOUT_GL_FUNCTIONS(BROWNOUT_GL_LOAD)
#undef BROWNOUT_GL_LOAD
  return gl;
}

void check_gl(const Gl& gl, const char* what) {
  const GLenum error = gl.GetError();
  if (error != GL_NO_ERROR)
    throw SystemError(std::string("OpenGL error 0x") + [&] {
      char buf[16];
      std::snprintf(buf, sizeof buf, "%04x", error);
      return std::string(buf);
    }() + " in " + what);
}

}  // namespace brownout::render
