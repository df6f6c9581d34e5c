#include "engine/parsing/project_reader.h"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "engine/io/did_you_mean.h"
#include "engine/io/toml_table.h"
#include "engine/model/topology.h"
#include "engine/friction/friction_polygon.h"
#include "engine/model/codesign_method.h"
#include "engine/model/enum_names.h"
#include "engine/model/model_limits.h"
#include "engine/model/rest_pose.h"
#include "engine/parsing/terrain_reader.h"
#include "engine/parsing/world_reader.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

Vec2 read_vec2(TomlTable& t, const std::string& key, Vec2 fallback) {
  if (!t.has(key)) {
    t.allow(key);
    return fallback;
  }
  std::vector<double> v = t.numbers_fixed(key, 2);
  return {v[0], v[1]};
}

// [x, y] or [x, y, z] [m]; z (the hinge's height in the link frame) into `z`.
Vec2 read_anchor(TomlTable& t, const std::string& key, Vec2 fallback, double& z) {
  if (!t.has(key)) {
    t.allow(key);
    return fallback;
  }
  std::vector<double> v = t.numbers(key);
  if (v.size() != 2 && v.size() != 3)
    t.fail(key, fmt::format("needs [x, y] or [x, y, z] in metres (got {} numbers)", v.size()));
  if (v.size() == 3) {
    if (std::abs(v[2]) > 1.0) t.fail(key, fmt::format("height z must be within +-1 m (got {})", v[2]));
    z = v[2];
  }
  return {v[0], v[1]};
}

std::vector<std::string> link_names(const Project& p) {
  std::vector<std::string> names;
  for (const auto& l : p.links) names.push_back(l.name);
  return names;
}

int find_link(TomlTable& t, const std::string& key, const Project& p) {
  std::string name = t.string(key);
  int i = p.link_index(name);
  if (i < 0)
    t.fail(key, fmt::format("no link named '{}'{}; links: {}", name, did_you_mean(name, link_names(p)),
                            quoted_list(link_names(p))));
  return i;
}

void read_header(TomlTable& root, Project& p) {
  if (auto h = root.subtable("project")) {
    p.name = h->string_or("name", "");
    p.description = h->string_or("description", "");
    h->finish();
  }
}

void read_links(TomlTable& root, Project& p, const ScaleLibrary& scales) {
  std::vector<TomlTable> links = root.table_array("link");
  if (links.empty())
    throw_user_error(p.source_file, 0, "link", "a project needs at least one [[link]] table");
  std::set<std::string> seen;
  for (TomlTable& t : links) {
    if (p.links.size() == kMaxLinks)
      t.fail_table(fmt::format("a robot has at most {} links (the planar kernel's storage); this is link {}",
                               kMaxLinks, kMaxLinks + 1));
    Link l;
    l.line = t.line();
    l.name = t.string("name");
    if (l.name.empty()) t.fail("name", "must not be empty");
    if (!seen.insert(l.name).second)
      t.fail("name", fmt::format("duplicate link name '{}'", l.name));
    // Bounds a rigid body simulator can integrate (0.1 mm .. 100 m, 1 mg .. 10 t):
    // a mass of 5e-324 or a length of 1e308 gives Simbody a NaN inertia.
    auto bounded = [&](const std::string& key, double v, double lo, double hi, const char* unit) {
      if (v < lo || v > hi)
        t.fail(key, fmt::format("must be within {} .. {} {} (got {})", lo, hi, unit, v));
      return v;
    };
    l.length = bounded("length", t.positive("length"), 1e-4, 100.0, "m");
    l.width = bounded("width", t.positive("width"), 1e-4, 100.0, "m");
    l.height = bounded("height", t.positive_or("height", l.width), 1e-4, 100.0, "m");
    l.mass = bounded("mass", t.positive("mass"), 1e-6, 1e4, "kg");
    l.scale = t.string("scale");
    if (!scales.find(l.scale))
      t.fail("scale", fmt::format("unknown scale type '{}'{}; the library ({}) has: {}", l.scale,
                                  did_you_mean(l.scale, scales.ids()), scales.dir().string(),
                                  quoted_list(scales.ids())));
    l.standalone = t.boolean_or("standalone", false);
    t.finish();
    p.links.push_back(l);
  }
}

