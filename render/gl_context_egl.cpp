// EGL surfaceless backend: Mesa's EGL_MESA_platform_surfaceless on llvmpipe,
// the replacement for OSMesa on Mesa >= 25.1. No window, no display server.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>

#include "common/error.h"
#include "render/gl_context.h"

namespace brownout::render {
namespace {

void* egl_proc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

std::string egl_error_text() {
  char buf[32];
  std::snprintf(buf, sizeof buf, "EGL error 0x%04x", eglGetError());
  return buf;
}

class EglContext final : public GlContext {
 public:
  EglContext() : GlContext(GlBackend::kEgl) {
    const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client_ext, "EGL_MESA_platform_surfaceless"))
      throw SystemError("EGL: EGL_MESA_platform_surfaceless is not available (install libegl-mesa0)");
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr)
      throw SystemError("EGL: eglGetPlatformDisplayEXT is missing");
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr))
      throw SystemError("EGL: cannot initialise the surfaceless display (" + egl_error_text() + ")");
    if (!eglBindAPI(EGL_OPENGL_API)) {
      eglTerminate(display_);
      throw SystemError("EGL: desktop OpenGL is not supported (" + egl_error_text() + ")");
    }
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint n = 0;
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &n) || n < 1) {
      eglTerminate(display_);
      throw SystemError("EGL: no OpenGL config on the surfaceless display");
    }
    // Ask for 3.3 core; llvmpipe answers with 4.5.
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) {
      eglTerminate(display_);
      throw SystemError("EGL: cannot create an OpenGL 3.3 core context (" + egl_error_text() + ")");
    }
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      eglDestroyContext(display_, context_);
      eglTerminate(display_);
      throw SystemError("EGL: surfaceless eglMakeCurrent failed (" + egl_error_text() + ")");
    }
    gl_ = load_gl(&egl_proc);
  }
  void make_current() const override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw SystemError("EGL: eglMakeCurrent failed (" + egl_error_text() + ")");
  }

  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    // The display is process-wide (the next context gets the same one) and
    // is not terminated: eglTerminate unloads Mesa's driver, whose
    // process-lifetime allocations then show up in LeakSanitizer with
    // stacks that no longer resolve.
  }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context() { return std::make_unique<EglContext>(); }

}  // namespace brownout::render
