// Mesh files through assimp: triangulated, node transforms (and COLLADA <unit>) baked in,
// normals dropped (renderers recompute them), identical positions welded.
#include "engine/robot/mesh_loader.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>

#include "engine/core/error.h"

namespace periskin::robot {
namespace fs = std::filesystem;

namespace {

std::string lower_extension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

bool is_supported_mesh_format(const fs::path& file) {
  const std::string ext = lower_extension(file);
  return ext == ".stl" || ext == ".dae" || ext == ".obj";
}

TriangleMesh load_mesh_file(const fs::path& file, const Vec3& scale, const std::string& context) {
  const std::string where = file.string() + " (" + context + ")";
  if (!is_supported_mesh_format(file)) {
    throw core::InputError("mesh " + where + ": unsupported mesh format '" +
                           file.extension().string() + "' (supported: .stl, .dae, .obj)");
  }
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw core::InputError("mesh " + where + ": file not found");
  }

  Assimp::Importer importer;
  // Keep COLLADA coordinates as stored (no Y_UP/Z_UP rotation), keep <unit> scaling.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Points and lines are dropped; only triangles remain.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_PreTransformVertices |
                         aiProcess_DropNormals | aiProcess_JoinIdenticalVertices |
                         aiProcess_SortByPType;
  const aiScene* scene = importer.ReadFile(file.string(), flags);
  if (!scene || !scene->mRootNode) {
    const std::string reason = importer.GetErrorString();
    // assimp's words for a file that parses but holds no geometry.
    const bool empty = reason.find("No output meshes") != std::string::npos ||
                       reason.find("empty") != std::string::npos ||
                       reason.find("no meshes") != std::string::npos;
    throw core::InputError("mesh " + where + (empty ? ": contains no triangles (assimp: " : ": cannot read (assimp: ") +
                           reason + ")");
  }

  TriangleMesh mesh;
  bool any_colours = false;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    if (scene->mMeshes[m]->HasVertexColors(0)) any_colours = true;
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    if (!(am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    // Diffuse colour of this sub-mesh's material (white when none).
    Eigen::Vector4f diffuse(1.f, 1.f, 1.f, 1.f);
    bool has_diffuse = false;
    if (am->mMaterialIndex < scene->mNumMaterials) {
      aiColor4D c;
      if (scene->mMaterials[am->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) {
        diffuse = Eigen::Vector4f(c.r, c.g, c.b, c.a);
        has_diffuse = true;
      }
    }
    if (has_diffuse && !mesh.material_rgba) mesh.material_rgba = diffuse;

    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      mesh.vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
      if (any_colours) {
        if (am->HasVertexColors(0)) {
          const aiColor4D& c = am->mColors[0][v];
          mesh.vertex_rgba.emplace_back(c.r, c.g, c.b, c.a);
        } else {
          mesh.vertex_rgba.push_back(diffuse);
        }
      }
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.push_back(
          {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  if (mesh.triangles.empty()) {
    throw core::InputError("mesh " + where + ": contains no triangles");
  }
  // A negative scale mirrors the mesh: keep triangles counter-clockwise from outside.
  if (scale.x() * scale.y() * scale.z() < 0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  return mesh;
}

}  // namespace periskin::robot
