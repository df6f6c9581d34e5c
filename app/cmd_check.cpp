// `squama check PROJECT...`: validate project files and print a summary.
#include <fmt/format.h>

#include <cstdio>

#include "app/commands.h"
#include "engine/io/data_dir.h"
#include "engine/parsing/project_reader.h"
#include "engine/report/project_summary.h"

namespace squama::app {

void add_check_command(CLI::App& app) {
  struct Options {
    std::vector<std::string> projects;
    std::string scales_dir;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("check", "Validate project files and print a summary");
  cmd->add_option("project", opt->projects, "Project TOML file(s)")->required();
  cmd->add_option("--scales", opt->scales_dir, "Scale library directory (default: shipped scales/)");
  cmd->add_flag("-q,--quiet", opt->quiet, "Only report errors");
  cmd->callback([opt] {
    ScaleLibrary scales = ScaleLibrary::load(scales_dir_or_default(opt->scales_dir));
    for (const auto& file : opt->projects) {
      Project p = read_project(file, scales);
      if (!opt->quiet) fmt::print("{}\n", project_summary(p, scales));
      fmt::print("ok: {}\n", file);
    }
  });
}

}  // namespace squama::app
