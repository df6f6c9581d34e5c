#include "engine/study/batch_status.h"

#include <algorithm>

#include "engine/parsing/sweep_reader.h"
#include "engine/study/batch_summary.h"
#include "engine/util/user_error.h"

namespace squama {

namespace fs = std::filesystem;

int BatchStatus::count(RunState state) const {
  return static_cast<int>(std::count_if(
      runs.begin(), runs.end(), [state](const BatchRunStatus& r) { return r.state == state; }));
}

bool is_batch_folder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "sweep.toml", ec);
}

BatchStatus read_batch_status(const fs::path& dir) {
  if (!is_batch_folder(dir))
    throw UserError(dir.string() + ": holds no batch (no sweep.toml); `squama batch SWEEP --out " +
                    dir.string() + "` starts one");
  const Sweep sweep = read_sweep_record((dir / "sweep.toml").string());
  const std::vector<BatchRun> planned = plan_batch(sweep, dir.string());
  // The workbench re-reads this every 2 s: no learning curves, which it does not list.
  const std::vector<RunResult> results = collect_results(sweep, planned, false);
  BatchStatus s;
  s.dir = dir.string();
  s.name = sweep.name;
  s.command = sweep.command;
  s.metric = sweep.metric;
  for (size_t i = 0; i < planned.size(); ++i) {
    const BatchRun& b = planned[i];
    const RunResult& r = results[i];
    s.runs.push_back({b.project_name, b.method, b.seed, b.dir, run_state(b), r.metric,
                      r.wall_seconds, r.control_steps});
  }
  return s;
}

}  // namespace squama
