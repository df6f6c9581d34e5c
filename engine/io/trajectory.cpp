#include "engine/io/trajectory.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/util/angles.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

std::vector<LinkPose> interpolated(const std::vector<double>& time,
                                   const std::vector<std::vector<LinkPose>>& poses, double t) {
  if (t <= time.front()) return poses.front();
  if (t >= time.back()) return poses.back();
  size_t hi = static_cast<size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin());
  size_t lo = hi - 1;
  double w = (t - time[lo]) / (time[hi] - time[lo]);
  std::vector<LinkPose> out(poses[lo].size());
  for (size_t i = 0; i < out.size(); ++i) {
    const LinkPose& a = poses[lo][i];
    const LinkPose& b = poses[hi][i];
    out[i] = {a.x + w * (b.x - a.x), a.y + w * (b.y - a.y),
              a.theta + w * wrap_pi(b.theta - a.theta)};
  }
  return out;
}

}  // namespace

std::vector<LinkPose> Trajectory::at(double t) const { return interpolated(time, poses, t); }

std::vector<LinkPose> Trajectory::objects_at(double t) const {
  return objects.empty() ? std::vector<LinkPose>{} : interpolated(time, objects, t);
}

std::vector<Vec2> Trajectory::path(int link) const {
  std::vector<Vec2> p;
  p.reserve(poses.size());
  for (const auto& sample : poses) p.push_back(sample[link].origin());
  return p;
}

Trajectory trajectory_from_csv(const CsvTable& table, const Project& project) {
  auto need = [&](const std::string& name) {
    int c = table.column(name);
    if (c < 0)
      throw_user_error(table.file, 1, "header",
                       fmt::format("no column '{}' (a trajectory needs t and <link>_x, <link>_y, "
                                   "<link>_theta for every link)",
                                   name));
    for (size_t r = 0; r < table.rows.size(); ++r)
      if (!std::isfinite(table.rows[r][c]))
        throw_user_error(table.file, table.row_lines[r], name, "not a finite number");
    return c;
  };
  int tc = need("t");
  std::vector<int> cols;
  for (const Link& l : project.links)
    for (const char* suffix : {"_x", "_y", "_theta"}) cols.push_back(need(l.name + suffix));
  // Objects only when the file records every one of them.
  std::vector<int> object_cols;
  bool objects = !project.world.objects.empty();
  for (const WorldObject& o : project.world.objects)
    for (const char* suffix : {"_x", "_y", "_theta"}) objects = objects && table.column(o.name + suffix) >= 0;
  if (objects)
    for (const WorldObject& o : project.world.objects)
      for (const char* suffix : {"_x", "_y", "_theta"}) object_cols.push_back(need(o.name + suffix));
  if (table.rows.empty()) throw_user_error(table.file, 0, "", "the trajectory has no rows");
  Trajectory tr;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    if (!tr.time.empty() && !(row[tc] > tr.time.back()))
      throw_user_error(table.file, table.row_lines[r], "t",
                       fmt::format("time must increase (got {} after {})", row[tc], tr.time.back()));
    tr.time.push_back(row[tc]);
    std::vector<LinkPose> sample(project.links.size());
    for (size_t i = 0; i < sample.size(); ++i)
      sample[i] = {row[cols[3 * i]], row[cols[3 * i + 1]], row[cols[3 * i + 2]]};
    tr.poses.push_back(std::move(sample));
    if (objects) {
      std::vector<LinkPose> placed(project.world.objects.size());
      for (size_t i = 0; i < placed.size(); ++i)
        placed[i] = {row[object_cols[3 * i]], row[object_cols[3 * i + 1]], row[object_cols[3 * i + 2]]};
      tr.objects.push_back(std::move(placed));
    }
  }
  return tr;
}

}  // namespace squama
