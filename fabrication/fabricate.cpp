#include "fabrication/fabricate.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "engine/io/data_dir.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/check.h"
#include "engine/util/user_error.h"
#include "fabrication/assembly.h"
#include "fabrication/chassis_mesh.h"
#include "fabrication/convex_polygon.h"
#include "fabrication/leg_plan.h"
#include "fabrication/legged_fabrication.h"
#include "fabrication/link_stack.h"
#include "fabrication/lx16a.h"
#include "fabrication/mesh_io.h"
#include "fabrication/mesh_validity.h"
#include "fabrication/part_files.h"
#include "fabrication/source_meshes.h"
#include "fabrication/stl_binary.h"

namespace squama::fab {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

FabricationResult fabricate(const Project& project, const ScaleLibrary& scales,
                            const std::vector<double>& orientation, const ChassisParams& params) {
  SQUAMA_ASSERT(orientation.size() == project.links.size(), "one orientation per link");
  if (is_legged(project)) return fabricate_legged(project, scales, orientation, params);
  const Clock::time_point t_all = Clock::now();
  FabricationResult r;
  r.bom.project = project.name;
  r.plan = plan_robot(project, params);
  std::map<std::string, TriMesh> scale_mesh;  // by scale id, metres
  std::vector<TriMesh> link_scale;
  std::vector<std::vector<NamedMesh>> link_parts(project.links.size());
  PartFiles files(project, r);
  for (size_t i = 0; i < project.links.size(); ++i) {
    const Clock::time_point t0 = Clock::now();
    const Link& link = project.links[i];
    const LinkPlan& plan = r.plan.links[i];
    const ScaleType& scale = scales.at(link.scale);
    const ChassisLayout lay = layout_chassis(project, plan, orientation[i], scale, params);
    if (!scale_mesh.count(scale.id)) scale_mesh[scale.id] = load_scale_mesh(scale, lay, params);
    const std::pair<const char*, TriMesh> parts[] = {
        {"chassis", tidy(chassis_plate_mesh(lay, plan, params))},
        {"bottom_panel", tidy(bottom_panel_mesh(lay, plan, params))},
        {"body", tidy(body_mesh(plan, params))},
        {"upper_panel", tidy(upper_panel_mesh(plan, params))},
        {"top_cover", tidy(top_cover_mesh(plan, params))}};
    double printed_mm3 = 0.0;
    const size_t chassis_index = files.size();
    for (const auto& [part, mesh] : parts) {
      printed_mm3 += files.add(file_stem(link.name) + "_" + part, part, mesh, false, link.line);
      link_parts[i].push_back({part, mesh});
    }
    r.chassis_mm.push_back(files.print_mesh(chassis_index));  // the chassis, as written
    for (size_t k = 0; k < plan.caps.size(); ++k) {  // printed roof down: no bridge over the pockets
      const std::string part = plan.caps.size() == 1 ? "servo_cap" : "servo_cap_" + std::to_string(k + 1);
      const TriMesh cap = tidy(servo_cap_mesh(plan, static_cast<int>(k), params));
      printed_mm3 +=
          files.add(file_stem(link.name) + "_" + part, "servo_cap", cap, true, link.line);
      link_parts[i].push_back({part, cap});
    }
    BomLink entry{link.name, scale.id, std::round(rad_to_deg(lay.orientation) * 1e6) / 1e6,
                  static_cast<int>(lay.slots.size()), lay.grid_slots, lay.dropped_edge,
                  lay.dropped_keepout, static_cast<int>(plan.screws.size())};
    entry.outline_area_mm2 = polygon_area(plan.outline) * 1e6;
    entry.alignment_rings = static_cast<int>(plan.rings.size());
    set_contact_patch(project, link, lay, params, entry);
    entry.bay_volume_mm3 = plan.cavity.empty()
                               ? 0.0
                               : polygon_area(plan.cavity) * (plan.z.body_top - plan.z.bottom_top) * 1e9;
    const double scale_mm3 = signed_volume(scale_mesh[scale.id]) * 1e9 * lay.slots.size();
    entry.printed_mass_g = printed_mm3 * kPlaDensity + scale_mm3 * density_of(scale.material);
    entry.servo_mass_g = plan.seats.size() * lx16a::kMass * 1e3;
    r.bom.links.push_back(entry);
    r.layouts.push_back(lay);
    link_scale.push_back(scale_mesh[scale.id]);
    r.timing.push_back({link.name, seconds_since(t0)});
  }
  std::vector<std::vector<NamedMesh>> joint_parts(project.joints.size());
  for (size_t j = 0; j < project.joints.size(); ++j) {
    const Joint& joint = project.joints[j];
    const TriMesh adapter = tidy(horn_adapter_mesh(project, r.plan, static_cast<int>(j), params));
    double mm3 = files.add(file_stem(joint.name) + "_horn_adapter", "horn_adapter", adapter, true,
                           joint.line);
    joint_parts[j].push_back({"horn_adapter", adapter});
    std::vector<TriMesh> spacers = adapter_spacers(project, r.plan, static_cast<int>(j), params);
    for (TriMesh& m : spacers) m = tidy(m);
    for (size_t k = 0; k < spacers.size(); ++k) {
      joint_parts[j].push_back({"spacer_" + std::to_string(k + 1), spacers[k]});
      mm3 += signed_volume(spacers[k]) * 1e9;
    }
    // One file printed as many times as there are spacers, or one each where
    // one stands on a servo cap and is shorter.
    auto height = [](const TriMesh& m) { const Box3 b = bounding_box(m); return b.max[2] - b.min[2]; };
    bool same = true;
    for (const TriMesh& m : spacers) same = same && std::abs(height(m) - height(spacers.front())) < 1e-9;
    if (!spacers.empty() && same) {
      files.add(file_stem(joint.name) + "_spacer", "spacer", spacers.front(), false, joint.line);
      files.set_last_count(static_cast<int>(spacers.size()));
    } else {
      for (size_t k = 0; k < spacers.size(); ++k)
        files.add(file_stem(joint.name) + "_spacer_" + std::to_string(k + 1), "spacer", spacers[k],
                  false, joint.line);
    }
    r.bom.links[joint.child].printed_mass_g += mm3 * kPlaDensity;
  }
  for (size_t i = 0; i < project.links.size(); ++i) {
    BomLink& l = r.bom.links[i];
    l.ballast_g = project.links[i].mass * 1e3 - l.printed_mass_g - l.servo_mass_g;
  }
  files.add_scales(scale_mesh, scales);
  const TriMesh servo =
      load_part_mesh(data_dir() / "meshes" / "servo_lx16a.stl", "meshes/servo_lx16a.stl", "mesh");
  files.add_servos(servo, static_cast<int>(project.joints.size()));
  // Screws: every link's stack screws (the ones clamping a horn adapter run
  // through it and its bosses too), and four per horn.
  std::map<std::string, int> screws;
  for (size_t i = 0; i < project.links.size(); ++i) {
    const LinkPlan& plan = r.plan.links[i];
    std::vector<std::pair<Vec2, double>> clamped;  // screw, the adapter's top
    for (size_t j = 0; j < project.joints.size(); ++j)
      if (project.joints[j].child == static_cast<int>(i))
        for (Vec2 s : adapter_screws(project, r.plan, static_cast<int>(j)))
          clamped.emplace_back(s, r.plan.links[project.joints[j].parent].z.horn_top + params.adapter_thickness);
    for (Vec2 s : plan.cap_screws) clamped.emplace_back(s, plan.cap_top);
    for (Vec2 s : plan.screws) {
      double through = plan.z.top;
      for (const auto& [c, top] : clamped)
        if (norm(c - s) < 1e-9) through = std::max(through, top);
      ++screws[screw_name(through * 1e3, params.plate_thickness * 1e3)];
    }
  }
  if (!project.joints.empty()) screws["M2 x 6 mm screw"] += 4 * static_cast<int>(project.joints.size());
  for (const auto& [name, count] : screws) r.bom.parts.push_back({name, "screw", "", count, 0, 0, 0, "steel"});
  for (const Joint& j : project.joints)
    r.bom.servos.push_back(
        {j.name, project.links[j.parent].name, project.links[j.child].name, j.servo_id});

  r.assembly = assembly_meshes({&project, &r.plan, &r.layouts, &link_parts, &link_scale, &joint_parts,
                                &servo, params.scale_flange, {}});
  r.link_parts = std::move(link_parts);
  r.joint_parts = std::move(joint_parts);
  r.link_scale = std::move(link_scale);
  r.scale_flange = params.scale_flange;
  files.finish(params);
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
