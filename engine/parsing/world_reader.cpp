#include "engine/parsing/world_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/contact/collision_world.h"
#include "engine/io/did_you_mean.h"
#include "engine/model/maze_route.h"
#include "engine/model/model_limits.h"
#include "engine/model/rest_pose.h"
#include "engine/util/angles.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

std::vector<std::array<int, 2>> read_pairs(TomlTable& t, const std::string& key, const Project& p) {
  std::vector<std::string> names;
  for (const Link& l : p.links) names.push_back(l.name);
  std::vector<std::array<int, 2>> out;
  for (const TomlTable::StringPair& pair : t.string_pairs(key)) {
    int ends[2];
    const std::string* given[2] = {&pair.first, &pair.second};
    for (int k = 0; k < 2; ++k) {
      ends[k] = p.link_index(*given[k]);
      if (ends[k] < 0)
        throw_user_error(t.file(), pair.line, t.field(key),
                         fmt::format("no link named '{}'{}; links: {}", *given[k],
                                     did_you_mean(*given[k], names), quoted_list(names)));
    }
    if (ends[0] == ends[1])
      throw_user_error(t.file(), pair.line, t.field(key),
                       fmt::format("pairs two different links; got '{}' twice", pair.first));
    out.push_back({std::min(ends[0], ends[1]), std::max(ends[0], ends[1])});
  }
  return out;
}

Vec2 read_point(TomlTable& t, const std::string& key) {
  std::vector<double> v = t.numbers_fixed(key, 2);
  for (double x : v)
    if (std::abs(x) > 1e4)
      t.fail(key, fmt::format("coordinates must be within +-1e4 m (got {})", x));
  return {v[0], v[1]};
}

// One part's shape fields (box: size; capsule: length, radius) from `t`.
ObjectPart read_part_shape(TomlTable& t, const std::string& shape) {
  ObjectPart part;
  auto side = [&](const std::string& key, double v) {
    if (!(v >= 1e-3 && v <= 100))
      t.fail(key, fmt::format("must be within 1e-3 .. 100 m (got {})", v));
    return v;
  };
  if (shape == "box") {
    part.shape = PartShape::box;
    std::vector<double> size = t.numbers_fixed("size", 2);
    part.size = {side("size", size[0]), side("size", size[1])};
  } else {
    part.shape = PartShape::capsule;
    part.length = t.non_negative_or("length", 0.0);
    if (part.length > 100)
      t.fail("length", fmt::format("must be at most 100 m (got {})", part.length));
    part.radius = side("radius", t.positive("radius"));
  }
  return part;
}

WorldObject read_object(TomlTable& o, const Project& p, const WorldSettings& w) {
  WorldObject ob;
  ob.line = o.line();
  ob.name = o.string("name");
  if (ob.name.empty()) o.fail("name", "must not be empty");
  for (const WorldObject& other : w.objects)
    if (other.name == ob.name) o.fail("name", fmt::format("duplicate object name '{}'", ob.name));
  if (p.link_index(ob.name) >= 0) o.fail("name", fmt::format("'{}' already names a link", ob.name));
  const std::string shape = o.choice_or("shape", {"box", "capsule", "compound"}, "box");
  if (shape == "compound") {
    for (TomlTable& part : o.table_array("part")) {
      ObjectPart pt = read_part_shape(part, part.choice_or("shape", {"box", "capsule"}, "box"));
      pt.center = part.has("center") ? read_point(part, "center") : Vec2{};
      if (!part.has("center")) part.allow("center");
      pt.angle = deg_to_rad(part.number_or("angle_deg", 0.0));
      part.finish();
      ob.parts.push_back(pt);
    }
    if (ob.parts.empty())
      o.fail("shape", "a compound object needs at least one [[world.object.part]]");
    if (ob.parts.size() > 16) o.fail("part", "a compound object has at most 16 parts");
  } else {
    ob.parts.push_back(read_part_shape(o, shape));
  }
  ob.mass = o.positive("mass");
  if (ob.mass < 1e-6 || ob.mass > 1e4)
    o.fail("mass", fmt::format("must be within 1e-6 .. 1e4 kg (got {})", ob.mass));
  ob.friction = o.positive_or("friction", ob.friction);
  if (ob.friction > 10) o.fail("friction", fmt::format("must be at most 10 (got {})", ob.friction));
  ob.position = read_point(o, "position");
  ob.heading = deg_to_rad(o.number_or("heading_deg", 0.0));
  ob.velocity = o.has("velocity") ? read_point(o, "velocity") : Vec2{};
  if (!o.has("velocity")) o.allow("velocity");
  ob.angular_velocity = deg_to_rad(o.number_or("angular_velocity_deg", 0.0));
  o.finish();
  return ob;
}

}  // namespace

