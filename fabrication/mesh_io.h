// Mesh files through assimp: binary STL and 3MF out, any assimp format in.
// Meshes are passed in file units (millimetres for everything squama writes).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "fabrication/tri_mesh.h"

namespace squama::fab {

struct NamedMesh {
  std::string name;
  TriMesh mesh;
};

// The bytes of a binary STL holding one mesh.
std::string stl_binary_bytes(const NamedMesh& part);

// The bytes of a 3MF holding every mesh as its own object (each on a child
// node: assimp's 3MF writer skips meshes attached to the root node).
std::string three_mf_bytes(const std::vector<NamedMesh>& parts);

// Reads every mesh of a file, vertices welded by exact position (STL stores
// each triangle's corners separately). Throws UserError naming the file.
std::vector<NamedMesh> read_mesh_file(const std::filesystem::path& file);

}  // namespace squama::fab
