#include "render/terrain_pass.h"

#include <vector>

#include "render/camera_uniforms.h"
#include "render/surface_lighting.h"

namespace brownout::render {

TerrainPass::TerrainPass(const Gl& gl, const std::filesystem::path& shader_dir,
                         const TriangleMesh& mesh)
    : gl_(gl),
      program_(gl, shader_dir, "terrain.vert", "terrain.frag"),
      shadowed_program_(gl, shader_dir, "terrain.vert", "terrain.frag", {"TERRAIN_SHADOWED"}) {
  // Interleave position, normal, colour: 9 floats a vertex.
  std::vector<float> vertices;
  vertices.reserve(mesh.positions.size() * 9);
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    for (const auto* v : {&mesh.positions[i], &mesh.normals[i], &mesh.colors[i]})
      vertices.insert(vertices.end(), v->data(), v->data() + 3);
  index_count_ = GLsizei(mesh.indices.size());

  gl_.GenVertexArrays(1, &vao_);
  gl_.BindVertexArray(vao_);
  gl_.GenBuffers(2, buffers_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(),
                 GL_STATIC_DRAW);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[1]);
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
  for (GLuint a = 0; a < 3; ++a) {
    gl_.EnableVertexAttribArray(a);
    gl_.VertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, 9 * sizeof(float),
                            reinterpret_cast<const void*>(size_t(a) * 3 * sizeof(float)));
  }
  gl_.BindVertexArray(0);
  check_gl(gl_, "terrain upload");
}

TerrainPass::~TerrainPass() {
  gl_.DeleteBuffers(2, buffers_);
  gl_.DeleteVertexArrays(1, &vao_);
}

void TerrainPass::draw(const Camera& camera, const RenderSettings& s, const SunShadowTexture* shadow,
                       const AircraftShadowMap* aircraft_shadow) const {
  // The terrain's shadow map's lookup only in the program that has one.
  const ShaderProgram& program = shadow && shadow->terrain_shadowed() ? shadowed_program_ : program_;
  program.use();
  set_camera_uniforms(program, camera);
  set_surface_lighting_uniforms(program, s);
  // Every sampler on its own unit, shadows or not: two sampler types on
  // one unit (both default to 0) make the draw an error.
  program.set("u_sun_depth", SunShadowTexture::kUnit);
  program.set("u_pad_marking", s.pad_marking ? 1 : 0);
  program.set("u_texture", s.terrain_texture ? 1 : 0);
  program.set("u_terrain_horizon", SunShadowTexture::kTerrainUnit);
  program.set("u_pad_centre", s.pad_centre);
  program.set("u_pad_forward", s.pad_forward);
  if (shadow) {
    shadow->use(program);
  } else {
    program.set("u_shadowed", 0);
    program.set("u_terrain_shadowed", 0);
  }
  AircraftShadowMap::use_or_none(aircraft_shadow, program);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  gl_.BindVertexArray(vao_);
  gl_.DrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  gl_.BindVertexArray(0);
  gl_.Disable(GL_DEPTH_TEST);
}

}  // namespace brownout::render