void read_world(TomlTable& root, Project& p) {
  auto t = root.subtable("world");
  if (!t) {
    if (p.sim.mode == SimMode::contact) p.world.self_collision = false;
    return;
  }
  WorldSettings& w = p.world;
  w.line = t->line();
  const bool contact = p.sim.mode == SimMode::contact;
  w.self_collision = t->boolean_or("self_collision", !contact);
  if (contact && w.self_collision)
    t->fail("self_collision",
            "body contact is planar only: contact mode (simulation.mode = \"contact\") has "
            "ground contact alone; set self_collision = false or use planar mode");
  w.ignore_pairs = read_pairs(*t, "ignore_pairs", p);
  w.collide_pairs = read_pairs(*t, "collide_pairs", p);
  w.contact_stiffness = t->positive_or("contact_stiffness", w.contact_stiffness);
  if (w.contact_stiffness < 1e2 || w.contact_stiffness > 1e9)
    t->fail("contact_stiffness",
            fmt::format("must be within 1e2 .. 1e9 N/m (got {})", w.contact_stiffness));
  w.contact_damping_ratio = t->non_negative_or("contact_damping_ratio", w.contact_damping_ratio);
  if (w.contact_damping_ratio > 10)
    t->fail("contact_damping_ratio",
            fmt::format("must be at most 10 (got {})", w.contact_damping_ratio));
  w.friction = t->non_negative_or("friction", w.friction);
  if (w.friction > 10) t->fail("friction", fmt::format("must be at most 10 (got {})", w.friction));
  for (TomlTable& o : t->table_array("obstacle")) {
    if (contact)
      o.fail_table(
          "obstacles are planar only: contact mode (simulation.mode = \"contact\") has a flat "
          "ground alone");
    Obstacle ob;
    ob.line = o.line();
    ob.shape = o.choice_or("shape", {"box", "segment"}, "box") == "box" ? ObstacleShape::box
                                                                        : ObstacleShape::segment;
    if (ob.shape == ObstacleShape::box) {
      ob.center = read_point(o, "center");
      std::vector<double> size = o.numbers_fixed("size", 2);
      for (double s : size)
        if (!(s >= 1e-4 && s <= 1e4))
          o.fail("size", fmt::format("each side must be within 1e-4 .. 1e4 m (got {})", s));
      ob.size = {size[0], size[1]};
      ob.angle = deg_to_rad(o.number_or("angle_deg", 0.0));
    } else {
      ob.from = read_point(o, "from");
      ob.to = read_point(o, "to");
      if (norm(ob.to - ob.from) < 1e-4)
        o.fail("to", "a segment needs two ends at least 0.1 mm apart");
    }
    o.finish();
    w.obstacles.push_back(ob);
  }
  for (TomlTable& o : t->table_array("object")) {
    if (contact)
      o.fail_table(
          "objects are planar only: contact mode (simulation.mode = \"contact\") has a flat ground "
          "alone");
    if (w.objects.size() == kMaxObjects)
      o.fail_table(fmt::format("a world has at most {} objects (the planar kernel's storage); this is object {}",
                               kMaxObjects, kMaxObjects + 1));
    w.objects.push_back(read_object(o, p, w));
  }
  if (auto g = t->subtable("grid")) {
    if (contact)
      g->fail_table(
          "a wall grid is planar only: contact mode (simulation.mode = \"contact\") has a flat "
          "ground alone");
    WallGrid& grid = w.grid;
    grid.line = g->line();
    grid.cell = g->positive("cell");
    if (grid.cell < 1e-3 || grid.cell > 100)
      g->fail("cell", fmt::format("must be within 1e-3 .. 100 m (got {})", grid.cell));
    grid.origin = g->has("origin") ? read_point(*g, "origin") : Vec2{};
    if (!g->has("origin")) g->allow("origin");
    grid.rows = g->strings_or("rows", {});
    if (grid.rows.empty())
      g->fail("rows", "needs at least one row, e.g. rows = [\"#####\", \"#S.E#\", \"#####\"]");
    int starts = 0, exits = 0;
    for (size_t r = 0; r < grid.rows.size(); ++r) {
      const std::string& row = grid.rows[r];
      if (row.size() != grid.rows[0].size())
        g->fail("rows",
                fmt::format("row {} has {} cells but row 0 has {}; every row needs the same width",
                            r, row.size(), grid.rows[0].size()));
      for (size_t c = 0; c < row.size(); ++c) {
        const char ch = row[c];
        if (ch != '#' && ch != '.' && ch != ' ' && ch != 'S' && ch != 'E')
          g->fail("rows",
                  fmt::format(
                      "row {} column {}: '{}' is not a cell ('#' wall; '.', ' ' free; 'S' start, "
                      "'E' exit)",
                      r, c, ch));
        starts += ch == 'S';
        exits += ch == 'E';
      }
    }
    if (starts > 1 || exits > 1)
      g->fail(
          "rows",
          fmt::format("has {} 'S' and {} 'E' cells; a grid marks at most one start and one exit",
                      starts, exits));
    if (grid.row_count() * grid.column_count() > 1000000)
      g->fail("rows", "has more than 1e6 cells");
    const std::optional<GridCell> start = find_cell(grid, 'S'), exit = find_cell(grid, 'E');
    if (start && exit && grid_path(grid, *start, *exit).empty())
      g->fail("rows", fmt::format("has no path of free cells from 'S' (row {}, column {}) to 'E' "
                                  "(row {}, column {}); open a wall cell between them",
                                  start->row, start->column, exit->row, exit->column));
    g->finish();
  }
  t->finish();
}

