#include "render/shader_program.h"

#include <gtest/gtest.h>

#include <fstream>

#include "common/error.h"
#include "render_test_support.h"

namespace brownout::render {
namespace {

TEST(ShaderProgram, LogLinesAreLabelledWithFileAndLine) {
  const std::string log = "0:12(5): error: `foo' undeclared\n1:3(1): error: syntax error\n";
  const std::string labelled = label_shader_log({"dust.frag", "optical_depth.glsl"}, log);
  EXPECT_NE(labelled.find("dust.frag:12: error: `foo' undeclared"), std::string::npos) << labelled;
  EXPECT_NE(labelled.find("optical_depth.glsl:3: error: syntax error"), std::string::npos)
      << labelled;
}

TEST(ShaderProgram, CompileErrorNamesTheShaderFileAndLine) {
  const auto dir = std::filesystem::path(BROWNOUT_TEST_BINARY_DIR) / "broken_shaders";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "broken.frag") << "#version 330 core\nout vec4 o;\nvoid main() {\n"
                                        "  o = vec4(undeclared_thing);\n}\n";
  const Gl& gl = testing::shared_context().gl();
  try {
    ShaderProgram p(gl,
                    load_shader_source(std::filesystem::path(testing::shader_dir()) /
                                       "fullscreen.vert"),
                    load_shader_source(dir / "broken.frag"));
    FAIL() << "a broken shader compiled";
  } catch (const SystemError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("broken.frag:4:"), std::string::npos) << what;
    EXPECT_NE(what.find("undeclared_thing"), std::string::npos) << what;
  }
}

TEST(ShaderProgram, IncludedFileErrorsNameTheIncludedFile) {
  const auto dir = std::filesystem::path(BROWNOUT_TEST_BINARY_DIR) / "broken_shaders";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "part.glsl") << "float f() {\n  return nope;\n}\n";
  std::ofstream(dir / "main.frag") << "#version 330 core\n#include \"part.glsl\"\nout vec4 o;\n"
                                      "void main() { o = vec4(f()); }\n";
  const ShaderSource src = load_shader_source(dir / "main.frag");
  ASSERT_EQ(src.files.size(), 2u);
  const Gl& gl = testing::shared_context().gl();
  try {
    ShaderProgram p(gl, load_shader_source(std::filesystem::path(testing::shader_dir()) / "fullscreen.vert"), src);
    FAIL() << "a broken include compiled";
  } catch (const SystemError& e) {
    EXPECT_NE(std::string(e.what()).find("part.glsl:2:"), std::string::npos) << e.what();
  }
}

TEST(ShaderProgram, ShippedShadersBuild) {
  const Gl& gl = testing::shared_context().gl();
  for (const char* frag : {"dust.frag", "dust_count.frag", "fill_constant.frag"})
    EXPECT_NO_THROW(ShaderProgram(gl, testing::shader_dir(), "dust.vert", frag)) << frag;
  EXPECT_NO_THROW(ShaderProgram(gl, testing::shader_dir(), "terrain.vert", "terrain.frag"));
  EXPECT_NO_THROW(ShaderProgram(gl, testing::shader_dir(), "fullscreen.vert", "sky.frag"));
  EXPECT_NO_THROW(ShaderProgram(gl, testing::shader_dir(), "fullscreen.vert", "resolve.frag"));
}

}  // namespace
}  // namespace brownout::render
