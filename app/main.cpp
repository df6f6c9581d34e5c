// squama: computational design of terrestrial robots with anisotropic friction.
#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "app/commands.h"
#include "app/job_processes.h"
#include "engine/util/check.h"
#include "engine/util/user_error.h"

int main(int argc, char** argv) {
  squama::app::JobProcesses processes(argc, argv);
  CLI::App app{
      "squama - design robots that move with anisotropic friction (simulate, co-optimize, "
      "fabricate)"};
  app.set_version_flag("--version", std::string("squama ") + SQUAMA_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  squama::app::add_check_command(app);
  squama::app::add_scales_command(app);
  squama::app::add_simulate_command(app);
  squama::app::add_bench_command(app);
  squama::app::add_fabricate_command(app);
  squama::app::add_deploy_command(app);
  squama::app::add_render_command(app);
  squama::app::add_gui_command(app);
  squama::app::add_train_command(app);
  squama::app::add_eval_command(app);
  squama::app::add_maze_command(app);
  squama::app::add_design_command(app);
  squama::app::add_codesign_command(app);
  squama::app::add_batch_command(app);
  squama::app::add_robustness_command(app);
  squama::app::add_grid_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const squama::UserError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    squama::app::abort_job(2);
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "internal error: {}\n", e.what());
    squama::app::abort_job(1);
    return 1;
  }
  return 0;
}
