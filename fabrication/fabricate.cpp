#include "fabrication/fabricate.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "engine/io/data_dir.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/check.h"
#include "engine/util/user_error.h"
#include "fabrication/assembly.h"
#include "fabrication/chassis_mesh.h"
#include "fabrication/keyed_outline.h"
#include "fabrication/mesh_io.h"
#include "fabrication/mesh_validity.h"
#include "fabrication/print_plates.h"
#include "fabrication/source_meshes.h"
#include "fabrication/stl_binary.h"
#include "fabrication/three_mf.h"

namespace squama::fab {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string file_stem(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return s;
}

// A shipped part mesh (millimetres on disk) in metres, validated.
TriMesh load_part_mesh(const fs::path& file, const std::string& source, const std::string& field) {
  if (!fs::exists(file))
    throw_user_error(source, 0, field, "mesh file " + file.string() + " does not exist");
  std::vector<NamedMesh> meshes = read_mesh_file(file);
  if (meshes.size() != 1)
    throw_user_error(source, 0, field, file.string() + " must hold exactly one mesh");
  TriMesh m = scaled(meshes.front().mesh, 1e-3);
  const SolidCheck c = check_solid(m);
  if (!c.ok())
    throw_user_error(source, 0, field,
                     file.string() + " is not a printable solid: " + c.problems());
  return m;
}

// The scale's mesh in its print frame (meshes/README.md): a flange from z = 0
// to params.scale_flange that reaches beyond the slot on every side, so the
// part cannot pass through it, and above it the plug and friction surface,
// every vertex inside the keyed slot outline of `lay` centred on the origin
// (exact, the outline being convex), so the part drops into the slot from
// above in the design orientation only.
TriMesh load_scale_mesh(const ScaleType& scale, const ChassisLayout& lay,
                        const ChassisParams& params) {
  if (scale.mesh.empty())
    throw_user_error(
        scale.source_file, 0, "mesh",
        "not set; fabrication needs the scale's printable mesh (a shape that makes its "
        "friction profile, meshes/README.md); no other type's mesh is substituted");
  TriMesh m = load_part_mesh(data_dir() / scale.mesh, scale.source_file, "mesh");
  const double f = params.scale_flange, eps = 1e-9;
  Box3 flange{{1e9, 1e9, 0}, {-1e9, -1e9, 0}}, above = flange;
  for (const Point3& p : m.vertices) {
    Box3& b = p[2] <= f + eps ? flange : above;
    for (int c = 0; c < 2; ++c)
      b.min[c] = std::min(b.min[c], p[c]), b.max[c] = std::max(b.max[c], p[c]);
  }
  const double tol = params.slot_clearance;
  if (above.max[0] - above.min[0] > scale.footprint_length_mm * 1e-3 + tol ||
      above.max[1] - above.min[1] > scale.footprint_width_mm * 1e-3 + tol)
    throw_user_error(
        scale.source_file, 0, "mesh",
        fmt::format("{} is {:.1f} x {:.1f} mm above its flange, larger than footprint_mm [{}, {}]",
                    scale.mesh, (above.max[0] - above.min[0]) * 1e3,
                    (above.max[1] - above.min[1]) * 1e3, scale.footprint_length_mm,
                    scale.footprint_width_mm));
  const double reach = 0.5e-3;  // the least bearing beyond the slot wall
  const double hx = 0.5 * lay.slot_length + reach, hy = 0.5 * lay.slot_width + reach;
  if (!(flange.min[0] <= -hx && flange.max[0] >= hx && flange.min[1] <= -hy && flange.max[1] >= hy))
    throw_user_error(
        scale.source_file, 0, "mesh",
        fmt::format("{} has no flange to hold it in its slot: its part from z = 0 to {:.1f} mm "
                    "must reach {:.1f} mm beyond the {:.1f} x {:.1f} mm slot on every side, so "
                    "the ground cannot push the scale through (see meshes/README.md)",
                    scale.mesh, f * 1e3, reach * 1e3, lay.slot_length * 1e3, lay.slot_width * 1e3));
  const double fx = scale.footprint_length_mm * 1e-3 + 2 * params.scale_flange_overhang + tol,
               fy = scale.footprint_width_mm * 1e-3 + 2 * params.scale_flange_overhang + tol;
  if (flange.max[0] - flange.min[0] > fx || flange.max[1] - flange.min[1] > fy)
    throw_user_error(
        scale.source_file, 0, "mesh",
        fmt::format("{}: its flange is {:.1f} x {:.1f} mm, wider than the footprint plus {:.1f} mm "
                    "per side: neighbouring flanges would overlap",
                    scale.mesh, (flange.max[0] - flange.min[0]) * 1e3,
                    (flange.max[1] - flange.min[1]) * 1e3, params.scale_flange_overhang * 1e3));
  const std::vector<Vec2> slot = keyed_outline(lay.slot_length, lay.slot_width, lay.slot_chamfer);
  for (const Point3& p : m.vertices)
    if (p[2] > f + eps && !inside_convex(slot, {p[0], p[1]}, 1e-9))
      throw_user_error(
          scale.source_file, 0, "mesh",
          fmt::format("{}: the plug does not fit the keyed slot: its point ({:.2f}, {:.2f}, "
                      "{:.2f}) mm is outside the footprint with both +x corners chamfered "
                      "by {:.1f} mm (see meshes/README.md)",
                      scale.mesh, p[0] * 1e3, p[1] * 1e3, p[2] * 1e3, params.key_chamfer * 1e3));
  return m;
}

BomPart part_entry(const std::string& name, const std::string& kind, const std::string& file,
                   int count, const TriMesh& mm) {
  return {name,
          kind,
          file,
          count,
          projected_top_area(mm),
          signed_volume(mm),
          static_cast<int>(mm.triangles.size()),
          ""};
}

}  // namespace

