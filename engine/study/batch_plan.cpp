#include "engine/study/batch_plan.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>

#include "engine/io/did_you_mean.h"
#include "engine/parsing/sweep_reader.h"
#include "engine/util/atomic_file.h"
#include "engine/util/subprocess.h"
#include "engine/util/user_error.h"

namespace squama {

namespace fs = std::filesystem;

namespace {

// The methods `squama design --method` takes.
const std::vector<std::string>& design_methods() {
  static const std::vector<std::string> m = {"trust_region", "bo", "random", "nlopt"};
  return m;
}

}  // namespace

std::vector<BatchRun> plan_batch(const Sweep& s, const std::string& out_dir) {
  if (s.command == "design")
    for (const std::string& m : s.methods) {
      bool known = false;
      for (const std::string& d : design_methods()) known = known || d == m;
      if (!known)
        throw_user_error(
            s.file, s.line_methods, "batch.methods",
            fmt::format("'{}' is not a design method{} (command = \"design\" takes {})", m,
                        did_you_mean(m, design_methods()), quoted_list(design_methods())));
    }
  std::map<std::string, std::string> stems;
  std::vector<BatchRun> runs;
  for (const std::string& project : s.projects) {
    const std::string stem = fs::path(project).stem().string();
    if (auto [it, fresh] = stems.emplace(stem, project); !fresh)
      throw UserError(fmt::format(
          "{}: batch.projects: '{}' and '{}' share the file name '{}'; their runs would "
          "share a folder",
          s.file, it->second, project, stem));
    for (const std::string& method : s.methods)
      for (std::uint64_t seed : s.seeds) {
        BatchRun r;
        r.project = project;
        r.project_name = stem;
        r.method = method;
        r.seed = seed;
        const fs::path base =
            fs::path(out_dir) / "runs" / stem / fmt::format("{}_s{}", method, seed);
        r.dir = base.string();
        r.log = base.string() + ".log";
        r.input_project = project;
        // An override's option replaces the sweep's (a command takes each option once).
        SweepSettings options = s.options;
        auto put = [&options](const std::string& name, const SweepValue& value) {
          for (auto& [n, v] : options)
            if (n == name) {
              v = value;
              return;
            }
          options.emplace_back(name, value);
        };
        for (const SweepOverride& o : s.overrides) {
          if ((!o.method.empty() && o.method != method) ||
              (!o.project.empty() && o.project != project))
            continue;
          for (const auto& [name, value] : o.options) put(name, value);
          r.set.insert(r.set.end(), o.set.begin(), o.set.end());
        }
        // One simulation thread per run unless the sweep says otherwise: batch runs
        // --jobs runs at once, and a score does not depend on the worker count.
        bool workers = false;
        for (const auto& entry : options) workers = workers || entry.first == "workers";
        if (!workers)
          options.emplace_back("workers", SweepValue{SweepValue::Kind::integer, 0.0, 1, false, ""});
        for (const auto& [name, value] : options)
          r.arguments.push_back(option_arguments(name, value));
        if (!r.set.empty()) r.input_project = base.string() + ".toml";
        runs.push_back(std::move(r));
      }
  }
  return runs;
}

RunState run_state(const BatchRun& r) {
  std::error_code ec;
  const fs::path manifest = fs::path(r.dir) / "run.json";
  if (fs::is_regular_file(manifest, ec)) {
    try {
      if (nlohmann::json::parse(read_file(manifest)).value("finished", false))
        return RunState::finished;
    } catch (const std::exception&) {
    }
  }
  return fs::is_regular_file(fs::path(r.dir) / "checkpoint.json", ec) ? RunState::partial
                                                                      : RunState::pending;
}

std::string run_command_line(const Sweep& s, const BatchRun& r, const std::string& squama,
                             bool resume) {
  std::string cmd = fmt::format("exec {} {} {} --method {} --seed {} --out {}",
                                shell_quoted(squama), s.command, shell_quoted(r.input_project),
                                shell_quoted(r.method), r.seed, shell_quoted(r.dir));
  for (const std::string& a : r.arguments)
    if (!a.empty()) cmd += " " + a;
  if (resume) cmd += " --resume";
  return cmd + " >> " + shell_quoted(r.log) + " 2>&1";
}

}  // namespace squama