void read_joints(TomlTable& root, Project& p) {
  std::set<std::string> seen;
  std::set<long long> servo_ids;
  for (TomlTable& t : root.table_array("joint")) {
    Joint j;
    j.line = t.line();
    j.name = t.string_or("name", fmt::format("joint{}", p.joints.size() + 1));
    if (!seen.insert(j.name).second) t.fail("name", fmt::format("duplicate joint name '{}'", j.name));
    j.parent = find_link(t, "parent", p);
    j.child = find_link(t, "child", p);
    const Link& pl = p.links[j.parent];
    const Link& cl = p.links[j.child];
    j.parent_anchor = read_anchor(t, "parent_anchor", {-0.5 * pl.length, 0.0}, j.parent_anchor_z);
    j.child_anchor = read_anchor(t, "child_anchor", {0.5 * cl.length, 0.0}, j.child_anchor_z);
    auto check_anchor = [&](const char* key, Vec2 a, const Link& l) {
      if (std::abs(a.x) > 0.5 * (l.length + l.width) + 1e-12 || std::abs(a.y) > l.width + 1e-12)
        t.fail(key, fmt::format("anchor [{}, {}] m lies outside link '{}' ({} x {} m, centred "
                                "at its origin)",
                                a.x, a.y, l.name, l.length, l.width));
    };
    check_anchor("parent_anchor", j.parent_anchor, pl);
    check_anchor("child_anchor", j.child_anchor, cl);
    j.rest_angle = deg_to_rad(t.number_or("rest_angle_deg", 0.0));
    if (t.has("limits_deg")) {
      std::vector<double> lim = t.numbers_fixed("limits_deg", 2);
      if (!(lim[0] < lim[1]))
        t.fail("limits_deg",
               fmt::format("limits inverted: lower {} must be < upper {}", lim[0], lim[1]));
      if (lim[0] < -180 || lim[1] > 180)
        t.fail("limits_deg", fmt::format("limits must lie within [-180, 180] (got [{}, {}])",
                                         lim[0], lim[1]));
      j.lower = deg_to_rad(lim[0]);
      j.upper = deg_to_rad(lim[1]);
    } else {
      t.allow("limits_deg");
    }
    if (j.rest_angle < j.lower || j.rest_angle > j.upper)
      t.fail("rest_angle_deg", fmt::format("rest angle {} deg lies outside the limits [{}, {}] deg",
                                           rad_to_deg(j.rest_angle), rad_to_deg(j.lower),
                                           rad_to_deg(j.upper)));
    long long sid = t.integer_or("servo_id", static_cast<long long>(p.joints.size()) + 1);
    if (sid < 0 || sid > 253) t.fail("servo_id", fmt::format("must be in 0..253 (got {})", sid));
    if (!servo_ids.insert(sid).second)
      t.fail("servo_id", fmt::format("servo id {} is used by another joint; bus ids must be unique", sid));
    j.servo_id = static_cast<int>(sid);
    long long dir = t.integer_or("servo_direction", 1);
    if (dir != 1 && dir != -1) t.fail("servo_direction", fmt::format("must be 1 or -1 (got {})", dir));
    j.servo_direction = static_cast<int>(dir);
    long long off = t.integer_or("servo_offset", 0);
    if (off < -500 || off > 500)
      t.fail("servo_offset", fmt::format("must be in -500..500 servo units of 0.24 deg (got {})", off));
    j.servo_offset = static_cast<int>(off);
    j.kp = t.non_negative_or("kp", j.kp);
    j.ki = t.non_negative_or("ki", j.ki);
    j.kd = t.non_negative_or("kd", j.kd);
    j.torque_limit = t.positive_or("torque_limit", j.torque_limit);
    j.max_speed = deg_to_rad(t.positive_or("max_speed_deg_per_s", rad_to_deg(j.max_speed)));
    t.finish();
    p.joints.push_back(j);
  }
}

