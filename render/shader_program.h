#pragma once
// A GLSL program built from source files in shaders/, loaded at run time.
// A compile or link error names the shader file and line and carries the
// driver's log.

#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Dense>

#include "render/gl_loader.h"

namespace brownout::render {

// Shader source after expanding `#include "file"` lines (one level, from the
// same folder). Each piece gets its own GLSL source-string number through
// #line, so driver messages can be traced back to the file they came from.
struct ShaderSource {
  std::string text;
  std::vector<std::string> files;  // source-string number -> file name
};
// `defines` become "#define NAME" lines after the #version line.
ShaderSource load_shader_source(const std::filesystem::path& path,
                                const std::vector<std::string>& defines = {});

// Rewrites a Mesa/llvmpipe info log ("1:12(5): error: ...") so that each
// message starts with "file:12: ", file chosen by the source-string number.
// Exposed for tests.
class ShaderProgram {
 public:
  // Compiles shader_dir/vertex_file and shader_dir/fragment_file and links
  // them. Throws SystemError (file:line: driver log) on failure.
  ShaderProgram(const Gl& gl, const std::filesystem::path& shader_dir,
                const std::string& vertex_file, const std::string& fragment_file,
                const std::vector<std::string>& fragment_defines = {});
  // Builds from already loaded sources (tests use this for broken shaders).
  ShaderProgram(const Gl& gl, const ShaderSource& vertex, const ShaderSource& fragment);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  GLuint id() const { return program_; }

  // Uniform setters by name; a name the linker removed is ignored.
  void set(const char* name, int value) const;
  void set(const char* name, float value) const;
  void set(const char* name, const Eigen::Vector2f& value) const;
  void set(const char* name, const Eigen::Vector3f& value) const;
  void set(const char* name, const Eigen::Vector4f& value) const;
  void set(const char* name, const Eigen::Matrix3f& value) const;
  void set(const char* name, const Eigen::Matrix4f& value) const;

 private:
  GLint location(const char* name) const;
  void build(const ShaderSource& vertex, const ShaderSource& fragment);

  const Gl& gl_;
  GLuint program_ = 0;
  mutable std::unordered_map<std::string, GLint> locations_;
};

std::string label_shader_log(const std::vector<std::string>& files, const std::string& log);

}  // namespace brownout::render
