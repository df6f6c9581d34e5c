// `squama render PROJECT|RUN --view NAME --out FILE`: draws a view offscreen
// (OSMesa, no display needed) with the GUI's drawing code, as PNG, a PNG
// sequence, or an animated GIF.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "app/gui/gif_writer.h"
#include "app/gui/offscreen_renderer.h"
#include "app/gui/view_inputs.h"
#include "engine/util/user_error.h"

namespace squama::app {

namespace fs = std::filesystem;

namespace {

struct Options {
  gui::ViewRequest request;
  std::string out;
  int width = 800;
  int height = 600;
  int frames = 0;
  double fps = 10;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

void render_sequence(const Options& o, const gui::ViewInputs& in, gui::OffscreenRenderer& r) {
  if (!gui::is_simulation_view(o.request.view))
    throw UserError("--frames needs --view simulation or simulation3d");
  gui::SimulationFrames frames(in);
  std::vector<gui::Image> images;
  const int n = o.frames;
  for (int i = 0; i < n; ++i) {
    double t = frames.start() + (n > 1 ? (frames.end() - frames.start()) * i / (n - 1) : 0.0);
    images.push_back(r.render(frames.at(t)));
  }
  if (ends_with(o.out, ".gif")) {
    gui::write_gif(images, std::max(1, static_cast<int>(std::lround(100.0 / o.fps))), o.out);
    fmt::print("wrote {} ({} frames)\n", o.out, n);
    return;
  }
  for (int i = 0; i < n; ++i)
    gui::write_png(images[i], fs::path(o.out) / fmt::format("frame_{:04d}.png", i));
  fmt::print("wrote {} frames to {}/\n", n, o.out);
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a view offscreen to PNG (or a frame sequence / animated GIF)");
  gui::ViewRequest& q = o->request;
  cmd->add_option(
         "source", q.source,
         "Project TOML file, a run directory (DIR/project.toml, trajectory.csv, curves.csv, "
         "design_history.csv) or a fabricate output directory")
      ->required();
  cmd->add_option("--view", q.view, gui::kViewNames)
      ->required()
      ->check(CLI::IsMember({"friction", "topology", "simulation", "simulation3d", "curves",
                             "history", "fabrication"}));
  cmd->add_option("--out", o->out, "Output PNG file; with --frames: a directory or a .gif file")
      ->required();
  cmd->add_option("--design", q.design_file, "Design file (orientation_deg = [...], TOML or JSON)");
  cmd->add_option(
      "--time", q.time,
      "Simulation view: time in the trajectory, s; without a trajectory the project's gait is "
      "simulated up to it (with --frames: the sequence's end)");
  cmd->add_option(
      "--trajectory", q.trajectory_file,
      "Trajectory CSV (t, <link>_x, <link>_y, <link>_theta); default RUN/trajectory.csv");
  cmd->add_option("--csv", q.csv_file,
                  "CSV for the curves / history views (header row; first column = x); "
                  "default RUN/curves.csv, RUN/design_history.csv");
  cmd->add_option(
      "--link", q.link,
      "Friction view: only this link; fabrication view: only this link's stack, its servos "
      "and the adapter it is driven by");
  cmd->add_option(
         "--explode", q.explode_mm,
         "Fabrication view: an exploded view, each stack level (scales, chassis, bottom panel, "
         "body and servo, upper panel, top cover, spacers, adapter) lifted this many mm above "
         "the one below")
      ->check(CLI::Range(0.0, 500.0));
  cmd->add_option("--policy", q.policy_file,
                  "Simulation views of a policy task (point navigation, delivery, ski): the policy "
                  "that drives it (default: "
                  "RUN/policy.json; without one, zero actions)");
  cmd->add_option("--seed", q.seed,
                  "Live simulation of a policy task: the seed of its targets or object (as `squama "
                  "eval --seed`; default 1)");
  cmd->add_option("--episode", q.episode,
                  "Live simulation of a policy task: start as episode K of `squama eval --seed` "
                  "(default 0)");
  cmd->add_option("--scales", q.scales_dir, "Scale library directory (default: shipped scales/)");
  cmd->add_option("--width", o->width, "Image width, pixels")->check(CLI::Range(16, 8192));
  cmd->add_option("--height", o->height, "Image height, pixels")->check(CLI::Range(16, 8192));
  cmd->add_option("--frames", o->frames,
                  "Render N frames evenly over the trajectory (or over a live simulation)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--fps", o->fps, "Frames per second of an animated GIF")
      ->check(CLI::Range(0.5, 100.0));
  cmd->callback([o] {
    gui::ViewInputs in = gui::load_view_inputs(o->request);
    gui::OffscreenRenderer renderer(o->width, o->height);
    if (o->frames > 0) {
      render_sequence(*o, in, renderer);
      return;
    }
    gui::write_png(renderer.render(gui::view_scene(in)), o->out);
    fmt::print("wrote {}\n", o->out);
  });
}

}  // namespace squama::app