void read_simulation(TomlTable& root, Project& p, const ScaleLibrary& scales) {
  auto t = root.subtable("simulation");
  if (!t) return;
  SimulationSettings& s = p.sim;
  s.mode = value_of(sim_mode_names(), t->choice_or("mode", names(sim_mode_names()), "planar"), SimMode::planar);
  s.integrator = value_of(integrator_names(),
                          t->choice_or("integrator", names(integrator_names()), name_of(integrator_names(), s.integrator)),
                          s.integrator);
  s.engine = value_of(sim_engine_names(), t->choice_or("engine", names(sim_engine_names()), "automatic"),
                      SimEngine::automatic);
  if (s.engine == SimEngine::planar_kernel && s.mode == SimMode::contact)
    t->fail("engine", "planar_kernel steps planar mode only; contact mode (3D) runs on simbody");
  if (s.engine == SimEngine::planar_kernel && s.integrator != Integrator::implicit_euler)
    t->fail("engine", "planar_kernel steps integrator = \"implicit_euler\" only; rosenbrock2 runs on simbody");
  s.time_step = t->positive_or("time_step", s.time_step);
  if (s.time_step > 0.01 || s.time_step < 1e-5)
    t->fail("time_step", fmt::format("must be within 1e-5 .. 0.01 s (got {})", s.time_step));
  s.control_rate = t->positive_or("control_rate", s.control_rate);
  double steps = 1.0 / (s.control_rate * s.time_step);
  if (std::abs(steps - std::round(steps)) > 1e-6 || steps < 1)
    t->fail("control_rate", fmt::format("the control period 1/{} Hz must be a whole number of "
                                        "time steps of {} s",
                                        s.control_rate, s.time_step));
  s.duration = t->positive_or("duration", s.duration);
  if (s.duration / s.time_step > 1e8)
    t->fail("duration", fmt::format("{} s at {} s steps is {:.3g} steps; at most 1e8 (hours of compute)", s.duration,
                                    s.time_step, s.duration / s.time_step));
  s.gravity = t->positive_or("gravity", s.gravity);
  s.friction_eps = t->positive_or("friction_eps", s.friction_eps);
  s.friction_temperature = t->non_negative_or("friction_temperature", s.friction_temperature);
  // The same bound the simulator enforces: above it the smoothed friction of
  // some link's scale would do work (check and simulate accept the same projects).
  for (const Link& l : p.links) {
    const double most = max_dissipative_temperature(scales.at(l.scale).polygon);
    if (s.friction_temperature > most)
      t->fail("friction_temperature", fmt::format("{} is too large for scale '{}' of link '{}' (at most {:.6g} keeps "
                                                  "friction dissipative)",
                                                  s.friction_temperature, l.scale, l.name, most));
  }
  s.max_speed = t->positive_or("max_speed", s.max_speed);
  s.contact_sinkage = t->positive_or("contact_sinkage", s.contact_sinkage);
  s.contact_damping_ratio = t->positive_or("contact_damping_ratio", s.contact_damping_ratio);
  t->finish();
}

// A hinge height (an anchor's z) stacks links in 3D: contact mode only.
void check_anchor_heights(const Project& p) {
  if (p.sim.mode == SimMode::contact) return;
  if (const Joint* j = first_hinge_with_height(p))
    throw_user_error(p.source_file, j->line, "joint '" + j->name + "'." + height_field(*j),
                     "a hinge height (the anchor's third value) needs simulation.mode = \"contact\"; planar "
                     "links all lie on the ground");
}

