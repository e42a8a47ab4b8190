#include "render/gl_context.h"

namespace brownout::render {

bool parse_gl_backend(std::string_view name, GlBackend* backend) {
  if (name == "osmesa") {
    *backend = GlBackend::kOsmesa;
    return true;
  }
  if (name == "egl") {
    *backend = GlBackend::kEgl;
    return true;
  }
  return false;
}

const char* gl_backend_name(GlBackend backend) {
  return backend == GlBackend::kOsmesa ? "osmesa" : "egl";
}

static std::string gl_string(const Gl& gl, GLenum name) {
  const GLubyte* s = gl.GetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

std::string GlContext::renderer() const { return gl_string(gl_, GL_RENDERER); }
std::string GlContext::version() const { return gl_string(gl_, GL_VERSION); }

std::unique_ptr<GlContext> create_gl_context(GlBackend backend) {
  return backend == GlBackend::kOsmesa ? create_osmesa_context() : create_egl_context();
}

}  // namespace brownout::render
