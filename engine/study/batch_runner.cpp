#include "engine/study/batch_runner.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <thread>

#include "engine/parsing/sweep_reader.h"
#include "engine/util/atomic_file.h"
#include "engine/util/subprocess.h"

namespace squama {

namespace fs = std::filesystem;

std::string batch_progress_line(int done, int running, int left, int jobs,
                                double mean_run_seconds) {
  std::string line =
      fmt::format("{}/{} done, {} running, {} left", done, done + running + left, running, left);
  if (mean_run_seconds > 0.0 && running + left > 0) {
    const double eta =
        mean_run_seconds * std::ceil(static_cast<double>(running + left) / std::max(1, jobs));
    line +=
        eta < 90 ? fmt::format("; ETA {:.0f} s", eta) : fmt::format("; ETA {:.0f} min", eta / 60.0);
  }
  return line;
}

std::vector<RunOutcome> run_batch(const Sweep& sweep, const std::vector<BatchRun>& runs,
                                  const BatchOptions& o) {
  std::vector<RunOutcome> out(runs.size());
  std::vector<size_t> todo;
  for (size_t i = 0; i < runs.size(); ++i) {
    out[i].before = run_state(runs[i]);
    if (out[i].before == RunState::finished) continue;
    if (static_cast<int>(i % std::max(1, o.ranks)) != o.rank) continue;  // another rank's
    const BatchRun& r = runs[i];
    fs::create_directories(fs::path(r.log).parent_path());
    if (out[i].before == RunState::pending) {
      std::error_code ec;
      fs::remove_all(r.dir, ec);  // an earlier attempt that never checkpointed: start clean
    }
    if (!r.set.empty()) write_file_atomic(r.input_project, project_with_settings(r.project, r.set));
    todo.push_back(i);
  }
  std::mutex mu;
  int done = static_cast<int>(runs.size() - todo.size()), running = 0,
      left = static_cast<int>(todo.size());
  double finished_seconds = 0.0;
  int finished_here = 0;
  auto report = [&](const std::string& what) {
    if (!o.progress) return;
    const double mean = finished_here > 0 ? finished_seconds / finished_here : 0.0;
    o.progress(fmt::format("batch {}: {} ({})", sweep.name,
                           batch_progress_line(done, running, left, o.jobs, mean), what));
  };
  report(todo.empty() ? "every run already finished" : "starting");
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t k; (k = next.fetch_add(1)) < todo.size();) {
      const size_t i = todo[k];
      const BatchRun& r = runs[i];
      const bool resume = out[i].before == RunState::partial;
      {
        std::lock_guard<std::mutex> lock(mu);
        --left;
        ++running;
        report(fmt::format("{} {} {} seed {}", resume ? "resuming" : "started", r.project_name,
                           r.method, r.seed));
      }
      const auto t0 = std::chrono::steady_clock::now();
      // A child of an MPI rank inherits the launcher's environment: tell it
      // to stay one process (app/job_processes.cpp).
      const std::string line = (o.ranks > 1 ? "SQUAMA_SINGLE_PROCESS=1 " : "") +
                               run_command_line(sweep, r, o.squama_binary, resume);
      const SubprocessResult p = run_subprocess(line,
                                                "", 1e9, 1 << 16, "", /*die_with_parent=*/true);
      std::lock_guard<std::mutex> lock(mu);
      out[i].wall_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      out[i].exit_code = p.exit_code != 0 ? p.exit_code : (p.signal != 0 ? 128 + p.signal : 0);
      if (!p.error.empty()) out[i].exit_code = 127;
      --running;
      ++done;
      if (out[i].exit_code == 0) {
        ++finished_here;
        finished_seconds += out[i].wall_seconds;
      }
      report(fmt::format("{} {} {} seed {} in {:.0f} s",
                         out[i].exit_code == 0 ? "finished" : "FAILED", r.project_name, r.method,
                         r.seed, out[i].wall_seconds) +
             (out[i].exit_code == 0 ? ""
                                    : fmt::format(" (exit {}; see {})", out[i].exit_code, r.log)));
      if (out[i].exit_code == 0 && o.run_finished) o.run_finished();
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, o.jobs); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  return out;
}

}  // namespace squama
