// `squama batch SWEEP.toml --out DIR [--resume] [--jobs N]`: a study of
// projects x methods x seeds (engine/study/), its runs in parallel as child
// processes, then summary.csv, summary.md, curves.csv, curves.png and
// significance.md.
#include <fmt/format.h>

#include <sstream>

#include <cstdio>
#include <filesystem>
#include <thread>

#include "app/commands.h"
#include "app/job_processes.h"
#include "app/gui/image.h"
#include "app/gui/offscreen_renderer.h"
#include "engine/io/csv_table.h"
#include "engine/parsing/sweep_reader.h"
#include "engine/scene/run_scenes.h"
#include "engine/study/batch_runner.h"
#include "engine/study/batch_summary.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama::app {

namespace fs = std::filesystem;

void add_batch_command(CLI::App& app) {
  struct Options {
    std::string sweep, out;
    bool resume = false, summarize = false;
    int jobs = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("batch",
                                     "Run a study: projects x methods x seeds of design or "
                                     "codesign, then its summary and statistics");
  cmd->add_option("sweep", o->sweep, "Sweep TOML file (format: projects/sweeps/README.md)")
      ->required();
  cmd->add_option("--out", o->out, "Output directory (runs/ and the summary files)")
      ->transform(output_path())
      ->required();
  cmd->add_flag("--resume", o->resume,
                "Continue a killed batch: finished runs are kept, partial ones resume");
  cmd->add_option("--jobs", o->jobs, "Runs at once (default: the cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--summarize", o->summarize,
                "Run nothing: write the summary, curves and significance of the runs finished "
                "so far (a long study's interim results)")
      ->excludes("--resume");
  cmd->callback([o] {
    const ProcessGroup* group = job_processes();
    const bool writer = rank_of(group) == 0;
    auto barrier = [group] {
      if (group) group->allgather("");
    };
    const Sweep sweep = read_sweep(o->sweep);
    const std::vector<BatchRun> runs = plan_batch(sweep, o->out);
    const fs::path out(o->out), record = out / "sweep.toml";
    const std::string text = read_file(o->sweep);
    std::error_code ec;
    if (o->summarize && !fs::exists(record, ec))
      throw UserError(fmt::format("{}: holds no batch (no sweep.toml); --summarize reads a batch "
                                  "that has started",
                                  o->out));
    if (fs::exists(record, ec)) {
      if (!o->resume && !o->summarize)
        throw UserError(fmt::format(
            "{}: holds a batch already (sweep.toml); --resume continues it, or give a new --out",
            o->out));
      if (read_file(record) != text)
        throw UserError(fmt::format(
            "{}: differs from the sweep this batch started with ({}); resume with the same "
            "sweep file, or give a new --out",
            o->sweep, record.string()));
    } else {
      if (fs::exists(out, ec) && !(fs::is_directory(out, ec) && fs::is_empty(out, ec)))
        throw UserError(
            fmt::format("{}: exists and is not an empty directory; give a new --out", o->out));
      barrier();  // every rank checked before the record exists
      if (writer) write_file_atomic(record, text);
    }
    barrier();
    BatchOptions b;
    b.squama_binary = fs::read_symlink("/proc/self/exe").string();
    b.jobs =
        o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    b.rank = rank_of(group);
    b.ranks = ranks_of(group);
    b.progress = [&b](const std::string& line) {
      if (b.ranks > 1) fmt::print(stderr, "[rank {}] {}\n", b.rank, line);
      else fmt::print(stderr, "{}\n", line);
    };
    // After every finished run: the summary so far (summary.csv, summary.md,
    // curves.csv, significance.md; curves.png at the end), so a long study
    // can be read, and the workbench's Run tab follows it, while it runs.
    if (writer)
      b.run_finished = [&sweep, &runs, &o] {
        write_batch_summary(sweep, collect_results(sweep, runs), o->out);
      };
    if (writer && !o->summarize)
      fmt::print(stderr,
               "batch {}: {} runs of squama {} ({} projects x {} methods x {} seeds), {} at once, "
               "into {}\n",
               sweep.name, runs.size(), sweep.command, sweep.projects.size(), sweep.methods.size(),
               sweep.seeds.size(), b.jobs, o->out);
    std::vector<RunOutcome> outcomes =
        o->summarize ? std::vector<RunOutcome>(runs.size()) : run_batch(sweep, runs, b);
    if (group && !o->summarize) {  // every run's exit code from the rank that ran it
      std::string mine;
      for (const RunOutcome& r : outcomes) mine += std::to_string(r.exit_code) + "\n";
      std::istringstream all(group->allgather(mine));
      for (int rank = 0; rank < b.ranks; ++rank)
        for (size_t i = 0; i < outcomes.size(); ++i) {
          int code = 0;
          all >> code;
          if (static_cast<int>(i) % b.ranks == rank) outcomes[i].exit_code = code;
        }
    }
    if (!writer) return;
    const std::vector<RunResult> results = collect_results(sweep, runs);
    write_batch_summary(sweep, results, o->out);
    std::string picture;
    const CsvTable curves = read_csv((out / "curves.csv").string());
    if (!curves.rows.empty()) {
      // One chart per project, stacked (scene/run_scenes.h); about 650 px per chart.
      const int n = static_cast<int>(sweep.projects.size());
      gui::OffscreenRenderer renderer(1000, 650 + 690 * (n - 1));
      gui::write_png(renderer.render(scene::run_curves_scene(curves, sweep.name)),
                     out / "curves.png");
      picture = ", curves.png";
    }
    fmt::print("{}", summary_markdown(sweep, results));
    fmt::print("\nwrote {}/summary.csv, summary.md, curves.csv{}, significance.md\n", o->out,
               picture);
    std::string failed;
    for (size_t i = 0; i < runs.size(); ++i)
      if (outcomes[i].exit_code != 0)
        failed += fmt::format("\n  {} {} seed {}: exit {} (log: {})", runs[i].project_name,
                              runs[i].method, runs[i].seed, outcomes[i].exit_code, runs[i].log);
    if (!failed.empty())
      throw UserError(
          fmt::format("{}: some runs failed; the summary covers the rest:{}", o->sweep, failed));
  });
}

}  // namespace squama::app