FabricationResult fabricate(const Project& project, const ScaleLibrary& scales,
                            const std::vector<double>& orientation, const ChassisParams& params) {
  const Clock::time_point t_all = Clock::now();
  SQUAMA_ASSERT(orientation.size() == project.links.size(), "one orientation per link");
  FabricationResult r;
  r.bom.project = project.name;
  std::map<std::string, TriMesh> scale_mesh;  // by scale id, metres
  std::vector<TriMesh> chassis_m, link_scale;
  std::set<std::string> stems;
  for (size_t i = 0; i < project.links.size(); ++i) {
    const Clock::time_point t0 = Clock::now();
    const Link& link = project.links[i];
    const ScaleType& scale = scales.at(link.scale);
    const ChassisLayout lay =
        layout_chassis(project, static_cast<int>(i), orientation[i], scale, params);
    if (!scale_mesh.count(scale.id)) scale_mesh[scale.id] = load_scale_mesh(scale, lay, params);
    const TriMesh plate = chassis_plate_mesh(lay, params);
    const TriMesh mm = to_file_millimetres(plate);
    require_solid(mm, "chassis of link '" + link.name + "'");
    const std::string stem = file_stem(link.name) + "_chassis";
    if (!stems.insert(stem).second)
      throw_user_error(project.source_file, link.line, "link '" + link.name + "'",
                       "its file name " + stem + ".stl collides with another link's");
    const std::string file = "stl/" + stem + ".stl";
    r.files.emplace_back(file, stl_binary_bytes({stem, mm}));
    r.bom.parts.push_back(part_entry(stem, "chassis", file, 1, mm));
    r.bom.parts.back().material = "PLA";
    int holes = 0;
    for (const Mount& m : lay.mounts) holes += static_cast<int>(m.holes.size());
    r.bom.links.push_back({link.name, scale.id, std::round(rad_to_deg(lay.orientation) * 1e6) / 1e6,
                           static_cast<int>(lay.slots.size()), lay.grid_slots, lay.dropped_edge,
                           lay.dropped_mount, holes});
    r.layouts.push_back(lay);
    r.chassis_mm.push_back(mm);
    chassis_m.push_back(plate);
    link_scale.push_back(scale_mesh[scale.id]);
    r.timing.push_back({link.name, seconds_since(t0)});
  }
  std::map<std::string, TriMesh> scale_mm;  // by scale id, as written
  for (const auto& [id, mesh] : scale_mesh) {
    int count = 0;
    for (size_t i = 0; i < project.links.size(); ++i)
      if (project.links[i].scale == id) count += static_cast<int>(r.layouts[i].slots.size());
    const TriMesh mm = to_file_millimetres(mesh);
    require_solid(mm, "scale part '" + id + "'");
    const std::string file = "stl/" + file_stem(id) + ".stl";
    if (!stems.insert(file_stem(id)).second)
      throw_user_error(scales.at(id).source_file, 0, "id",
                       "file name " + file + " collides with a chassis file");
    r.files.emplace_back(file, stl_binary_bytes({id, mm}));
    r.bom.parts.push_back(part_entry(id, "scale", file, count, mm));
    scale_mm[id] = mm;
    r.bom.parts.back().material = scales.at(id).material.empty()
                                      ? "not given (scales/" + id + ".toml: material)"
                                      : scales.at(id).material;
  }
  const TriMesh servo =
      load_part_mesh(data_dir() / "meshes" / "servo_lx16a.stl", "meshes/servo_lx16a.stl", "mesh");
  if (!project.joints.empty()) {
    BomPart part = part_entry("LX-16A servo", "servo", "", static_cast<int>(project.joints.size()),
                              to_file_millimetres(servo));
    part.printed_area_mm2 = 0.0;  // bought, not printed; volume is its envelope's
    r.bom.parts.push_back(part);
  }
  for (const Joint& j : project.joints)
    r.bom.servos.push_back(
        {j.name, project.links[j.parent].name, project.links[j.child].name, j.servo_id});

  r.assembly =
      assembly_meshes({&project, &r.layouts, &chassis_m, &link_scale, &servo, params.scale_flange});
  for (const NamedMesh& m : r.assembly) require_solid(m.mesh, "assembly part '" + m.name + "'");
  std::vector<PrintedPart> printed;
  size_t chassis = 0;
  for (const BomPart& p : r.bom.parts) {
    if (p.kind == "chassis") printed.push_back({p.name, r.chassis_mm[chassis++], 1});
    if (p.kind == "scale") printed.push_back({p.name, scale_mm.at(p.name), p.count});
  }
  const std::vector<PrintPlate> plates =
      arrange_plates(printed, params.bed_x * 1e3, params.bed_y * 1e3, params.bed_gap * 1e3);
  r.bom.bed_x_mm = params.bed_x * 1e3;
  r.bom.bed_y_mm = params.bed_y * 1e3;
  for (size_t k = 0; k < plates.size(); ++k) {
    BomPlate entry{fmt::format("plates/plate_{}.3mf", k + 1), {}};
    for (int src : plates[k].source) {
      if (entry.parts.empty() || entry.parts.back().first != printed[src].name)
        entry.parts.emplace_back(printed[src].name, 0);
      ++entry.parts.back().second;
    }
    r.files.emplace_back(entry.file, three_mf_bytes(plates[k].parts));
    r.bom.plates.push_back(std::move(entry));
  }
  std::vector<ThreeMfPart> objects;
  for (const NamedMesh& m : r.assembly)
    objects.push_back({m.name, m.mesh, !is_bought_part(m.name)});
  r.files.emplace_back("assembly.3mf", three_mf_bytes(objects));
  r.files.emplace_back("bom.json", bom_json(r.bom));
  r.files.emplace_back("bom.md", bom_markdown(r.bom));
  r.total_seconds = seconds_since(t_all);
  return r;
}

