// OSMesa backend: Mesa's off-screen software context (llvmpipe).
// glcorearb.h (through gl_context.h) must come before osmesa.h, whose
// GL/gl.h would otherwise hide the core-profile typedefs.
#include "render/gl_context.h"
// clang-format off
#include <GL/osmesa.h>
// clang-format on

#include <vector>

#include "common/error.h"

namespace brownout::render {
namespace {

void* osmesa_proc(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() : GlContext(GlBackend::kOsmesa) {
    // Ask for 3.3 core: llvmpipe answers with 4.5. Never ask for 4.6,
    // which Mesa 22 refuses (docs/model.md, Rendering).
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context_ == nullptr)
      throw SystemError(
          "OSMesa could not create an OpenGL 3.3 core context (is libosmesa6 installed? "
          "Mesa >= 25.1 has no OSMesa: try --gl egl)");
    // The default framebuffer is never drawn to (everything goes to FBOs),
    // but OSMesa needs a buffer to make the context current.
    buffer_.assign(kBufferSide * kBufferSide, 0);
    try {
      make_current();
    } catch (...) {
      OSMesaDestroyContext(context_);
      throw;
    }
    gl_ = load_gl(&osmesa_proc);
  }
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }

  void make_current() const override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kBufferSide, kBufferSide))
      throw SystemError("OSMesaMakeCurrent failed");
  }

 private:
  static constexpr int kBufferSide = 4;
  OSMesaContext context_ = nullptr;
  // The default framebuffer's memory, handed over again by each
  // make_current (OSMesa wants it writable; nothing is drawn into it).
  mutable std::vector<unsigned int> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace brownout::render
