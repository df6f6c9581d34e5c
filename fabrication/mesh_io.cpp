// The only assimp translation unit.
#include "fabrication/mesh_io.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <map>

#include "engine/util/user_error.h"

namespace squama::fab {

namespace fs = std::filesystem;

namespace {

// One mesh of the scene placed by its node's accumulated transform (a 3MF
// build item's), vertices welded by exact position.
// Named by its node below the root (a 3MF object's name; assimp names the
// mesh by the object's id), else by the mesh.
NamedMesh placed_mesh(const fs::path& file, const aiMesh* m, const aiNode* node, bool root,
                      const aiMatrix4x4& to_world) {
  NamedMesh part{!root && node->mName.length > 0 ? node->mName.C_Str() : m->mName.C_Str(), {}};
  std::map<Point3, int> index;
  std::vector<int> weld(m->mNumVertices);
  for (unsigned v = 0; v < m->mNumVertices; ++v) {
    const aiVector3D w = to_world * m->mVertices[v];
    const Point3 p{w.x, w.y, w.z};
    auto [it, fresh] = index.emplace(p, static_cast<int>(part.mesh.vertices.size()));
    if (fresh) part.mesh.vertices.push_back(p);
    weld[v] = it->second;
  }
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    const aiFace& face = m->mFaces[f];
    if (face.mNumIndices != 3)
      throw UserError(file.string() + ": mesh '" + part.name + "' has a non-triangle face");
    part.mesh.triangles.push_back({weld[face.mIndices[0]], weld[face.mIndices[1]], weld[face.mIndices[2]]});
  }
  return part;
}

void collect(const fs::path& file, const aiScene* scene, const aiNode* node, aiMatrix4x4 to_world,
             std::vector<NamedMesh>& out) {
  to_world = to_world * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k)
    out.push_back(placed_mesh(file, scene->mMeshes[node->mMeshes[k]], node, node == scene->mRootNode, to_world));
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(file, scene, node->mChildren[c], to_world, out);
}

}  // namespace

std::vector<NamedMesh> read_mesh_file(const fs::path& file) {
  if (!fs::exists(file)) throw UserError(file.string() + ": no such mesh file");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate);
  if (scene == nullptr || scene->mNumMeshes == 0)
    throw UserError(file.string() + ": cannot read mesh: " + importer.GetErrorString());
  std::vector<NamedMesh> out;
  collect(file, scene, scene->mRootNode, aiMatrix4x4(), out);
  return out;
}

}  // namespace squama::fab
