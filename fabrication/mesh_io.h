// Mesh files in through assimp: any format it reads (STL, 3MF, OBJ, PLY...).
// squama writes its own files: stl_binary.h and three_mf.h.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "fabrication/tri_mesh.h"

namespace squama::fab {

// Reads every mesh of a file, vertices welded by exact position (STL stores
// each triangle's corners separately). Throws UserError naming the file.
std::vector<NamedMesh> read_mesh_file(const std::filesystem::path& file);

}  // namespace squama::fab
