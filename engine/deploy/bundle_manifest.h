// manifest.json of a deployment bundle: what run.py needs to drive the robot
// (servo map, bus, rates, mode) and what a person needs to assemble it (links,
// scale orientations in degrees). Format tag "squama-deploy-1".
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/deploy/gait_schedule.h"
#include "engine/deploy/lx16a_protocol.h"
#include "engine/model/project.h"
#include "engine/task/observation_layout.h"

namespace squama {

struct ManifestInputs {
  const Project* project = nullptr;
  std::vector<double> orientation;  // rad, one per link
  std::string design_source;        // "project" or the design file
  std::vector<lx16a::ServoCalibration> servos;
  std::optional<GaitSchedule> schedule;   // open loop
  std::optional<nlohmann::json> policy;   // closed loop: policy summary
};

nlohmann::json bundle_manifest(const ManifestInputs& in);

}  // namespace squama
