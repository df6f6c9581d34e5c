#include "fabrication/legged_fabrication.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "engine/io/data_dir.h"
#include "engine/util/angles.h"
#include "fabrication/chassis_mesh.h"
#include "fabrication/convex_polygon.h"
#include "fabrication/leg_parts.h"
#include "fabrication/leg_plan.h"
#include "fabrication/lx16a.h"
#include "fabrication/part_files.h"

namespace squama::fab {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A board's part in the body frame at the joint's rest angle.
TriMesh board_in_body(const TriMesh& board_frame, const Joint& j, const BoardPlan& b) {
  const Vec2 origin = j.parent_anchor - rotate(b.axis, j.rest_angle);
  return transformed(board_frame, j.rest_angle, {origin.x, origin.y, b.bottom_z});
}

}  // namespace

FabricationResult fabricate_legged(const Project& project, const ScaleLibrary& scales,
                                   const std::vector<double>& orientation,
                                   const ChassisParams& params) {
  const Clock::time_point t_all = Clock::now();
  FabricationResult r;
  r.bom.project = project.name;
  const LeggedPlan plan = plan_legged(project, params);
  const int n = static_cast<int>(project.links.size());
  const Link& body = project.links[plan.body.link];
  r.plan.links.resize(n);
  r.layouts.resize(n);
  r.link_parts.resize(n);
  r.joint_parts.resize(project.joints.size());
  r.link_scale.resize(n);
  r.bom.links.resize(n);
  PartFiles files(project, r);
  std::map<std::string, TriMesh> scale_mesh;  // by scale id, metres
  // Parts placed for the assembly, body frame (metres): the boards' chassis
  // bottoms at their rest height, lifted at the end so they stand on z = 0.
  std::vector<NamedMesh> placed;

  // The body: tray, lid, and every leg with its retainer and servo.
  const Clock::time_point t_body = Clock::now();
  const std::string body_stem = file_stem(body.name);
  double body_mm3 = 0.0;
  const TriMesh tray = tidy(body_tray_mesh(body, plan, params));
  const TriMesh lid = tidy(body_lid_mesh(body, plan, params));
  body_mm3 += files.add(body_stem + "_body", "body", tray, false, body.line);
  body_mm3 += files.add(body_stem + "_lid", "lid", lid, true, body.line);
  r.link_parts[plan.body.link] = {{"body", tray}, {"lid", lid}};
  placed.push_back({body_stem + "_body", tray});
  placed.push_back({body_stem + "_lid", lid});
  const TriMesh servo =
      load_part_mesh(data_dir() / "meshes" / "servo_lx16a.stl", "meshes/servo_lx16a.stl", "mesh");
  for (const LegPlan& leg : plan.legs) {
    const Joint& j = project.joints[leg.joint];
    const std::string stem = file_stem(j.name);
    const TriMesh leg_part = tidy(leg_mesh(body, leg, params));
    const TriMesh retainer = tidy(retainer_mesh(leg, params));
    body_mm3 += files.add(stem + "_leg", "leg", leg_part, true,
                          j.line);  // flange down: no bridge over the pocket
    body_mm3 += files.add(stem + "_retainer", "retainer", retainer, false, j.line);
    r.joint_parts[leg.joint] = {{"leg", leg_part}, {"retainer", retainer}};
    placed.push_back({stem + "_leg", leg_part});
    placed.push_back({stem + "_retainer", retainer});
    placed.push_back({"servo_" + stem, seated_upside_down(servo, leg)});
  }
  BomLink& be = r.bom.links[plan.body.link];
  be.name = body.name;
  be.scale = body.scale;
  be.outline_area_mm2 = body.length * body.width * 1e6;
  be.printed_mass_g = body_mm3 * kPlaDensity;
  be.servo_mass_g = plan.legs.size() * lx16a::kMass * 1e3;
  be.screws = static_cast<int>(plan.body.lid_screws.size());
  r.timing.push_back({body.name, seconds_since(t_body)});

  // The boards: chassis with scale slots, top cover with the horn's seat.
  for (const BoardPlan& b : plan.boards) {
    const Clock::time_point t0 = Clock::now();
    const Link& link = project.links[b.link];
    const Joint& j = project.joints[b.joint];
    const ScaleType& scale = scales.at(link.scale);
    const ChassisLayout lay = layout_chassis(project, b.plan, orientation[b.link], scale, params);
    if (!scale_mesh.count(scale.id)) scale_mesh[scale.id] = load_scale_mesh(scale, lay, params);
    const TriMesh chassis = tidy(chassis_plate_mesh(lay, b.plan, params));
    const TriMesh cover = tidy(board_cover_mesh(lay, b, params));
    const std::string stem = file_stem(link.name);
    const size_t chassis_index = files.size();
    double mm3 = files.add(stem + "_chassis", "chassis", chassis, false, link.line);
    mm3 += files.add(stem + "_top_cover", "top_cover", cover, false, link.line);
    r.chassis_mm.push_back(files.print_mesh(chassis_index));
    r.plan.links[b.link] = b.plan;
    r.layouts[b.link] = lay;
    r.link_parts[b.link] = {{"chassis", chassis}, {"top_cover", cover}};
    r.link_scale[b.link] = scale_mesh[scale.id];
    placed.push_back({stem + "_chassis", board_in_body(chassis, j, b)});
    placed.push_back({stem + "_top_cover", board_in_body(cover, j, b)});
    for (size_t k = 0; k < lay.slots.size(); ++k)
      placed.push_back({fmt::format("{}_scale_{}", stem, k + 1),
                        board_in_body(mounted_scale(scale_mesh[scale.id], lay.slots[k],
                                                    lay.thickness + params.scale_flange),
                                      j, b)});
    BomLink& e = r.bom.links[b.link];
    e = {link.name,
         scale.id,
         std::round(rad_to_deg(lay.orientation) * 1e6) / 1e6,
         static_cast<int>(lay.slots.size()),
         lay.grid_slots,
         lay.dropped_edge,
         lay.dropped_keepout,
         static_cast<int>(b.plan.screws.size())};
    e.outline_area_mm2 = polygon_area(b.plan.outline) * 1e6;
    e.alignment_rings = static_cast<int>(b.plan.rings.size());
    set_contact_patch(project, link, lay, params, e);
    const double scale_mm3 = signed_volume(scale_mesh[scale.id]) * 1e9 * lay.slots.size();
    e.printed_mass_g = mm3 * kPlaDensity + scale_mm3 * density_of(scale.material);
    r.timing.push_back({link.name, seconds_since(t0)});
  }
  for (int i = 0; i < n; ++i) {
    BomLink& l = r.bom.links[i];
    l.ballast_g = project.links[i].mass * 1e3 - l.printed_mass_g - l.servo_mass_g;
  }
  files.add_scales(scale_mesh, scales);
  files.add_servos(servo, static_cast<int>(project.joints.size()));
  // Screws: the lid's into the tray's bosses, per leg its flange's (up from
  // the floor) and its retainer's, per board its corner screws and the
  // horn's four (up through the cover).
  std::map<std::string, int> screws;
  screws[screw_name((plan.body.lid + 6e-3) * 1e3, 6.0)] +=
      static_cast<int>(plan.body.lid_screws.size());
  for (const LegPlan& leg : plan.legs) {
    screws[screw_name((plan.body.floor + 3e-3) * 1e3, 3.0)] +=
        static_cast<int>(leg.flange_screws.size());
    screws[screw_name((leg.retainer_thickness + 4e-3) * 1e3, 4.0)] +=
        static_cast<int>(leg.retainer_screws.size());
  }
  for (const BoardPlan& b : plan.boards) {
    screws[screw_name(b.plan.z.top * 1e3, params.plate_thickness * 1e3)] +=
        static_cast<int>(b.plan.screws.size());
    screws["M2 x 8 mm screw"] +=
        4;  // the horn's, through the cover and its seat less the head's counterbore
  }
  for (const auto& [name, count] : screws)
    r.bom.parts.push_back({name, "screw", "", count, 0, 0, 0, "steel"});
  for (const Joint& j : project.joints)
    r.bom.servos.push_back(
        {j.name, project.links[j.parent].name, project.links[j.child].name, j.servo_id});

  // The assembly, standing on the lowest board's chassis bottom, in mm.
  double lift = 0.0;
  for (const BoardPlan& b : plan.boards) lift = std::max(lift, -b.bottom_z);
  for (const NamedMesh& m : placed)
    r.assembly.push_back({m.name, to_file_millimetres(transformed(m.mesh, 0.0, {0, 0, lift}))});
  r.scale_flange = params.scale_flange;
  files.finish(params);
  r.total_seconds = seconds_since(t_all);
  return r;
}

}  // namespace squama::fab
