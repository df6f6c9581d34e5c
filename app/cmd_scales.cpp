// `squama scales`: list the scale library with raw and effective profiles;
// `squama scales import` is in cmd_scales_import.cpp.
#include <fmt/format.h>

#include <cstdio>

#include "app/commands.h"
#include "engine/io/data_dir.h"
#include "engine/report/project_summary.h"
#include "engine/report/scale_json.h"

namespace squama::app {

void add_scales_command(CLI::App& app) {
  struct Options {
    std::string scales_dir;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("scales", "List scale types with raw and effective friction profiles");
  cmd->add_option("--scales", opt->scales_dir, "Scale library directory (default: shipped scales/)");
  cmd->add_flag("--json", opt->json, "Print JSON instead of a table");
  add_scales_import_command(*cmd);
  cmd->require_subcommand(0, 1);
  cmd->callback([opt, cmd] {
    if (cmd->got_subcommand("import")) return;
    ScaleLibrary scales = ScaleLibrary::load(scales_dir_or_default(opt->scales_dir));
    if (opt->json)
      fmt::print("{}\n", scale_library_json(scales).dump(2));
    else
      fmt::print("{}", scale_table(scales));
  });
}

}  // namespace squama::app
