#include "fabrication/fabrication_preview.h"

#include <algorithm>
#include <set>

#include "engine/io/json_file.h"
#include "engine/scene/palette.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"
#include "fabrication/fabricate.h"

namespace squama::fab {

namespace fs = std::filesystem;

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

constexpr double kGapMm = 10.0;  // between loose parts laid out side by side

// assimp's 3MF reader names objects Object_<id>; bom.json lists the assembly's
// part names in the file's order, so they are restored from there. False when
// the counts differ.
bool name_from_bom(std::vector<NamedMesh>& parts, const fs::path& bom_file) {
  std::error_code ec;
  if (!fs::exists(bom_file, ec)) return false;
  const nlohmann::json bom = parse_json_text(bom_file.string(), read_file(bom_file));
  std::vector<std::string> names;
  for (const auto& n : bom.value("assembly", nlohmann::json::array()))
    names.push_back(n.get<std::string>());
  if (names.size() != parts.size()) return false;
  for (size_t i = 0; i < parts.size(); ++i) parts[i].name = names[i];
  return true;
}

}  // namespace

PartKind part_kind(const std::string& name) {
  if (ends_with(name, "_chassis")) return PartKind::chassis;
  if (ends_with(name, "_bottom_panel") || ends_with(name, "_upper_panel") ||
      ends_with(name, "_top_cover") || ends_with(name, "_lid") ||
      name.find("_servo_cap") != std::string::npos)
    return PartKind::panel;
  if (ends_with(name, "_body")) return PartKind::body;
  if (ends_with(name, "_horn_adapter") || name.find("_spacer_") != std::string::npos ||
      ends_with(name, "_leg") || ends_with(name, "_retainer"))
    return PartKind::adapter;
  if (name.find("_scale_") != std::string::npos) return PartKind::scale;
  if (name.rfind("servo_", 0) == 0) return PartKind::servo;
  return PartKind::other;
}

scene::Color part_color(PartKind kind) {
  switch (kind) {
    case PartKind::chassis:
      return scene::palette::chassis;
    case PartKind::panel:
      return scene::palette::panel;
    case PartKind::body:
      return scene::palette::link_body;
    case PartKind::adapter:
      return scene::palette::horn_adapter;
    case PartKind::scale:
      return scene::palette::scale_part;
    case PartKind::servo:
      return scene::palette::servo;
    case PartKind::other:
      break;
  }
  return scene::palette::scale_part;
}

std::vector<NamedMesh> read_fabrication_dir(const fs::path& dir) {
  if (fs::exists(dir / "assembly.3mf")) {
    std::vector<NamedMesh> parts = read_mesh_file(dir / "assembly.3mf");
    if (name_from_bom(parts, dir / "bom.json")) return parts;
  }
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "stl", ec))
    if (e.path().extension() == ".stl") files.push_back(e.path());
  if (files.empty())
    throw UserError(dir.string() +
                    ": not a fabricate output directory (no assembly.3mf, no stl/*.stl)");
  std::sort(files.begin(), files.end());
  std::vector<NamedMesh> out;
  double x = 0.0;
  for (const fs::path& f : files) {
    for (NamedMesh& m : read_mesh_file(f)) {
      m.name = f.stem().string();
      const Box3 b = bounding_box(m.mesh);
      m.mesh = transformed(m.mesh, 0.0, {x - b.min[0], -0.5 * (b.min[1] + b.max[1]), -b.min[2]});
      x += b.max[0] - b.min[0] + kGapMm;
      out.push_back(std::move(m));
    }
  }
  return out;
}

std::vector<NamedMesh> parts_of_link(const Project& project, const std::string& link,
                                     const std::vector<NamedMesh>& meshes) {
  const int index = project.link_index(link);
  if (index < 0) throw UserError("no link named '" + link + "' in project '" + project.name + "'");
  std::vector<std::string> prefixes = {link + "_"};
  for (const Joint& j : project.joints) {
    if (j.parent == index) {
      prefixes.push_back("servo_" + j.name);
      prefixes.push_back(j.name + "_leg");  // a robot on legs: the body's legs and retainers
      prefixes.push_back(j.name + "_retainer");
    }
    if (j.child == index) {
      prefixes.push_back(j.name + "_horn_adapter");
      prefixes.push_back(j.name + "_spacer_");
    }
  }
  std::vector<NamedMesh> out;
  for (const NamedMesh& m : meshes)
    for (const std::string& p : prefixes)
      if (m.name.rfind(p, 0) == 0) {
        out.push_back(m);
        break;
      }
  return out;
}

std::vector<NamedMesh> exploded(std::vector<NamedMesh> meshes, double gap_mm) {
  std::set<std::string> legs;  // names of the servos that hang in a leg's cradle
  for (const NamedMesh& m : meshes)
    if (ends_with(m.name, "_leg")) legs.insert("servo_" + m.name.substr(0, m.name.size() - 4));
  for (NamedMesh& m : meshes) {
    double level = 0;
    if (legs.count(m.name))
      level = -1;  // slides up into the upside-down cradle, above its retainer
    else if (m.name.find("_scale_") != std::string::npos)
      level = -1;
    else if (ends_with(m.name, "_bottom_panel"))
      level = 1;
    else if (ends_with(m.name, "_body") || m.name.rfind("servo_", 0) == 0)
      level = 2;
    else if (ends_with(m.name, "_upper_panel"))
      level = 3;
    else if (ends_with(m.name, "_top_cover") || ends_with(m.name, "_lid"))
      level = 4;
    else if (ends_with(m.name, "_retainer"))
      level = -2;
    else if (m.name.find("_servo_cap") != std::string::npos)
      level = 5;
    else if (m.name.find("_spacer_") != std::string::npos)
      level = 6;
    else if (ends_with(m.name, "_horn_adapter"))
      level = 7;
    m.mesh = transformed(m.mesh, 0.0, {0, 0, level * gap_mm});
  }
  return meshes;
}

std::vector<NamedMesh> generate_assembly(const Project& project, const ScaleLibrary& scales) {
  return fabricate(project, scales, project.design.orientation, ChassisParams{}).assembly;
}

std::vector<scene::MeshPart> preview_parts(const std::vector<NamedMesh>& meshes) {
  std::vector<scene::MeshPart> out;
  out.reserve(meshes.size());
  for (const NamedMesh& m : meshes)
    out.push_back({m.mesh.vertices, m.mesh.triangles, part_color(part_kind(m.name))});
  return out;
}

}  // namespace squama::fab
