#include "engine/parsing/project_writer.h"

#include <fmt/format.h>

#include <utility>

#include "engine/io/toml_format.h"
#include "engine/model/enum_names.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"

namespace squama {

namespace {

// [x, y], or [x, y, z] when the hinge has a height.
std::string toml_anchor(Vec2 a, double z) {
  if (z == 0.0) return toml_vec2(a);
  return "[" + toml_number(a.x) + ", " + toml_number(a.y) + ", " + toml_number(z) + "]";
}

double to_rad(double deg) {
  return deg_to_rad(deg);
}
double to_wrapped_rad(double deg) {
  return wrap_two_pi(deg_to_rad(deg));
}
std::string deg(double rad) {
  return toml_number(exact_degrees(rad, to_rad));
}

// Appends `key = value` lines.
struct Out {
  std::string text;
  void section(const std::string& header) { text += "\n" + header + "\n"; }
  void kv(const std::string& key, const std::string& value) { text += key + " = " + value + "\n"; }
  void num(const std::string& key, double v) { kv(key, toml_number(v)); }
  void integer(const std::string& key, long long v) { kv(key, fmt::format("{}", v)); }
  void str(const std::string& key, const std::string& v) { kv(key, toml_string(v)); }
  void boolean(const std::string& key, bool v) { kv(key, v ? "true" : "false"); }
};

const char* wave_name(Wave w) {
  return name_of(wave_names(), w);
}
const char* objective_name(Objective o) {
  return name_of(objective_names(), o);
}

void write_body_initial(Out& o, const BodyInitial& b) {
  o.kv("position", toml_vec2(b.position));
  o.kv("heading_deg", deg(b.heading));
  o.kv("velocity", toml_vec2(b.velocity));
  o.kv("angular_velocity_deg", deg(b.angular_velocity));
}

void write_robot(Out& o, const Project& p) {
  for (const Link& l : p.links) {
    o.section("[[link]]");
    o.str("name", l.name);
    o.num("length", l.length);
    o.num("width", l.width);
    o.num("height", l.height);
    o.num("mass", l.mass);
    o.str("scale", l.scale);
    if (l.standalone) o.boolean("standalone", true);
  }
  auto link_name = [&](int i) {
    return i >= 0 && i < static_cast<int>(p.links.size()) ? p.links[i].name : std::string("?");
  };
  for (const Joint& j : p.joints) {
    o.section("[[joint]]");
    o.str("name", j.name);
    o.str("parent", link_name(j.parent));
    o.str("child", link_name(j.child));
    o.kv("parent_anchor", toml_anchor(j.parent_anchor, j.parent_anchor_z));
    o.kv("child_anchor", toml_anchor(j.child_anchor, j.child_anchor_z));
    o.kv("rest_angle_deg", deg(j.rest_angle));
    o.kv("limits_deg", "[" + deg(j.lower) + ", " + deg(j.upper) + "]");
    o.integer("servo_id", j.servo_id);
    o.num("kp", j.kp);
    o.num("ki", j.ki);
    o.num("kd", j.kd);
    o.num("torque_limit", j.torque_limit);
    o.kv("max_speed_deg_per_s", deg(j.max_speed));
  }
}

std::string name_pairs(const Project& p, const std::vector<std::array<int, 2>>& pairs) {
  std::string out = "[";
  for (size_t i = 0; i < pairs.size(); ++i)
    out += (i ? ", " : "") + toml_strings({p.links[pairs[i][0]].name, p.links[pairs[i][1]].name});
  return out + "]";
}

void write_terrain(Out& o, const Terrain& t) {
  if (t.flat() && t.line == 0) return;
  o.section("[terrain]");
  o.num("slope_deg", rad_to_deg(t.slope));
  o.num("downhill_deg", rad_to_deg(t.downhill));
  if (t.relief == Relief::grid) {
    o.str("relief", "grid");
    o.kv("rows", std::to_string(t.rows));
    o.kv("cols", std::to_string(t.cols));
    o.num("cell", t.cell);
    o.kv("origin", toml_vec2(t.origin));
    std::string h = "[";
    for (size_t i = 0; i < t.heights.size(); ++i) h += (i ? ", " : "") + toml_number(t.heights[i]);
    o.kv("heights", h + "]");
  } else if (t.relief == Relief::noise) {
    o.str("relief", "noise");
    o.num("amplitude", t.amplitude);
    o.num("wavelength", t.wavelength);
    o.kv("seed", std::to_string(t.seed));
  }
}

void write_world(Out& o, const Project& p) {
  const WorldSettings& w = p.world;
  o.section("[world]");
  o.boolean("self_collision", w.self_collision);
  o.kv("ignore_pairs", name_pairs(p, w.ignore_pairs));
  o.kv("collide_pairs", name_pairs(p, w.collide_pairs));
  o.num("contact_stiffness", w.contact_stiffness);
  o.num("contact_damping_ratio", w.contact_damping_ratio);
  o.num("friction", w.friction);
  if (!w.grid.empty()) {
    o.section("[world.grid]");
    o.num("cell", w.grid.cell);
    o.kv("origin", toml_vec2(w.grid.origin));
    o.kv("rows", toml_strings(w.grid.rows));
  }
  for (const WorldObject& ob : w.objects) {
    o.section("[[world.object]]");
    o.str("name", ob.name);
    o.str("shape", "compound");
    o.num("mass", ob.mass);
    o.num("friction", ob.friction);
    o.kv("position", toml_vec2(ob.position));
    o.kv("heading_deg", deg(ob.heading));
    o.kv("velocity", toml_vec2(ob.velocity));
    o.kv("angular_velocity_deg", deg(ob.angular_velocity));
    for (const ObjectPart& part : ob.parts) {
      o.section("[[world.object.part]]");
      o.str("shape", part.shape == PartShape::box ? "box" : "capsule");
      o.kv("center", toml_vec2(part.center));
      o.kv("angle_deg", deg(part.angle));
      if (part.shape == PartShape::box) {
        o.kv("size", toml_vec2(part.size));
      } else {
        o.num("length", part.length);
        o.num("radius", part.radius);
      }
    }
  }
  for (const Obstacle& ob : w.obstacles) {
    o.section("[[world.obstacle]]");
    if (ob.shape == ObstacleShape::box) {
      o.str("shape", "box");
      o.kv("center", toml_vec2(ob.center));
      o.kv("size", toml_vec2(ob.size));
      o.kv("angle_deg", deg(ob.angle));
    } else {
      o.str("shape", "segment");
      o.kv("from", toml_vec2(ob.from));
      o.kv("to", toml_vec2(ob.to));
    }
  }
}

void write_settings(Out& o, const Project& p) {
  const SimulationSettings& s = p.sim;
  o.section("[simulation]");
  o.str("mode", name_of(sim_mode_names(), s.mode));
  o.str("integrator", name_of(integrator_names(), s.integrator));
  if (s.engine != SimEngine::automatic) o.str("engine", name_of(sim_engine_names(), s.engine));
  const std::pair<const char*, double> numbers[] = {
      {"time_step", s.time_step},       {"control_rate", s.control_rate},
      {"duration", s.duration},         {"gravity", s.gravity},
      {"friction_eps", s.friction_eps}, {"friction_temperature", s.friction_temperature},
      {"max_speed", s.max_speed},       {"contact_sinkage", s.contact_sinkage},
      {"contact_damping_ratio", s.contact_damping_ratio}};
  for (const auto& [key, value] : numbers) o.num(key, value);
  write_world(o, p);
  write_terrain(o, p.terrain);

  o.section("[initial]");
  write_body_initial(o, p.initial.all);
  for (const BodyInitial& b : p.initial.bodies) {
    o.section("[[initial.body]]");
    o.str("link", b.link);
    write_body_initial(o, b);
  }

  o.section("[design]");
  std::vector<std::string> orientation, radians, frozen;
  bool exact = true;  // some radians have no degrees that convert back to them
  for (double d : p.design.orientation) {
    const double deg = exact_degrees(d, to_wrapped_rad);
    exact = exact && to_wrapped_rad(deg) == d;
    orientation.push_back(toml_number(deg));
    radians.push_back(toml_number(d));
  }
  auto list = [](const std::vector<std::string>& v) {
    std::string out = "[";
    for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
    return out + "]";
  };
  o.kv("orientation_deg", list(orientation));
  if (!exact) o.kv("orientation_rad", list(radians));
  for (size_t i = 0; i < p.design.frozen.size() && i < p.links.size(); ++i)
    if (p.design.frozen[i]) frozen.push_back(p.links[i].name);
  o.kv("frozen", toml_strings(frozen));
}

void write_task(Out& o, const Project& p) {
  const Task& t = p.task;
  o.section("[task]");
  o.str("type", task_type_name(t.type));
  if (t.type == TaskType::open_loop) {
    o.str("objective", objective_name(t.objective));
    o.kv("direction_deg", deg(t.direction));
    for (const GaitWave& w : t.gait) {
      o.section("[[task.gait]]");
      bool known = w.joint >= 0 && w.joint < static_cast<int>(p.joints.size());
      o.str("joint", known ? p.joints[w.joint].name : "?");
      o.str("wave", wave_name(w.wave));
      o.kv("amplitude_deg", deg(w.amplitude));
      o.num("frequency", w.frequency);
      o.kv("phase_deg", deg(w.phase));
      o.kv("offset_deg", deg(w.offset));
    }
  } else if (t.type == TaskType::point_navigation) {
    o.num("target_distance", t.target_distance);
    o.num("arrival_radius", t.arrival_radius);
    o.num("episode_seconds", t.episode_seconds);
    o.num("arrival_bonus", t.arrival_bonus);
    o.str("targets", name_of(target_pattern_names(), t.targets));
    if (t.targets == TargetPattern::line) o.kv("line_angle_deg", deg(t.line_angle));
  } else if (t.type == TaskType::delivery) {
    const DeliverySettings& d = t.delivery;
    o.str("object", p.world.objects.at(static_cast<size_t>(d.object)).name);
    o.kv("object_distance",
         "[" + toml_number(d.object_distance_min) + ", " + toml_number(d.object_distance_max) + "]");
    o.kv("object_angle_deg", deg(d.object_angle));
    o.kv("object_spin_deg", deg(d.object_spin));
    o.kv("zone", "[" + toml_number(d.zone.x) + ", " + toml_number(d.zone.y) + "]");
    o.num("zone_radius", d.zone_radius);
    o.num("episode_seconds", t.episode_seconds);
    o.num("approach_weight", d.approach_weight);
    o.num("delivery_weight", d.delivery_weight);
    o.num("completion_bonus", d.completion_bonus);
  } else if (t.type == TaskType::ski) {
    const SkiSettings& k = t.ski;
    o.kv("target", toml_vec2(k.target));
    o.num("stop_radius", k.stop_radius);
    o.num("stop_speed", k.stop_speed);
    o.num("brake_radius", k.brake_radius);
    o.num("episode_seconds", t.episode_seconds);
    o.num("progress_weight", k.progress_weight);
    o.num("speed_weight", k.speed_weight);
    o.num("overshoot_weight", k.overshoot_weight);
    o.num("stop_bonus", k.stop_bonus);
    o.num("fall_penalty", k.fall_penalty);
    o.kv("fall_tilt_deg", deg(k.fall_tilt));
  }
}

void write_optimizer(Out& o, const Project& p) {
  const OptimizerSettings& s = p.optimizer;
  o.section("[optimizer]");
  o.str("method", s.method);
  const std::pair<const char*, long long> integers[] = {
      {"seed", static_cast<long long>(s.seed)},
      {"budget_control_steps", s.budget_control_steps},
      {"workers", s.workers},
      {"ppo_iterations_per_design", s.ppo_iterations_per_design},
      {"eval_episodes", s.eval_episodes}};
  for (const auto& [key, value] : integers) o.integer(key, value);
  o.str("external_command", s.external_command);
  o.num("external_timeout_s", s.external_timeout);
  o.str("nlopt_algorithm", s.nlopt_algorithm);
  const TrustRegionSettings& tr = s.trust_region;
  o.section("[optimizer.trust_region]");
  if (tr.side_init > 0) o.num("side_init_deg", rad_to_deg(tr.side_init));
  if (tr.side_min > 0) o.num("side_min_deg", rad_to_deg(tr.side_min));
  if (tr.side_max > 0) o.num("side_max_deg", rad_to_deg(tr.side_max));
  o.integer("success_tolerance", tr.success_tolerance);
  o.integer("failure_tolerance", tr.failure_tolerance);
  o.integer("candidates", tr.candidates);
}

}  // namespace

std::string project_to_toml(const Project& p) {
  Out o;
  o.text = "# Written by squama " SQUAMA_VERSION " (comments of the original are not kept).\n";
  o.section("[project]");
  o.str("name", p.name);
  o.str("description", p.description);
  write_robot(o, p);
  write_settings(o, p);
  write_task(o, p);
  write_optimizer(o, p);
  return o.text;
}

void write_project(const Project& project, const std::filesystem::path& file) {
  write_file_atomic(file, project_to_toml(project));
}

}  // namespace squama