BodyInitial read_body_initial(TomlTable& t, const BodyInitial& fallback) {
  BodyInitial b = fallback;
  b.line = t.line();
  b.position = read_vec2(t, "position", fallback.position);
  b.heading = deg_to_rad(t.number_or("heading_deg", rad_to_deg(fallback.heading)));
  b.velocity = read_vec2(t, "velocity", fallback.velocity);
  b.angular_velocity =
      deg_to_rad(t.number_or("angular_velocity_deg", rad_to_deg(fallback.angular_velocity)));
  return b;
}

void read_initial(TomlTable& root, Project& p, const Topology& topo) {
  auto t = root.subtable("initial");
  if (!t) return;
  p.initial.all = read_body_initial(*t, BodyInitial{});
  std::set<int> bodies_seen;
  for (TomlTable& b : t->table_array("body")) {
    int li = find_link(b, "link", p);
    BodyInitial bi = read_body_initial(b, BodyInitial{});
    bi.link = p.links[li].name;
    bi.link_index = li;
    if (!bodies_seen.insert(topo.body_of_link[li]).second)
      b.fail("link", fmt::format("the body containing link '{}' already has an initial entry",
                                 bi.link));
    b.finish();
    p.initial.bodies.push_back(bi);
  }
  t->finish();
}

void read_design(TomlTable& root, Project& p) {
  const size_t n = p.links.size();
  p.design.orientation.assign(n, 0.0);
  p.design.frozen.assign(n, false);
  auto t = root.subtable("design");
  if (!t) return;
  p.line_design = t->line();
  if (auto o = t->numbers_opt("orientation_deg")) {
    if (o->size() != n)
      t->fail("orientation_deg",
              fmt::format("has {} values but the robot has {} links ({}); give one orientation "
                          "per link, in link order",
                          o->size(), n, quoted_list(link_names(p))));
    for (size_t i = 0; i < n; ++i) {
      if (std::abs((*o)[i]) > 1e6)
        t->fail("orientation_deg", fmt::format("value {} ({} deg) must be within +-1e6 deg", i, (*o)[i]));
      p.design.orientation[i] = wrap_two_pi(deg_to_rad((*o)[i]));
    }
  }
  // The exact radians a run evaluated, when degrees cannot carry them bit for
  // bit (the writer adds them then); they must be the degrees' design.
  if (auto r = t->numbers_opt("orientation_rad")) {
    if (!t->has("orientation_deg")) t->fail("orientation_rad", "goes with orientation_deg, which is missing");
    if (r->size() != n)
      t->fail("orientation_rad", fmt::format("has {} values but the robot has {} links", r->size(), n));
    for (size_t i = 0; i < n; ++i) {
      if (!(std::abs(wrap_pi((*r)[i] - p.design.orientation[i])) <= deg_to_rad(1e-6)))
        t->fail("orientation_rad", fmt::format("value {} ({} rad) is not orientation_deg's {} deg", i,
                                               (*r)[i], rad_to_deg(p.design.orientation[i])));
      p.design.orientation[i] = wrap_two_pi((*r)[i]);
    }
  }
  for (const std::string& name : t->strings_or("frozen", {})) {
    int i = p.link_index(name);
    if (i < 0)
      t->fail("frozen", fmt::format("no link named '{}'{}", name, did_you_mean(name, link_names(p))));
    p.design.frozen[i] = true;
  }
  t->finish();
}

// A task's place [x, y] (m, within +-1e4), or `fallback` when absent.
Vec2 read_place(TomlTable& t, const std::string& key, Vec2 fallback) {
  if (!t.has(key)) {
    t.allow(key);
    return fallback;
  }
  std::vector<double> z = t.numbers_fixed(key, 2);
  for (double v : z)
    if (std::abs(v) > 1e4) t.fail(key, fmt::format("coordinates must be within +-1e4 m (got {})", v));
  return {z[0], z[1]};
}

