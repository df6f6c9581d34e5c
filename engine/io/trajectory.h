// Link poses over time from a trajectory CSV (what the simulator writes as
// DIR/trajectory.csv): a column `t` (s) and, per link, `<link>_x`, `<link>_y`
// (m) and `<link>_theta` (rad); other columns are ignored.
#pragma once

#include <string>
#include <vector>

#include "engine/io/csv_table.h"
#include "engine/model/link_pose.h"
#include "engine/model/project.h"

namespace squama {

struct Trajectory {
  std::vector<double> time;                   // s, increasing
  std::vector<std::vector<LinkPose>> poses;   // per sample, one per link

  double start() const { return time.front(); }
  double end() const { return time.back(); }
  // Poses at time t (clamped to the recorded span), linearly interpolated;
  // headings take the shorter way round.
  std::vector<LinkPose> at(double t) const;
  // The path of one link's origin.
  std::vector<Vec2> path(int link) const;
};

// Throws UserError (file, column) when `t` or a link's columns are missing,
// a cell is not a number, or time does not increase.
Trajectory trajectory_from_csv(const CsvTable& table, const Project& project);

}  // namespace squama
