// Subcommands of the `squama` executable. Each registers itself on the CLI
// and runs through a callback; errors propagate as exceptions to main(),
// which maps UserError to exit code 2 and anything else to 1.
#pragma once

#include <CLI/CLI.hpp>

namespace squama::app {

// --out and --out-dir: never empty (an unset shell variable would write into
// / or into the shipped data); "DIR/" is "DIR".
inline CLI::Validator output_path() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (s.empty()) return "must not be empty (an unset shell variable?): give a file or directory";
        while (s.size() > 1 && s.back() == '/') s.pop_back();
        return "";
      },
      "PATH");
}

void add_check_command(CLI::App& app);
void add_scales_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_fabricate_command(CLI::App& app);
void add_deploy_command(CLI::App& app);
void add_scales_import_command(CLI::App& scales);  // under `scales`
void add_render_command(CLI::App& app);
void add_gui_command(CLI::App& app);
void add_train_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_design_command(CLI::App& app);
void add_codesign_command(CLI::App& app);
void add_batch_command(CLI::App& app);
void add_robustness_command(CLI::App& app);
void add_grid_command(CLI::App& app);
void add_maze_command(CLI::App& app);

}  // namespace squama::app
