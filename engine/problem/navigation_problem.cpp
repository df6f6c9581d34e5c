#include "engine/problem/navigation_problem.h"

#include "engine/model/engine_choice.h"

#include <fmt/format.h>

#include "engine/io/design_file.h"
#include "engine/parsing/project_reader.h"
#include "engine/task/observation_layout.h"
#include "engine/util/user_error.h"

namespace squama {

ActionScaling NavigationProblem::action_scaling() const {
  std::vector<double> lo, hi;
  for (const Joint& j : project.joints) {
    lo.push_back(j.lower);
    hi.push_back(j.upper);
  }
  return joint_limit_scaling(lo, hi);
}

std::unique_ptr<Environment> NavigationProblem::make_env() const {
  return make_env(project.design.orientation);
}

std::unique_ptr<Environment> NavigationProblem::make_env(
    const std::vector<double>& orientation) const {
  auto own = std::make_shared<const SimModel>(project, scales);
  if (project.task.type == TaskType::delivery) return std::make_unique<Delivery>(*own, orientation, own);
  if (project.task.type == TaskType::ski) return std::make_unique<Ski>(*own, orientation, own);
  return std::make_unique<PointNavigation>(*own, orientation, own);
}

nlohmann::json NavigationProblem::observation_layout() const {
  return squama::observation_layout(project);
}

NavigationProblem load_navigation_problem(const std::string& project_file,
                                          const std::string& design_file,
                                          const ScaleLibrary& scales, SimEngine engine) {
  Project project = read_project(project_file, scales);
  if (!is_policy_task(project.task.type))
    throw_user_error(project_file, 0, "task.type",
                     "must be \"point_navigation\", \"delivery\" or \"ski\" to train or evaluate a policy");
  if (!design_file.empty()) apply_design_file(design_file, project);
  choose_engine(project, engine);
  return navigation_problem(std::move(project), scales);
}

NavigationProblem navigation_problem(Project project, const ScaleLibrary& scales) {
  if (!is_policy_task(project.task.type))
    throw_user_error(project.source_file, 0, "task.type",
                     "must be \"point_navigation\", \"delivery\" or \"ski\" to train or evaluate a policy");
  if (project.joints.empty())
    throw_user_error(project.source_file, 0, "joint", "a policy needs at least one joint");
  NavigationProblem p;
  p.project = std::move(project);
  p.scales = scales;
  p.model = std::make_unique<SimModel>(p.project, scales);
  return p;
}

NavTrajectory nav_trajectory_header(const Project& project) {
  NavTrajectory t;
  t.csv = project.task.type == TaskType::delivery
              ? "episode,step,t,head_x,head_y,head_theta,object_x,object_y,object_theta,zone_x,zone_y,"
                "delivered"
          : project.task.type == TaskType::ski
              ? "episode,step,t,head_x,head_y,head_theta,head_z,tilt_deg,target_x,target_y,stopped,fallen"
              : "episode,step,t,head_x,head_y,head_theta,target_x,target_y,targets_reached";
  for (const Joint& j : project.joints) t.csv += "," + j.name + "_rad";
  t.csv += "\n";
  return t;
}

void NavTrajectory::record(int episode, int step, const Environment& env) {
  std::vector<LinkPose> poses;
  std::vector<double> q;
  if (const auto* d = dynamic_cast<const Delivery*>(&env)) {
    std::vector<LinkPose> objects;
    d->simulator().link_poses(poses);
    d->simulator().joint_angles(q);
    d->simulator().object_poses(objects);
    const LinkPose& o = objects.at(static_cast<size_t>(d->simulator().model().project().task.delivery.object));
    csv += fmt::format("{},{},{:.4f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{}", episode, step,
                       d->simulator().time(), poses[0].x, poses[0].y, poses[0].theta, o.x, o.y, o.theta,
                       d->zone().x, d->zone().y, d->delivered() ? 1 : 0);
  } else if (const auto* k = dynamic_cast<const Ski*>(&env)) {
    std::vector<double> heights;
    k->simulator().link_poses(poses);
    k->simulator().link_heights(heights);
    k->simulator().joint_angles(q);
    csv += fmt::format("{},{},{:.4f},{:.6f},{:.6f},{:.6f},{:.6f},{:.3f},{:.6f},{:.6f},{},{}", episode, step,
                       k->simulator().time(), poses[0].x, poses[0].y, poses[0].theta, heights[0],
                       k->tilt() * 180.0 / M_PI, k->target().x, k->target().y, k->stopped() ? 1 : 0,
                       k->fallen() ? 1 : 0);
  } else {
    const auto& n = dynamic_cast<const PointNavigation&>(env);
    n.simulator().link_poses(poses);
    n.simulator().joint_angles(q);
    csv += fmt::format("{},{},{:.4f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{}", episode, step,
                       n.simulator().time(), poses[0].x, poses[0].y, poses[0].theta, n.target().x,
                       n.target().y, n.nav_metrics().targets_reached);
  }
  for (double v : q) csv += fmt::format(",{:.6f}", v);
  csv += "\n";
}

ActionRule navigation_policy_rule(const Policy& policy, const Project& project,
                                  const std::string& file) {
  const int links = static_cast<int>(project.links.size()),
            joints = static_cast<int>(project.joints.size());
  const int observations = observation_size(project);
  if (policy.ac.observations() != observations || policy.ac.actions() != joints)
    throw UserError(
        fmt::format("{}: the policy has {} observations and {} actions; {} ({} links, {} joints) "
                    "needs {} and {}",
                    file, policy.ac.observations(), policy.ac.actions(),
                    project.source_file.empty() ? project.name : project.source_file, links, joints,
                    observations, joints));
  return deterministic_policy(policy);
}

}  // namespace squama
