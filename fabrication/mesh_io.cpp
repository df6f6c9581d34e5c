// The only assimp translation unit.
#include "fabrication/mesh_io.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <unistd.h>

#include <map>
#include <memory>

#include "engine/util/atomic_file.h"
#include "engine/util/check.h"
#include "engine/util/user_error.h"

namespace squama::fab {

namespace fs = std::filesystem;

namespace {

aiMesh* to_ai_mesh(const NamedMesh& part) {
  auto* m = new aiMesh;
  m->mName = aiString(part.name);
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mMaterialIndex = 0;
  m->mNumVertices = static_cast<unsigned>(part.mesh.vertices.size());
  m->mVertices = new aiVector3D[m->mNumVertices];
  for (unsigned i = 0; i < m->mNumVertices; ++i) {
    const Point3& p = part.mesh.vertices[i];
    m->mVertices[i] = aiVector3D(static_cast<float>(p[0]), static_cast<float>(p[1]),
                                 static_cast<float>(p[2]));
  }
  m->mNumFaces = static_cast<unsigned>(part.mesh.triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k)
      m->mFaces[f].mIndices[k] = static_cast<unsigned>(part.mesh.triangles[f][k]);
  }
  return m;
}

// A scene owning one child node per mesh under an empty root.
std::unique_ptr<aiScene> make_scene(const std::vector<NamedMesh>& parts) {
  auto scene = std::make_unique<aiScene>();
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial*[1]{new aiMaterial};
  scene->mNumMeshes = static_cast<unsigned>(parts.size());
  scene->mMeshes = new aiMesh*[parts.size()];
  scene->mRootNode = new aiNode("squama");
  scene->mRootNode->mNumChildren = static_cast<unsigned>(parts.size());
  scene->mRootNode->mChildren = new aiNode*[parts.size()];
  for (size_t i = 0; i < parts.size(); ++i) {
    scene->mMeshes[i] = to_ai_mesh(parts[i]);
    auto* node = new aiNode(parts[i].name);
    node->mParent = scene->mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{static_cast<unsigned>(i)};
    scene->mRootNode->mChildren[i] = node;
  }
  return scene;
}

std::string blob_bytes(const aiScene& scene, const char* format) {
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, format);
  SQUAMA_ASSERT(blob != nullptr, std::string("assimp export failed: ") + exporter.GetErrorString());
  return std::string(static_cast<const char*>(blob->data), blob->size);
}

}  // namespace

std::string stl_binary_bytes(const NamedMesh& part) {
  return blob_bytes(*make_scene({part}), "stlb");
}

std::string three_mf_bytes(const std::vector<NamedMesh>& parts) {
  // assimp's 3MF writer zips straight to a path, so go through a private temp file.
  std::unique_ptr<aiScene> scene = make_scene(parts);
  const fs::path tmp =
      fs::temp_directory_path() / ("squama-3mf-" + std::to_string(::getpid()) + ".3mf");
  Assimp::Exporter exporter;
  const aiReturn r = exporter.Export(scene.get(), "3mf", tmp.string());
  SQUAMA_ASSERT(r == aiReturn_SUCCESS, std::string("assimp 3MF export failed: ") + exporter.GetErrorString());
  std::string bytes = read_file(tmp);
  fs::remove(tmp);
  return bytes;
}

std::vector<NamedMesh> read_mesh_file(const fs::path& file) {
  if (!fs::exists(file)) throw UserError(file.string() + ": no such mesh file");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate);
  if (scene == nullptr || scene->mNumMeshes == 0)
    throw UserError(file.string() + ": cannot read mesh: " + importer.GetErrorString());
  std::vector<NamedMesh> out;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    NamedMesh part{m->mName.C_Str(), {}};
    std::map<Point3, int> index;
    std::vector<int> weld(m->mNumVertices);
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const Point3 p{m->mVertices[v].x, m->mVertices[v].y, m->mVertices[v].z};
      auto [it, fresh] = index.emplace(p, static_cast<int>(part.mesh.vertices.size()));
      if (fresh) part.mesh.vertices.push_back(p);
      weld[v] = it->second;
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3)
        throw UserError(file.string() + ": mesh '" + part.name + "' has a non-triangle face");
      part.mesh.triangles.push_back(
          {weld[face.mIndices[0]], weld[face.mIndices[1]], weld[face.mIndices[2]]});
    }
    out.push_back(std::move(part));
  }
  return out;
}

}  // namespace squama::fab
