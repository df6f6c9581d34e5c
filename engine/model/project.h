// The in-memory project: robot, simulation settings, initial state, design,
// task and optimizer, as read from one TOML file (engine/parsing/project_reader.h).
// SI units throughout; angles in radians.
#pragma once

#include "engine/util/default_equality.h"

#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/terrain.h"
#include "engine/model/world.h"
#include "engine/util/vec2.h"

namespace squama {

struct Link {
  std::string name;
  double length = 0.1;  // m, along the link's +x
  double width = 0.02;  // m, along +y
  double height = 0.02;  // m, along +z
  double mass = 0.1;    // kg
  std::string scale;    // scale type id
  bool standalone = false;  // may be connected to nothing (its own body)
  int line = 0;

  SQUAMA_DEFAULT_EQUALITY(Link);
};

struct Joint {
  std::string name;
  int parent = -1;  // link indices
  int child = -1;
  Vec2 parent_anchor;  // m, in the parent link frame
  Vec2 child_anchor;   // m, in the child link frame
  double rest_angle = 0.0;  // rad: initial joint angle and servo centre
  double lower = -2.0944;   // rad, joint limits (LX-16A: +-120 deg)
  double upper = 2.0944;
  int servo_id = 1;      // bus id 0..253
  int servo_direction = 1;  // +1: positive joint angle = increasing servo position
  int servo_offset = 0;     // servo position units (0.24 deg) added to centre 500
  double kp = 5.0;       // N*m/rad
  double ki = 0.0;       // N*m/(rad*s)
  double kd = 0.02;      // N*m*s/rad
  double torque_limit = 1.67;  // N*m (LX-16A stall ~17 kg*cm)
  double max_speed = 5.24;     // rad/s (LX-16A ~0.2 s / 60 deg)
  int line = 0;
  // m: the hinge's height in each link's frame (the third value of the
  // anchors; contact mode only). A child hung below its parent on a leg has
  // parent_anchor_z < 0: the ski robot's boards under its body.
  double parent_anchor_z = 0.0;
  double child_anchor_z = 0.0;

  SQUAMA_DEFAULT_EQUALITY(Joint);
};

enum class SimMode { planar, contact };
// The fixed-step scheme (engine/sim/): implicit_euler is first order, one
// force evaluation per step; rosenbrock2 is Verwer et al.'s ROS2 (second order
// for any Jacobian, L-stable), two force evaluations on one factorization.
enum class Integrator { implicit_euler, rosenbrock2 };
// Which engine steps the model (engine/sim/): squama's planar kernel
// (engine/sim/kernel/, planar mode with implicit_euler only) or Simbody, the
// engine of record. automatic resolves by resolved_engine() below.
enum class SimEngine { automatic, planar_kernel, simbody };

struct SimulationSettings {
  SimMode mode = SimMode::planar;
  Integrator integrator = Integrator::implicit_euler;
  SimEngine engine = SimEngine::automatic;  // [simulation] engine; automatic when not given
  double time_step = 1e-3;      // s, the integrator's step
  double control_rate = 2.0;    // Hz
  double duration = 10.0;       // s, default length of a simulation
  double gravity = 9.81;        // m/s^2
  double friction_eps = 0.01;   // m/s, speed regularization
  // Softmax temperature of the smoothed friction support (0 = the exact,
  // discontinuous rule). 0.01 keeps the 1 ms step within 1% of an 8x smaller
  // one on the Fig. 2 robot and stays within ~3% of the exact rule's limit.
  double friction_temperature = 0.01;
  double max_speed = 50.0;      // m/s, divergence guard
  // contact mode: penalty ground contact
  double contact_sinkage = 0.0005;     // m, static penetration under a link's weight
  double contact_damping_ratio = 0.7;  // of critical, per contact point

  SQUAMA_DEFAULT_EQUALITY(SimulationSettings);
};

// Pose and rigid-body velocity of one body, given for one of its links.
struct BodyInitial {
  std::string link;  // empty: the default for every body
  int link_index = -1;
  Vec2 position;                // m, world
  double heading = 0.0;         // rad
  Vec2 velocity;                // m/s, of the named link's centre
  double angular_velocity = 0.0;  // rad/s, whole body
  int line = 0;

  SQUAMA_DEFAULT_EQUALITY(BodyInitial);
};

struct InitialState {
  BodyInitial all;                  // applies to every body without its own entry
  std::vector<BodyInitial> bodies;  // per-body overrides

  SQUAMA_DEFAULT_EQUALITY(InitialState);
};

struct Design {
  std::vector<double> orientation;  // rad, one per link, in [0, 2pi)
  std::vector<bool> frozen;         // one per link

  SQUAMA_DEFAULT_EQUALITY(Design);
};

enum class Wave { square, sine };

struct GaitWave {
  int joint = -1;
  Wave wave = Wave::square;
  double amplitude = 0.0;  // rad
  double frequency = 2.0;  // Hz
  double phase = 0.0;      // rad
  double offset = 0.0;     // rad, added to the joint's rest angle

