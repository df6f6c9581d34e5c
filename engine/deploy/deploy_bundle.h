// A deployment bundle: everything needed to run a designed robot on LX-16A
// servos, in one directory:
//   manifest.json  servo map, bus, rates, links and scale orientations (bundle_manifest.h)
//   schedule.csv   open loop: the gait sampled over one common period (gait_schedule.h)
//   policy.json    closed loop: the trained policy (policy_file.h)
//   run.py         the runner (Python 3 + pyserial; run_py.h)
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/project.h"

namespace squama {

struct DeployOptions {
  std::string design_file;  // empty: the project's [design]
  std::string policy_file;  // empty: open-loop playback of the project's gait
  double rate_hz = 50.0;    // open-loop frame rate
};

struct DeployBundle {
  std::vector<std::pair<std::string, std::string>> files;  // name, content
  const std::string& file(const std::string& name) const;
};

// Builds every file in memory; throws UserError before anything is written.
DeployBundle make_deploy_bundle(const Project& project, const DeployOptions& options);

// Writes the bundle to `dir` all or nothing: files go to a sibling staging
// directory that then replaces `dir`. An existing `dir` is replaced only if it
// is empty or holds a bundle (manifest.json); otherwise UserError.
void write_deploy_bundle(const std::filesystem::path& dir, const DeployBundle& bundle);

}  // namespace squama
