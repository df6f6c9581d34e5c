#include "fabrication/part_files.h"

#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "engine/io/data_dir.h"
#include "engine/util/user_error.h"
#include "fabrication/assembly.h"
#include "fabrication/convex_polygon.h"
#include "fabrication/keyed_outline.h"
#include "fabrication/mesh_io.h"
#include "fabrication/mesh_validity.h"
#include "fabrication/short_edges.h"
#include "fabrication/stl_binary.h"
#include "fabrication/three_mf.h"

namespace squama::fab {

namespace fs = std::filesystem;

namespace {

// A part in its print orientation: flat side down, resting on z = 0 (mm).
TriMesh on_bed(TriMesh mm, bool flip) {
  if (flip)
    for (auto& p : mm.vertices) p = {p[0], -p[1], -p[2]};
  const double z0 = bounding_box(mm).min[2];
  for (auto& p : mm.vertices) p[2] -= z0;
  return mm;
}

// The longest stock M2 length that stays inside the stack (tip at most flush
// with the chassis bottom) and still bites at least 1.5 mm into the chassis;
// 0 when none does (cut a threaded rod to length).
int m2_length_mm(double through_mm, double chassis_mm) {
  static const int kStock[] = {4,  5,  6,  8,  10, 12, 14, 16, 18, 20,
                               22, 25, 30, 35, 40, 45, 50, 55, 60};
  int best = 0;
  for (int l : kStock)
    if (l <= through_mm + 1e-6 && l >= through_mm - chassis_mm + 1.5) best = l;
  return best;
}

}  // namespace

double density_of(const std::string& material) {
  return material.find("TPU") != std::string::npos ? kTpuDensity : kPlaDensity;
}

std::string file_stem(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return s;
}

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

TriMesh tidy(const TriMesh& metres) {
  TriMesh t = collapse_short_edges(metres, 1e-5);
  return t.triangles.size() != metres.triangles.size() && check_solid(to_file_millimetres(t)).ok()
             ? t
             : metres;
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

double PartFiles::add(const std::string& stem, const std::string& kind, const TriMesh& metres,
                      bool flip, int line) {
  const TriMesh mm = to_file_millimetres(metres);
  require_solid(mm, "part '" + stem + "'");
  if (!stems_.insert(stem).second)
    throw_user_error(project_.source_file, line, "name",
                     "the file name " + stem + ".stl collides with another part's");
  const TriMesh print = on_bed(mm, flip);
  const std::string file = "stl/" + stem + ".stl";
  r_.files.emplace_back(file, stl_binary_bytes({stem, print}));
  r_.bom.parts.push_back(part_entry(stem, kind, file, 1, print));
  r_.bom.parts.back().material = "PLA";
  printed_.push_back({stem, print, 1});
  return signed_volume(mm);
}

void PartFiles::set_last_count(int count) {
  r_.bom.parts.back().count = count;
  printed_.back().count = count;
}

void PartFiles::add_scales(const std::map<std::string, TriMesh>& scale_mesh,
                           const ScaleLibrary& scales) {
  for (const auto& [id, mesh] : scale_mesh) {
    int count = 0;
    for (size_t i = 0; i < project_.links.size(); ++i)
      if (project_.links[i].scale == id) count += static_cast<int>(r_.layouts[i].slots.size());
    const TriMesh mm = to_file_millimetres(mesh);
    require_solid(mm, "scale part '" + id + "'");
    const std::string file = "stl/" + file_stem(id) + ".stl";
    if (!stems_.insert(file_stem(id)).second)
      throw_user_error(scales.at(id).source_file, 0, "id",
                       "file name " + file + " collides with a chassis file");
    r_.files.emplace_back(file, stl_binary_bytes({id, mm}));
    r_.bom.parts.push_back(part_entry(id, "scale", file, count, mm));
    printed_.push_back({id, mm, count});
    r_.bom.parts.back().material = scales.at(id).material.empty()
                                       ? "not given (scales/" + id + ".toml: material)"
                                       : scales.at(id).material;
  }
}

void PartFiles::add_servos(const TriMesh& servo, int count) {
  if (count == 0) return;
  BomPart part = part_entry("LX-16A servo", "servo", "", count, to_file_millimetres(servo));
  part.printed_area_mm2 = 0.0;  // bought, not printed; volume is its envelope's
  r_.bom.parts.push_back(part);
}

void PartFiles::finish(const ChassisParams& params) {
  for (const NamedMesh& m : r_.assembly) require_solid(m.mesh, "assembly part '" + m.name + "'");
  const std::vector<PrintPlate> plates =
      arrange_plates(printed_, params.bed_x * 1e3, params.bed_y * 1e3, params.bed_gap * 1e3);
  r_.bom.bed_x_mm = params.bed_x * 1e3;
  r_.bom.bed_y_mm = params.bed_y * 1e3;
  for (size_t k = 0; k < plates.size(); ++k) {
    BomPlate entry{fmt::format("plates/plate_{}.3mf", k + 1), {}};
    for (int src : plates[k].source) {
      if (entry.parts.empty() || entry.parts.back().first != printed_[src].name)
        entry.parts.emplace_back(printed_[src].name, 0);
      ++entry.parts.back().second;
    }
    r_.files.emplace_back(entry.file, three_mf_bytes(plates[k].parts));
    r_.bom.plates.push_back(std::move(entry));
  }
  std::vector<ThreeMfPart> objects;
  for (const NamedMesh& m : r_.assembly) {
    objects.push_back({m.name, m.mesh, !is_bought_part(m.name)});
    r_.bom.assembly.push_back(m.name);
  }
  r_.files.emplace_back("assembly.3mf", three_mf_bytes(objects));
  r_.files.emplace_back("bom.json", bom_json(r_.bom));
  r_.files.emplace_back("bom.md", bom_markdown(r_.bom));
}

// Where no stock length fits: a rod screwed through the chassis's whole
// depth, with an M2 nut (1.6 mm) on top.
constexpr double kM2NutHeightMm = 1.6;

std::string screw_name(double through_mm, double chassis_mm) {
  const int l = m2_length_mm(through_mm, chassis_mm);
  return l > 0 ? fmt::format("M2 x {} mm screw", l)
               : fmt::format("M2 threaded rod cut to {:.0f} mm, with a nut on top",
                             std::ceil(through_mm + kM2NutHeightMm));
}

// BomLink's printed contact patch: every scale footprint (its slot less the
// clearance, less the key chamfers) as a point load at its slot centre.
void set_contact_patch(const Project& project, const Link& link, const ChassisLayout& lay,
                       const ChassisParams& c, BomLink& entry) {
  const double a = 1.0 / (2.0 * std::sqrt(3.0));
  const double sim_x = a * link.length,
               sim_y = project.sim.mode == SimMode::contact ? 0.5 * link.width : 0.0;
  entry.simulated_gyration_mm = std::sqrt(sim_x * sim_x + sim_y * sim_y) * 1e3;
  if (lay.slots.empty()) return;
  const double foot =
      (lay.slot_length - 2 * c.slot_clearance) * (lay.slot_width - 2 * c.slot_clearance) -
      lay.slot_chamfer * lay.slot_chamfer;
  entry.patch_fraction = lay.slots.size() * foot / (link.length * link.width);
  Vec2 centroid;
  for (const Slot& s : lay.slots) centroid = centroid + (1.0 / lay.slots.size()) * s.centre;
  double r2 = 0.0;
  for (const Slot& s : lay.slots)
    r2 += dot(s.centre - centroid, s.centre - centroid) / lay.slots.size();
  entry.patch_centroid_x_mm = centroid.x * 1e3;
  entry.patch_centroid_y_mm = centroid.y * 1e3;
  entry.patch_gyration_mm = std::sqrt(r2) * 1e3;
}

}  // namespace squama::fab
