// The runs of a sweep (engine/model/sweep.h) and where each one lives:
//   OUT/runs/<project>/<method>_s<seed>/        what design/codesign writes
//   OUT/runs/<project>/<method>_s<seed>.log     its stdout and stderr
//   OUT/runs/<project>/<method>_s<seed>.toml    the project copy, when overrides set project
//   settings
// A run is finished when its run.json says so, partial when it left a
// checkpoint (it resumes), pending otherwise.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/sweep.h"

namespace squama {

struct BatchRun {
  std::string project;       // the sweep's project path
  std::string project_name;  // its file stem: the folder of its runs
  std::string method;
  std::uint64_t seed = 0;
  std::string dir;  // the run's output directory
  std::string log;  // its log file
  std::string
      input_project;  // the file the run reads (the project, or the copy with `set` applied)
  SweepSettings set;  // project settings of the overrides that select it
  std::vector<std::string> arguments;  // options as command-line arguments, sweep then overrides
};

enum class RunState { pending, partial, finished };

// Runs in the order projects x methods x seeds. Throws UserError naming the
// sweep file for two projects with one file stem or an unknown design method.
std::vector<BatchRun> plan_batch(const Sweep& sweep, const std::string& out_dir);

RunState run_state(const BatchRun& run);

// The shell command line of one run (stdout and stderr appended to its log).
std::string run_command_line(const Sweep& sweep, const BatchRun& run,
                             const std::string& squama_binary, bool resume);

}  // namespace squama
