// A batch's output folder as it stands on disk: the sweep it was started
// with (its copy, OUT/sweep.toml) and every planned run's state and final
// metric. Read from the files alone, so it follows a batch that another
// process is running; the workbench's Run tab lists it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/study/batch_plan.h"

namespace squama {

struct BatchRunStatus {
  std::string project_name;  // the runs' folder under OUT/runs
  std::string method;
  std::uint64_t seed = 0;
  std::string dir;
  RunState state = RunState::pending;
  double metric = 0.0;          // the sweep's metric; NaN until the run has it
  double wall_seconds = 0.0;    // run.json's, 0 before it exists
  long long control_steps = 0;  // run.json's
};

struct BatchStatus {
  std::string dir;
  std::string name, command, metric;
  std::vector<BatchRunStatus> runs;  // projects x methods x seeds, as planned
  int count(RunState state) const;
};

// True when `dir` holds a batch (its sweep.toml).
bool is_batch_folder(const std::filesystem::path& dir);

// Throws UserError naming the folder when it holds no sweep.toml, or the
// record's file:line when it does not parse.
BatchStatus read_batch_status(const std::filesystem::path& dir);

}  // namespace squama
