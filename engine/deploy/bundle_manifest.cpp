#include "engine/deploy/bundle_manifest.h"

#include <cmath>

#include "engine/deploy/servo_stream.h"
#include "engine/util/angles.h"

namespace squama {

using nlohmann::json;

namespace {

// Degrees for people: 1e-9 deg resolution hides radian round-off (-119.99999999999999).
double deg(double rad) { return std::round(rad_to_deg(rad) * 1e9) / 1e9; }

json servo_entry(const Joint& j, const lx16a::ServoCalibration& c) {
  return {{"joint", j.name},
          {"bus_id", c.id},
          {"direction", c.direction},
          {"centre_offset", c.centre_offset},
          {"centre_position", lx16a::kPositionCentre + c.centre_offset},
          {"rest_deg", deg(c.rest)},
          {"limits_deg", {deg(c.lower), deg(c.upper)}},
          {"limits_position", {c.min_position, c.max_position}}};
}

}  // namespace

json bundle_manifest(const ManifestInputs& in) {
  const Project& p = *in.project;
  json links = json::array();
  json orientation_deg = json::array();
  for (size_t i = 0; i < p.links.size(); ++i) {
    const Link& l = p.links[i];
    double d = deg(in.orientation[i]);
    orientation_deg.push_back(d);
    links.push_back({{"name", l.name}, {"length_m", l.length}, {"width_m", l.width},
                     {"mass_kg", l.mass}, {"scale", l.scale}, {"orientation_deg", d}});
  }
  json servos = json::array();
  for (size_t j = 0; j < p.joints.size(); ++j) servos.push_back(servo_entry(p.joints[j], in.servos[j]));
  json m = {{"format", "squama-deploy-1"},
            {"robot", p.name},
            {"project", p.source_file},
            {"task", task_type_name(p.task.type)},
            {"mode", in.policy ? "closed_loop" : "open_loop"},
            {"links", links},
            {"design", {{"orientation_deg", orientation_deg}, {"source", in.design_source}}},
            {"servos", servos},
            {"bus", {{"protocol", "lx16a"}, {"baud", lx16a::kBaud}, {"startup_ms", kStartupMs}}},
            {"control_rate_hz", p.sim.control_rate}};
  if (in.schedule) {
    const GaitSchedule& s = *in.schedule;
    m["schedule"] = {{"file", "schedule.csv"},       {"period_s", s.period},
                     {"frames_per_period", s.frames}, {"frame_interval_s", s.interval},
                     {"move_time_ms", s.move_time_ms}, {"looped", true}};
  }
  if (in.policy) {
    m["policy"] = *in.policy;
    m["observation"] = observation_layout(p);
  }
  return m;
}

}  // namespace squama
