#include "render/shader_program.h"

#include <fstream>
#include <regex>
#include <sstream>

#include "common/error.h"

namespace brownout::render {
namespace {

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw SystemError(path.string() +
                      ": cannot read shader source (set --shaders or BROWNOUT_SHADER_DIR)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

ShaderSource load_shader_source(const std::filesystem::path& path,
                                const std::vector<std::string>& defines) {
  static const std::regex kInclude(R"re(^\s*#include\s+"([^"]+)"\s*$)re");
  ShaderSource out;
  out.files.push_back(path.string());
  std::istringstream in(read_text_file(path));
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line_number == 1 && !defines.empty() && line.rfind("#version", 0) == 0) {
      out.text += line + "\n";
      for (const std::string& d : defines) out.text += "#define " + d + "\n";
      out.text += "#line 2 0\n";
      continue;
    }
    std::smatch m;
    if (!std::regex_match(line, m, kInclude)) {
      out.text += line + "\n";
      continue;
    }
    const std::filesystem::path included = path.parent_path() / m[1].str();
    const int source_number = int(out.files.size());
    out.files.push_back(included.string());
    // "#line N S": the next line is line N of source string S.
    out.text += "#line 1 " + std::to_string(source_number) + "\n";
    out.text += read_text_file(included);
    if (!out.text.empty() && out.text.back() != '\n') out.text += "\n";
    out.text += "#line " + std::to_string(line_number + 1) + " 0\n";
  }
  return out;
}

std::string label_shader_log(const std::vector<std::string>& files, const std::string& log) {
  // Mesa writes "<source>:<line>(<column>): error: ...".
  static const std::regex kMesaLine(R"(^\s*(\d+):(\d+)\((\d+)\):\s*(.*)$)");
  const std::string fallback = files.empty() ? std::string("shader") : files[0];
  std::istringstream in(log);
  std::string line, out;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, kMesaLine)) {
      const size_t source = std::stoul(m[1].str());
      const std::string& file = source < files.size() ? files[source] : fallback;
      out += file + ":" + m[2].str() + ": " + m[4].str() + "\n";
    } else if (!line.empty()) {
      out += fallback + ": " + line + "\n";
    }
  }
  return out;
}

ShaderProgram::ShaderProgram(const Gl& gl, const std::filesystem::path& shader_dir,
                             const std::string& vertex_file, const std::string& fragment_file,
                             const std::vector<std::string>& fragment_defines)
    : gl_(gl) {
  build(load_shader_source(shader_dir / vertex_file),
        load_shader_source(shader_dir / fragment_file, fragment_defines));
}

ShaderProgram::ShaderProgram(const Gl& gl, const ShaderSource& vertex,
                             const ShaderSource& fragment)
    : gl_(gl) {
  build(vertex, fragment);
}

void ShaderProgram::build(const ShaderSource& vertex, const ShaderSource& fragment) {
  auto compile = [&](GLenum type, const ShaderSource& source) {
    const GLuint shader = gl_.CreateShader(type);
    const char* text = source.text.c_str();
    gl_.ShaderSource(shader, 1, &text, nullptr);
    gl_.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl_.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      GLint length = 0;
      gl_.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
      std::vector<char> log(std::max(length, 1));
      gl_.GetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
      gl_.DeleteShader(shader);
      throw SystemError("shader compile failed:\n" + label_shader_log(source.files, log.data()));
    }
    return shader;
  };
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment);
  } catch (...) {
    gl_.DeleteShader(vs);
    throw;
  }
  program_ = gl_.CreateProgram();
  gl_.AttachShader(program_, vs);
  gl_.AttachShader(program_, fs);
  gl_.LinkProgram(program_);
  gl_.DeleteShader(vs);
  gl_.DeleteShader(fs);
  GLint ok = GL_FALSE;
  gl_.GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl_.GetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::max(length, 1));
    gl_.GetProgramInfoLog(program_, GLsizei(log.size()), nullptr, log.data());
    gl_.DeleteProgram(program_);
    throw SystemError("shader link failed (" + vertex.files[0] + " + " + fragment.files[0] +
                      "):\n" + label_shader_log(fragment.files, log.data()));
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_) gl_.DeleteProgram(program_);
}

void ShaderProgram::use() const { gl_.UseProgram(program_); }

GLint ShaderProgram::location(const char* name) const {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  const GLint loc = gl_.GetUniformLocation(program_, name);
  locations_.emplace(name, loc);
  return loc;
}

void ShaderProgram::set(const char* name, int value) const { gl_.Uniform1i(location(name), value); }
void ShaderProgram::set(const char* name, float value) const {
  gl_.Uniform1f(location(name), value);
}
void ShaderProgram::set(const char* name, const Eigen::Vector2f& v) const {
  gl_.Uniform2f(location(name), v.x(), v.y());
}
void ShaderProgram::set(const char* name, const Eigen::Vector3f& v) const {
  gl_.Uniform3f(location(name), v.x(), v.y(), v.z());
}
void ShaderProgram::set(const char* name, const Eigen::Vector4f& v) const {
  gl_.Uniform4f(location(name), v.x(), v.y(), v.z(), v.w());
}
void ShaderProgram::set(const char* name, const Eigen::Matrix3f& m) const {
  gl_.UniformMatrix3fv(location(name), 1, GL_FALSE, m.data());  // Eigen is column-major
}
void ShaderProgram::set(const char* name, const Eigen::Matrix4f& m) const {
  gl_.UniformMatrix4fv(location(name), 1, GL_FALSE, m.data());
}

}  // namespace brownout::render
