#pragma once
// An off-screen OpenGL 3.3 core context behind a small interface. OSMesa is
// the default backend; EGL surfaceless (EGL_MESA_platform_surfaceless, the
// same llvmpipe) replaces it on Mesa >= 25.1, which removed OSMesa.
// All rendering goes to framebuffer objects, so the context owns no image.

#include <memory>
#include <string>
#include <string_view>

#include "render/gl_loader.h"

namespace brownout::render {

enum class GlBackend { kOsmesa, kEgl };

// Parses "osmesa" or "egl"; returns false for anything else.
bool parse_gl_backend(std::string_view name, GlBackend* backend);
const char* gl_backend_name(GlBackend backend);

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  const Gl& gl() const { return gl_; }
  GlBackend backend() const { return backend_; }
  // GL_RENDERER and GL_VERSION of the live context, for golden sidecars.
  std::string renderer() const;
  std::string version() const;
  // Makes this context the calling thread's current one again: a host with
  // several renderers (the C API) switches between them. Throws SystemError
  // when the backend refuses.
  virtual void make_current() const = 0;

 protected:
  explicit GlContext(GlBackend backend) : backend_(backend) {}
  Gl gl_;

 private:
  GlBackend backend_;
};

// Creates and makes current a context of the chosen backend. Throws
// SystemError with the backend's reason when it cannot.
std::unique_ptr<GlContext> create_gl_context(GlBackend backend);

// One factory per backend (gl_context_osmesa.cpp, gl_context_egl.cpp).
std::unique_ptr<GlContext> create_osmesa_context();
std::unique_ptr<GlContext> create_egl_context();

}  // namespace brownout::render
