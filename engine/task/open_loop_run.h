// Runs a project's open-loop gait and records what `squama simulate` writes:
// a sampled trajectory and a summary (displacement, path length, heading).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/model/rest_pose.h"
#include "engine/sim/simulator.h"

namespace squama {

struct TrajectorySample {
  double t = 0.0;
  Vec2 com;
  double heading = 0.0;  // rad, unwrapped mass-weighted circular mean of link headings
  std::vector<double> joint_angles;
  std::vector<LinkPose> links;
  std::vector<LinkPose> objects;  // per [[world.object]], its frame's pose
};

struct RunSummary {
  Vec2 initial_com, final_com;
  double com_displacement = 0.0;   // m, |final - initial|
  double com_path_length = 0.0;    // m, along the sampled path
  double forward_distance = 0.0;   // m, displacement along the initial heading
  double heading_change = 0.0;     // rad, unwrapped
  double heading_dot = 0.0;        // cos of the heading change (paper's turning objective)
  long sim_steps = 0;
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
};

struct OpenLoopRun {
  std::vector<TrajectorySample> samples;
  RunSummary summary;
};

// Simulates `seconds` of the project's open-loop gait (or holds the rest
// angles when the task has none) from the initial state with the
// simulator's design (it calls sim.reset() first), sampling every
// `sample_period` seconds (rounded to whole steps; <= 0: no samples beyond
// the first and last).
OpenLoopRun run_open_loop(Simulator& sim, double seconds, double sample_period);

// Mass-weighted circular mean of link headings [rad] in (-pi, pi].
double body_heading(const Project& project, const std::vector<LinkPose>& links);

// trajectory.csv: t, com_x, com_y, heading_rad, <joint>_rad..., <link>_x, <link>_y, <link>_theta...
std::string trajectory_csv(const Project& project, const std::vector<TrajectorySample>& samples);
nlohmann::json summary_json(const RunSummary& summary);

}  // namespace squama