void check_world_start(const Project& p) {
  if (p.sim.mode == SimMode::contact) return;
  const CollisionWorld world = build_collision_world(p);
  if (world.empty()) return;
  std::vector<Pose2> pose;
  for (const LinkPose& l : rest_poses(p)) pose.push_back(pose2(l.origin(), l.theta));
  for (const WorldObject& o : p.world.objects)
    pose.push_back(pose2(o.position + rotate(object_mass(o).com, o.heading), o.heading));
  std::vector<BodyContact> found;
  find_contacts(world, pose, std::vector<double>(pose.size(), 0.0), found);
  const int n = static_cast<int>(p.links.size());
  auto body_name = [&](int body) {
    return body < n ? fmt::format("link '{}'", p.links[body].name)
                    : fmt::format("object '{}'", p.world.objects[body - n].name);
  };
  for (const BodyContact& c : found) {
    if (c.separation > -1e-4) continue;
    if (c.a >= n || c.b >= n) {
      // An object in anything: name the object's own line.
      const int k = (c.a >= n ? c.a : c.b) - n;
      const std::string other =
          c.b < 0 ? (world.static_obstacle[-1 - c.b] >= static_cast<int>(p.world.obstacles.size())
                         ? std::string("a wall of the grid")
                         : fmt::format("obstacle {}", world.static_obstacle[-1 - c.b] + 1))
                  : body_name(c.a >= n ? c.b : c.a);
      throw_user_error(
          p.source_file, p.world.objects[k].line, fmt::format("world.object[{}]", k + 1),
          fmt::format("object '{}' overlaps {} by {:.1f} mm at the start; move it (position)",
                      p.world.objects[k].name, other, -1e3 * c.separation));
    }
    const Link& a = p.links[c.a];
    if (c.b < 0) {
      const int k = world.static_obstacle[-1 - c.b];
      const bool wall = k >= static_cast<int>(p.world.obstacles.size());
      throw_user_error(
          p.source_file, wall ? p.world.grid.line : p.world.obstacles[k].line,
          wall ? std::string("world.grid") : fmt::format("world.obstacle[{}]", k + 1),
          fmt::format(
              "{} overlaps link '{}' by {:.1f} mm at the start (the rest pose of [initial]); "
              "move the {} or the robot",
              wall ? "a wall" : "the obstacle", a.name, -1e3 * c.separation,
              wall ? "grid" : "obstacle"));
    }
    const Link& b = p.links[c.b];
    throw_user_error(
        p.source_file, p.world.line > 0 ? p.world.line : b.line, "world.ignore_pairs",
        fmt::format(
            "links '{}' and '{}' overlap by {:.1f} mm at the rest pose, and they may touch; "
            "add [\"{}\", \"{}\"] to world.ignore_pairs if they share a mount, or change "
            "the rest angles",
            a.name, b.name, -1e3 * c.separation, a.name, b.name));
  }
}

}  // namespace squama
