#pragma once
// A terrain mesh in the world frame (x east, y north, z up), read with
// assimp from any format it knows (OBJ, glTF/GLB, PLY, ...).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace brownout::render {

enum class UpAxis { kZ, kY };

// Largest vertex coordinate accepted, m: 1000 km. The renderer works in
// float (24-bit mantissa: 6 cm steps at 1000 km); beyond that a mesh is a
// unit slip, and at 3e38 its transforms overflow to infinity.
inline constexpr double kMaxMeshCoordinate = 1e6;

// Largest mesh file read, and the memory reading one takes: assimp's scene,
// its post-processing and our copy hold about 24 bytes for each byte of
// the file (measured: a 27.5 MB OBJ of 490,000 vertices takes 600 MB, the
// 1.6 MB binary PLY of the landing zone 31 MB), so the cap means about 3 GB.
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t(128) << 20;
inline constexpr std::uintmax_t kMeshBytesPerFileByte = 24;

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;  // world frame, m
  std::vector<Eigen::Vector3f> normals;    // unit
  std::vector<Eigen::Vector3f> colors;     // linear albedo 0..1
  std::vector<std::uint32_t> indices;      // triangles
  // The file's materials by name (OBJ usemtl, glTF materials, PLY material
  // elements with a face material_index; assimp's own name where the file
  // gives none), each once, and the material of every triangle.
  std::vector<std::string> material_names;
  std::vector<int> triangle_material;      // index into material_names, one per triangle
  // Per material: whether the file gave it a colour (vertex colours or a
  // diffuse colour); without one its vertices carry the default colour.
  std::vector<bool> material_colored;

  size_t triangle_count() const { return indices.size() / 3; }
  // Sets the colour of every vertex of the triangles of material m.
  void paint_material(int m, const Eigen::Vector3f& color);
};

struct MeshLoadOptions {
  // glTF's axes are y up by its specification; most terrain tools write z up.
  UpAxis up_axis = UpAxis::kZ;
  // Albedo where the file gives neither vertex colours nor a material colour.
  Eigen::Vector3f default_color = Eigen::Vector3f(0.55f, 0.45f, 0.33f);
};

// The up axis a file of this extension has unless the scene says otherwise:
// y for .gltf/.glb, z for the rest.
UpAxis default_up_axis(const std::filesystem::path& path);

// Reads and validates a mesh. Throws InputError naming the file when it is
// missing, unreadable, not a mesh, has no triangles, or has a non-finite vertex.
TriangleMesh load_mesh(const std::filesystem::path& path, const MeshLoadOptions& options);

}  // namespace brownout::render