void read_delivery(TomlTable& t, Project& p) {
  Task& task = p.task;
  DeliverySettings& d = task.delivery;
  const std::vector<WorldObject>& objects = p.world.objects;
  if (objects.empty())
    t.fail_table("a delivery task needs a [[world.object]] to deliver");
  std::vector<std::string> names;
  for (const WorldObject& o : objects) names.push_back(o.name);
  const std::string name = t.string_or("object", objects[0].name);
  d.object = -1;
  for (size_t k = 0; k < objects.size(); ++k)
    if (objects[k].name == name) d.object = static_cast<int>(k);
  if (d.object < 0)
    t.fail("object", fmt::format("no [[world.object]] named '{}'{}; objects: {}", name,
                                 did_you_mean(name, names), quoted_list(names)));
  if (t.has("object_distance")) {
    std::vector<double> r = t.numbers_fixed("object_distance", 2);
    if (!(r[0] > 0 && r[0] <= r[1] && r[1] <= 100))
      t.fail("object_distance", fmt::format("needs 0 < min <= max <= 100 m (got [{}, {}])", r[0], r[1]));
    d.object_distance_min = r[0];
    d.object_distance_max = r[1];
  } else {
    t.allow("object_distance");
  }
  d.object_angle = deg_to_rad(t.non_negative_or("object_angle_deg", rad_to_deg(d.object_angle)));
  if (d.object_angle > M_PI) t.fail("object_angle_deg", "must be at most 180");
  d.object_spin = deg_to_rad(t.non_negative_or("object_spin_deg", rad_to_deg(d.object_spin)));
  if (d.object_spin > M_PI) t.fail("object_spin_deg", "must be at most 180");
  d.zone = read_place(t, "zone", d.zone);
  d.zone_radius = t.positive_or("zone_radius", d.zone_radius);
  d.approach_weight = t.non_negative_or("approach_weight", d.approach_weight);
  d.delivery_weight = t.non_negative_or("delivery_weight", d.delivery_weight);
  d.completion_bonus = t.non_negative_or("completion_bonus", d.completion_bonus);
  task.episode_seconds = t.positive_or("episode_seconds", task.episode_seconds);
}

void read_ski(TomlTable& t, Project& p) {
  Task& task = p.task;
  SkiSettings& k = task.ski;
  if (p.sim.mode != SimMode::contact)
    t.fail("type", "a ski task needs simulation.mode = \"contact\" (a 3D robot on the terrain)");
  k.target = read_place(t, "target", k.target);
  if (norm(k.target) == 0.0) t.fail("target", "the target must not be the start");
  k.stop_radius = t.positive_or("stop_radius", k.stop_radius);
  k.stop_speed = t.positive_or("stop_speed", k.stop_speed);
  k.brake_radius = t.positive_or("brake_radius", k.brake_radius);
  k.progress_weight = t.non_negative_or("progress_weight", k.progress_weight);
  k.speed_weight = t.non_negative_or("speed_weight", k.speed_weight);
  k.overshoot_weight = t.non_negative_or("overshoot_weight", k.overshoot_weight);
  k.stop_bonus = t.non_negative_or("stop_bonus", k.stop_bonus);
  k.fall_penalty = t.non_negative_or("fall_penalty", k.fall_penalty);
  const double tilt = t.positive_or("fall_tilt_deg", rad_to_deg(k.fall_tilt));
  if (tilt >= 90) t.fail("fall_tilt_deg", fmt::format("must be below 90 (got {})", tilt));
  k.fall_tilt = deg_to_rad(tilt);
  task.episode_seconds = t.positive_or("episode_seconds", task.episode_seconds);
}