  SQUAMA_DEFAULT_EQUALITY(GaitWave);
};

enum class TaskType { none, open_loop, point_navigation, delivery, ski };
// Point navigation's targets: each one body length (target_distance) from
// wherever the head arrives, in a uniformly random direction; or fixed
// points along a straight line from the head's start (paper Sec. 8.2, point
// tracking), target k at (k + 1) target_distance.
enum class TargetPattern { random, line };
enum class Objective { forward_distance, turning, rotation, displacement };

// Object delivery (paper Sec. 8.1, Fig. 8): a [[world.object]] starts at a
// seeded random place in front of the robot and must be pushed into a zone.
// Places are in the frame of the head link's initial pose (x ahead).
struct DeliverySettings {
  int object = 0;                           // index into world.objects
  double object_distance_min = 0.15;        // m, head centre to object start
  double object_distance_max = 0.25;        // m
  double object_angle = M_PI / 6;           // rad, uniform within +- of straight ahead
  double object_spin = M_PI;                // rad, start heading uniform within +- of its own
  Vec2 zone{0.8, 0.0};                      // m, the zone's centre
  double zone_radius = 0.15;                // m, object frame origin within it: delivered
  double approach_weight = 0.5;  // reward per body length the head closes on the object
  double delivery_weight = 1.0;  // reward per body length the object closes on the zone
  double completion_bonus = 5.0;

  SQUAMA_DEFAULT_EQUALITY(DeliverySettings);
};

// Skiing (paper Sec. 8.1, Fig. 1), contact mode on a [terrain]: the robot
// starts at rest and must reach `target` (in the frame of the head link's
// initial pose, x ahead) and stop there. Reward per control step, distances
// over the body length L, speed v of the head link [m/s]:
//   progress_weight (d before - d after) / L
//   - speed_weight (v / L) dt            while d < brake_radius
//   - overshoot_weight (o after - o before) / L, o = the distance past the
//     target line (through the target, across the start-target direction)
//   + stop_bonus once d < stop_radius and v < stop_speed (the episode ends)
//   - fall_penalty on a fall (the episode ends): the head's tilt from the
//     terrain normal under it beyond fall_tilt, or the head touching the terrain.
struct SkiSettings {
  Vec2 target{1.5, 0.0};        // m
  double stop_radius = 0.15;    // m
  double stop_speed = 0.05;     // m/s
  double brake_radius = 0.5;    // m
  double progress_weight = 1.0;
  double speed_weight = 0.5;
  double overshoot_weight = 2.0;
  double stop_bonus = 5.0;
  double fall_penalty = 2.0;
  double fall_tilt = 0.6981317007977318;  // rad (40 deg)

  SQUAMA_DEFAULT_EQUALITY(SkiSettings);
};

// Tasks a closed-loop policy is trained on (train, eval, codesign).
inline bool is_policy_task(TaskType t) {
  return t == TaskType::point_navigation || t == TaskType::delivery || t == TaskType::ski;
}

struct Task {
  TaskType type = TaskType::none;
  // open loop
  std::vector<GaitWave> gait;
  Objective objective = Objective::forward_distance;
  double direction = 0.0;  // rad, for Objective::displacement
  // point navigation
  double target_distance = 0.0;  // m; 0 = one body length
  double arrival_radius = 0.05;  // m
  double episode_seconds = 30.0;
  double arrival_bonus = 1.0;
  TargetPattern targets = TargetPattern::random;
  double line_angle = 0.0;  // rad, the line's direction from the initial heading
  // delivery (episode_seconds as above)
  DeliverySettings delivery;
  // ski (episode_seconds as above)
  SkiSettings ski;

  SQUAMA_DEFAULT_EQUALITY(Task);
};

// Sides of the trust region [rad] on the circle of each free link's
// orientation ([optimizer.trust_region] side_*_deg); 0 = the command's
// default (design/trust_region.h: search_region_defaults, codesign_region_defaults).
struct TrustRegionSettings {
  double side_init = 0.0;
  double side_min = 0.0;
  double side_max = 0.0;
  int success_tolerance = 3;
  int failure_tolerance = 0;  // 0 = max(4, number of free links)
  int candidates = 1000;

  SQUAMA_DEFAULT_EQUALITY(TrustRegionSettings);
};

struct OptimizerSettings {
  std::string method = "trust_region";
  std::uint64_t seed = 0;
  long long budget_control_steps = 1'000'000;
  int workers = 0;  // 0 = number of cores
  int ppo_iterations_per_design = 2;
  int eval_episodes = 4;
  std::string external_command;      // method "command": the design proposer (a shell command line)
  double external_timeout = 120.0;   // s, per proposal
  std::string nlopt_algorithm = "LN_COBYLA";
  TrustRegionSettings trust_region;

  SQUAMA_DEFAULT_EQUALITY(OptimizerSettings);
};

// The file name of a task type ("none", "open_loop", "point_navigation").
const char* task_type_name(TaskType type);

// The engine that steps these settings: an explicit choice as given, and
// automatic as the planar kernel in planar mode with implicit_euler, Simbody
// otherwise (contact mode, rosenbrock2). planar_kernel with contact mode or
// rosenbrock2 is refused where projects are read.
SimEngine resolved_engine(const SimulationSettings& sim);

struct Project {
  std::string name;
  std::string description;
  std::string source_file;
  std::vector<Link> links;
  std::vector<Joint> joints;
  SimulationSettings sim;
  WorldSettings world;  // planar mode: obstacles and self-collision
  InitialState initial;
  Design design;
  Task task;
  OptimizerSettings optimizer;
  int line_design = 0;
  Terrain terrain;  // contact mode: the ground (flat by default)

  int link_index(const std::string& name) const;
  int joint_index(const std::string& name) const;
  double total_length() const;
  // The head is link 0 (point navigation places targets from it); the body
  // length is the longest chain of links from the head through the joints
  // (sum of their lengths): a chain's total length, a Y's head + body + one
  // arm. Targets sit one body length away; rewards count body lengths.
  double body_length() const;
  double total_mass() const;

  // Field-wise; includes source lines and file (clear them to compare content).
  SQUAMA_DEFAULT_EQUALITY(Project);
};

}  // namespace squama
