#include "engine/design/codesign_problem.h"

#include "engine/util/angles.h"

namespace squama {

nlohmann::json codesign_problem_json(const Project& p, const ScaleLibrary& scales) {
  nlohmann::json links = nlohmann::json::array(), joints = nlohmann::json::array();
  for (size_t i = 0; i < p.links.size(); ++i) {
    const Link& l = p.links[i];
    const ScaleType& s = scales.at(l.scale);
    const bool frozen = i < p.design.frozen.size() && p.design.frozen[i];
    links.push_back({{"name", l.name},
                     {"length_m", l.length},
                     {"width_m", l.width},
                     {"mass_kg", l.mass},
                     {"scale", l.scale},
                     {"scale_description", s.description},
                     {"mu", std::vector<double>(s.mu.begin(), s.mu.end())},
                     {"start_orientation_deg", rad_to_deg(p.design.orientation[i])},
                     {"frozen", frozen}});
  }
  for (const Joint& j : p.joints)
    joints.push_back({{"name", j.name},
                      {"parent", p.links[static_cast<size_t>(j.parent)].name},
                      {"child", p.links[static_cast<size_t>(j.child)].name},
                      {"rest_deg", rad_to_deg(j.rest_angle)},
                      {"limits_deg", {rad_to_deg(j.lower), rad_to_deg(j.upper)}}});
  return {{"robot", {{"name", p.name}, {"description", p.description}, {"links", links}, {"joints", joints}}},
          {"friction",
           "Each link carries scales with the friction profile mu: mu[k] is the Coulomb coefficient for sliding "
           "toward 45*k degrees in the scale frame (0 = the scale's principal axis). A link's orientation_deg "
           "turns its scale frame counterclockwise from the link's forward (+x) axis. Friction is anisotropic: "
           "the robot moves by pushing against high-mu directions while sliding along low-mu ones."},
          {"task",
           {{"type", task_type_name(p.task.type)},
            {"description",
             "point navigation: reach targets placed about one body length from the head in random directions, "
             "a new one on every arrival; a neural controller drives the joints at the control rate"},
            {"episode_seconds", p.task.episode_seconds},
            {"arrival_radius_m", p.task.arrival_radius}}},
          {"objective",
           "mean evaluation return of the current controller on fixed episodes: progress toward the targets in "
           "body lengths plus a bonus per arrival; higher is better"}};
}

}  // namespace squama