void read_task(TomlTable& root, Project& p) {
  auto t = root.subtable("task");
  if (!t) return;
  Task& task = p.task;
  task.type = value_of(task_type_names(), t->choice_or("type", names(task_type_names()), "none"), TaskType::none);
  if (task.type == TaskType::open_loop) {
    task.objective = value_of(objective_names(),
                              t->choice_or("objective", names(objective_names()), "forward_distance"),
                              Objective::forward_distance);
    task.direction = deg_to_rad(t->number_or("direction_deg", 0.0));
    std::set<int> joints_seen;
    std::vector<std::string> joint_names;
    for (const auto& j : p.joints) joint_names.push_back(j.name);
    for (TomlTable& g : t->table_array("gait")) {
      GaitWave w;
      std::string jn = g.string("joint");
      w.joint = p.joint_index(jn);
      if (w.joint < 0)
        g.fail("joint", fmt::format("no joint named '{}'{}; joints: {}", jn,
                                    did_you_mean(jn, joint_names), quoted_list(joint_names)));
      if (!joints_seen.insert(w.joint).second)
        g.fail("joint", fmt::format("joint '{}' already has a gait entry", jn));
      w.wave = value_of(wave_names(), g.choice_or("wave", names(wave_names()), "square"), Wave::square);
      w.amplitude = deg_to_rad(g.non_negative_or("amplitude_deg", 0.0));
      w.frequency = g.positive_or("frequency", 2.0);
      w.phase = deg_to_rad(g.number_or("phase_deg", 0.0));
      w.offset = deg_to_rad(g.number_or("offset_deg", 0.0));
      g.finish();
      task.gait.push_back(w);
    }
    if (task.gait.empty() && !p.joints.empty())
      t->fail_table("an open_loop task needs at least one [[task.gait]] entry");
  } else if (task.type == TaskType::point_navigation) {
    task.target_distance = t->non_negative_or("target_distance", 0.0);
    task.arrival_radius = t->positive_or("arrival_radius", task.arrival_radius);
    task.episode_seconds = t->positive_or("episode_seconds", task.episode_seconds);
    task.arrival_bonus = t->non_negative_or("arrival_bonus", task.arrival_bonus);
    task.targets = value_of(target_pattern_names(),
                            t->choice_or("targets", names(target_pattern_names()), "random"),
                            TargetPattern::random);
    if (task.targets == TargetPattern::line)
      task.line_angle = deg_to_rad(t->number_or("line_angle_deg", 0.0));
    else if (t->has("line_angle_deg"))
      t->fail("line_angle_deg", "applies to targets = \"line\" only");
  } else if (task.type == TaskType::delivery) {
    read_delivery(*t, p);
  } else if (task.type == TaskType::ski) {
    read_ski(*t, p);
  }
  t->finish();
}

