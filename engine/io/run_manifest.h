// run.json, the manifest of a run folder (train, design, codesign): what ran,
// with which seed, workers and budget, whether it finished and how long it
// took. One struct, one writer; a command adds its own keys in `extra`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace squama {

struct RunManifest {
  std::string command;  // "train", "design", "codesign"
  std::string method;
  std::string project;  // the project file as given
  std::uint64_t seed = 0;
  int workers = 1;
  long long control_steps = 0;       // training (design: simulated) control steps
  long long eval_control_steps = -1; // scoring steps (-1: not counted by this command)
  bool finished = false;
  double wall_seconds = 0.0;
  nlohmann::json extra = nlohmann::json::object();
};

nlohmann::json run_manifest_json(const RunManifest& m);
// Writes DIR/run.json atomically.
void write_run_manifest(const std::filesystem::path& dir, const RunManifest& m);

}  // namespace squama
