// Link poses over time from a trajectory CSV (what the simulator writes as
// DIR/trajectory.csv): a column `t` (s) and, per link, `<link>_x`, `<link>_y`
// (m) and `<link>_theta` (rad); per [[world.object]] the same three columns
// under its name when the file has them (older files do not); other columns
// are ignored.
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
  std::vector<std::vector<LinkPose>> objects; // per sample, one per object; empty: not recorded

  double start() const { return time.front(); }
  double end() const { return time.back(); }
  // Poses at time t (clamped to the recorded span), linearly interpolated;
  // headings take the shorter way round.
  std::vector<LinkPose> at(double t) const;
  // Object poses at time t, the same way; empty when not recorded.
  std::vector<LinkPose> objects_at(double t) const;
  // The path of one link's origin.
  std::vector<Vec2> path(int link) const;
};

// Throws UserError (file, column) when `t` or a link's columns are missing,
// a cell is not a number, or time does not increase.
Trajectory trajectory_from_csv(const CsvTable& table, const Project& project);

}  // namespace squama
