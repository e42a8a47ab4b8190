#include "render/triangle_mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <string>
#include <system_error>

#include "render/input_file.h"

#include "common/error.h"

namespace brownout::render {

UpAxis default_up_axis(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return (ext == ".gltf" || ext == ".glb") ? UpAxis::kY : UpAxis::kZ;
}

TriangleMesh load_mesh(const std::filesystem::path& path, const MeshLoadOptions& options) {
  const FileLoc loc{path.string(), 0};
  const std::string why = unreadable_reason(path);
  if (why == "file not found") throw InputError(loc, "", "mesh file does not exist");
  if (why == "not a regular file") throw InputError(loc, "", "mesh path is not a regular file");
  if (!why.empty()) throw InputError(loc, "", why);
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxMeshFileBytes)
    throw InputError(loc, "", "mesh file of " + std::to_string(bytes >> 20) + " MiB; at most " +
                                  std::to_string(kMaxMeshFileBytes >> 20) + " MiB are read (reading holds about " +
                                  std::to_string(kMeshBytesPerFileByte) + " bytes for each byte of the file: about " +
                                  std::to_string((bytes * kMeshBytesPerFileByte) >> 20) + " MiB)");

  Assimp::Importer importer;
  // Read without post-processing first: assimp's steps silently drop
  // vertices with NaN coordinates, and a user must hear about those.
  const aiScene* raw = importer.ReadFile(path.string(), 0);
  if (raw == nullptr || raw->mNumMeshes == 0)
    throw InputError(loc, "", std::string("cannot read mesh (") +
                                  (raw ? "the file holds no mesh" : importer.GetErrorString()) +
                                  ")");
  for (unsigned m = 0; m < raw->mNumMeshes; ++m)
    for (unsigned v = 0; v < raw->mMeshes[m]->mNumVertices; ++v) {
      const aiVector3D p = raw->mMeshes[m]->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError(loc, "vertex " + std::to_string(v + 1),
                         "coordinate is not finite (" + std::to_string(p.x) + ", " +
                             std::to_string(p.y) + ", " + std::to_string(p.z) + ")");
      if (std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) > kMaxMeshCoordinate)
        throw InputError(loc, "vertex " + std::to_string(v + 1),
                         "coordinate beyond " + std::to_string(int(kMaxMeshCoordinate / 1000)) + " km (" +
                             std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) +
                             "): a unit slip, and beyond what the float renderer resolves");
    }
  // Then bake node transforms (glTF scenes place meshes by node), make
  // triangles, and compute normals where the file has none.
  const aiScene* scene = importer.ApplyPostProcessing(
      aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_GenSmoothNormals |
      aiProcess_JoinIdenticalVertices);
  if (scene == nullptr)
    throw InputError(loc, "", std::string("cannot process mesh (") + importer.GetErrorString() + ")");

  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    if (!(am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    // Colour: vertex colours, else the material's diffuse, else the default.
    Eigen::Vector3f material_color = options.default_color;
    bool colored = am->mColors[0] != nullptr;
    std::string material_name;
    if (scene->mMaterials && am->mMaterialIndex < scene->mNumMaterials) {
      const aiMaterial* material = scene->mMaterials[am->mMaterialIndex];
      aiColor4D diffuse;
      if (material->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS &&
          !(diffuse.r == 0 && diffuse.g == 0 && diffuse.b == 0) &&
          !(diffuse.r == 1 && diffuse.g == 1 && diffuse.b == 1)) {  // assimp's "no colour" default
        material_color = {diffuse.r, diffuse.g, diffuse.b};
        // assimp's OBJ reader gives a material without Kd 0.6 grey: drawn
        // as such, but not a colour of the file's own.
        colored = colored || !(diffuse.r == 0.6f && diffuse.g == 0.6f && diffuse.b == 0.6f);
      }
      material_name = material->GetName().C_Str();
    }
    // Materials by name, each once (a format may split one over several meshes).
    const auto named = std::find(mesh.material_names.begin(), mesh.material_names.end(), material_name);
    const int material = int(named - mesh.material_names.begin());
    if (named == mesh.material_names.end()) {
      mesh.material_names.push_back(material_name);
      mesh.material_colored.push_back(colored);
    } else {
      mesh.material_colored[size_t(material)] = mesh.material_colored[size_t(material)] && colored;
    }
    const auto base = std::uint32_t(mesh.positions.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D p = am->mVertices[v];
      const aiVector3D n = am->mNormals ? am->mNormals[v] : aiVector3D(0, 0, 1);
      // y-up files (glTF): world = (x, -z, y), a proper rotation.
      if (options.up_axis == UpAxis::kY) {
        mesh.positions.emplace_back(p.x, -p.z, p.y);
        mesh.normals.emplace_back(n.x, -n.z, n.y);
      } else {
        mesh.positions.emplace_back(p.x, p.y, p.z);
        mesh.normals.emplace_back(n.x, n.y, n.z);
      }
      if (!mesh.normals.back().allFinite() || mesh.normals.back().squaredNorm() == 0.0f)
        mesh.normals.back() = Eigen::Vector3f::UnitZ();
      if (am->mColors[0]) {
        const aiColor4D c = am->mColors[0][v];
        mesh.colors.emplace_back(c.r, c.g, c.b);
      } else {
        mesh.colors.push_back(material_color);
      }
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
      mesh.triangle_material.push_back(material);
    }
  }
  if (mesh.triangle_count() == 0) throw InputError(loc, "", "mesh has no triangles");
  // A mesh whose every triangle has no area draws nothing and stops no ray.
  bool any_area = false;
  for (size_t t = 0; t < mesh.triangle_count() && !any_area; ++t) {
    const Eigen::Vector3d a = mesh.positions[mesh.indices[3 * t]].cast<double>();
    const Eigen::Vector3d b = mesh.positions[mesh.indices[3 * t + 1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions[mesh.indices[3 * t + 2]].cast<double>();
    any_area = (b - a).cross(c - a).norm() > 0.0;
  }
  if (!any_area)
    throw InputError(loc, "", "all " + std::to_string(mesh.triangle_count()) +
                                  " triangles are degenerate (no area)");
  return mesh;
}

void TriangleMesh::paint_material(int m, const Eigen::Vector3f& color) {
  for (size_t t = 0; t < triangle_count(); ++t)
    if (triangle_material[t] == m)
      for (int k = 0; k < 3; ++k) colors[indices[3 * t + k]] = color;
}

}  // namespace brownout::render