void read_optimizer(TomlTable& root, Project& p) {
  auto t = root.subtable("optimizer");
  if (!t) return;
  OptimizerSettings& o = p.optimizer;
  std::vector<std::string> methods;  // co-design's, and nlopt for `squama design`
  for (const CodesignMethodInfo& m : codesign_methods()) methods.push_back(m.name);
  methods.push_back("nlopt");
  o.method = t->choice_or("method", methods, o.method);
  long long seed = t->integer_or("seed", 0);
  if (seed < 0) t->fail("seed", fmt::format("must be >= 0 (got {})", seed));
  o.seed = static_cast<std::uint64_t>(seed);
  o.budget_control_steps = t->integer_or("budget_control_steps", o.budget_control_steps);
  if (o.budget_control_steps <= 0)
    t->fail("budget_control_steps", fmt::format("must be > 0 (got {})", o.budget_control_steps));
  long long workers = t->integer_or("workers", 0);
  if (workers < 0 || workers > 256) t->fail("workers", "must be in 0..256 (0 = number of cores)");
  o.workers = static_cast<int>(workers);
  long long ppo = t->integer_or("ppo_iterations_per_design", o.ppo_iterations_per_design);
  if (ppo < 1) t->fail("ppo_iterations_per_design", "must be >= 1");
  o.ppo_iterations_per_design = static_cast<int>(ppo);
  long long ev = t->integer_or("eval_episodes", o.eval_episodes);
  if (ev < 1) t->fail("eval_episodes", "must be >= 1");
  o.eval_episodes = static_cast<int>(ev);
  o.external_command = t->string_or("external_command", "");
  o.external_timeout = t->positive_or("external_timeout_s", o.external_timeout);
  if (o.external_timeout > 86400) t->fail("external_timeout_s", "must be at most 86400 s (a day)");
  if (o.method == "command" && o.external_command.empty())
    t->fail("external_command", "method 'command' needs external_command (a program that reads "
                                "the problem as JSON on stdin and prints a design)");
  o.nlopt_algorithm = t->choice_or("nlopt_algorithm",
                                   {"LN_COBYLA", "LN_BOBYQA", "LN_NELDERMEAD", "LN_SBPLX",
                                    "GN_DIRECT_L", "GN_CRS2_LM", "GN_ISRES"},
                                   o.nlopt_algorithm);
  if (auto tr = t->subtable("trust_region")) {
    TrustRegionSettings& s = o.trust_region;
    // Degrees at the edge, radians inside; 0 (unset) = the command's default.
    double* sides[] = {&s.side_init, &s.side_min, &s.side_max};
    const char* names[] = {"side_init_deg", "side_min_deg", "side_max_deg"};
    for (int k = 0; k < 3; ++k) {
      const double deg = tr->positive_or(names[k], 0.0);
      if (deg > 720.0) tr->fail(names[k], fmt::format("must be at most 720 deg (got {})", deg));
      *sides[k] = deg_to_rad(deg);
    }
    auto order = [&](int a, int b) {
      if (*sides[a] > 0 && *sides[b] > 0 && *sides[a] > *sides[b])
        tr->fail_table(fmt::format("need {} <= {} (got {} and {} deg)", names[a], names[b], rad_to_deg(*sides[a]),
                                   rad_to_deg(*sides[b])));
    };
    order(1, 0);
    order(0, 2);
    order(1, 2);
    for (const char* old : {"length_init", "length_min", "length_max"})
      if (tr->has(old))
        tr->fail(old, "was replaced by side_init_deg, side_min_deg and side_max_deg (the region's sides in degrees)");
    long long st = tr->integer_or("success_tolerance", s.success_tolerance);
    long long ft = tr->integer_or("failure_tolerance", s.failure_tolerance);
    long long cand = tr->integer_or("candidates", s.candidates);
    if (st < 1) tr->fail("success_tolerance", "must be >= 1");
    if (ft < 0) tr->fail("failure_tolerance", "must be >= 0 (0 = max(4, free links))");
    if (cand < 1 || cand > 1000000) tr->fail("candidates", "must be in 1..1000000");
    s.success_tolerance = static_cast<int>(st);
    s.failure_tolerance = static_cast<int>(ft);
    s.candidates = static_cast<int>(cand);
    tr->finish();
  }
  t->finish();
}

}  // namespace

Project read_project(const std::string& file, const ScaleLibrary& scales) {
  return read_project_text(read_file(file), file, scales);
}

Project read_project_text(const std::string& text, const std::string& file,
                          const ScaleLibrary& scales) {
  toml::table doc = parse_toml_text(text, file);
  TomlTable root(doc, file, "");
  Project p;
  p.source_file = file;
  read_header(root, p);
  read_links(root, p, scales);
  read_joints(root, p);
  Topology topo = build_topology(p);
  read_simulation(root, p, scales);
  check_anchor_heights(p);
  read_initial(root, p, topo);
  read_world(root, p);
  read_terrain(root, p);
  read_design(root, p);
  read_task(root, p);
  read_optimizer(root, p);
  root.finish();
  check_world_start(p);
  return p;
}

}  // namespace squama