void write_fabrication(const FabricationResult& result, const fs::path& out) {
  std::error_code ec;
  const bool fresh = !fs::exists(out, ec) || (fs::is_directory(out, ec) && fs::is_empty(out, ec));
  if (!fresh) {
    if (!fs::is_directory(out, ec))
      throw UserError(out.string() + ": exists and is not a directory");
    for (const auto& [rel, bytes] : result.files) write_file_atomic(out / rel, bytes);
    return;
  }
  fs::path stage = out;
  stage += ".staging-" + std::to_string(::getpid());
  fs::remove_all(stage, ec);
  for (const auto& [rel, bytes] : result.files) write_file_atomic(stage / rel, bytes);
  fs::remove(out, ec);  // an empty directory, if any
  fs::rename(stage, out, ec);
  if (ec) {
    fs::remove_all(stage);
    throw UserError(out.string() + ": cannot create output directory: " + ec.message());
  }
}

std::vector<std::string> write_source_meshes(const fs::path& dir) {
  std::vector<std::string> names;
  for (const SourceMesh& s : source_meshes()) {
    const TriMesh mm = to_file_millimetres(s.mesh);
    require_solid(mm, "source mesh " + s.file);
    write_file_atomic(dir / s.file, stl_binary_bytes({s.file, mm}));
    names.push_back(s.file);
  }
  return names;
}

}  // namespace squama::fab
