#include "engine/parsing/world_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/contact/collision_world.h"
#include "engine/io/did_you_mean.h"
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
  std::vector<BodyContact> found;
  find_contacts(world, pose, std::vector<double>(p.links.size(), 0.0), found);
  for (const BodyContact& c : found) {
    if (c.separation > -1e-4) continue;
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
