// `squama gui [PROJECT]`: the workbench window (project editor with live
// validation, friction, topology and rest-pose views).
#include <fmt/format.h>

#include <cstdio>

#include "app/commands.h"
#include "app/gui/gui_window.h"

namespace squama::app {

void add_gui_command(CLI::App& app) {
  struct Options {
    std::string project;
    std::string scales_dir;
    std::string policy;
    gui::WindowOptions window;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("gui", "Open the workbench window (project editor and views)");
  cmd->add_option("project", o->project, "Project TOML file, or a run folder to monitor (a new one-link project when omitted)");
  cmd->add_option("--scales", o->scales_dir, "Scale library directory (default: shipped scales/)");
  cmd->add_option("--policy", o->policy,
                  "Point navigation: the policy that drives the live simulation (default: RUN/policy.json)");
  cmd->add_option("--width", o->window.width, "Window width")->check(CLI::Range(320, 8192));
  cmd->add_option("--height", o->window.height, "Window height")->check(CLI::Range(240, 8192));
  cmd->add_option("--frames", o->window.max_frames, "Close after N frames (for smoke tests)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--screenshot", o->window.screenshot, "Save the last frame as PNG (with --frames)");
  cmd->callback([o] {
    gui::Workbench wb = gui::open_workbench(o->project, o->scales_dir, o->policy);
    gui::run_gui_window(wb, o->window);
    if (!o->window.screenshot.empty()) fmt::print("wrote {}\n", o->window.screenshot);
  });
}

}  // namespace squama::app
