#pragma once
// Sky: gradient and sun disc (or the flat unlit background), drawn first.

#include <filesystem>

#include "render/camera.h"
#include "render/render_settings.h"
#include "render/shader_program.h"

namespace brownout::render {

class SkyPass {
 public:
  SkyPass(const Gl& gl, const std::filesystem::path& shader_dir);
  ~SkyPass();
  // Draws into the bound scene target (colour + distance attachments).
  void draw(const Camera& camera, const RenderSettings& settings) const;

 private:
  const Gl& gl_;
  ShaderProgram program_;
  GLuint vao_ = 0;
};

}  // namespace brownout::render
