// `squama deploy PROJECT [--design FILE] [--policy FILE] --out DIR`: write a
// servo deployment bundle (manifest.json, schedule.csv or policy.json, run.py).
#include <fmt/format.h>

#include <cstdio>

#include "app/commands.h"
#include "engine/deploy/deploy_bundle.h"
#include "engine/io/data_dir.h"
#include "engine/parsing/project_reader.h"

namespace squama::app {

void add_deploy_command(CLI::App& app) {
  struct Options {
    std::string project;
    std::string out;
    std::string scales_dir;
    DeployOptions deploy;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("deploy", "Write a servo deployment bundle (LX-16A) for a project");
  cmd->add_option("project", opt->project, "Project TOML file")->required();
  cmd->add_option("--out", opt->out, "Bundle directory (created or replaced)")
      ->transform(output_path())
      ->required();
  cmd->add_option("--design", opt->deploy.design_file,
                  "Design JSON {\"orientation_deg\": [...]} (default: the project's [design])");
  cmd->add_option("--policy", opt->deploy.policy_file,
                  "Closed-loop policy JSON (format squama-policy-1; default: open-loop gait)");
  cmd->add_option("--rate", opt->deploy.rate_hz, "Open-loop frame rate in Hz (default 50)");
  cmd->add_option("--scales", opt->scales_dir, "Scale library directory (default: shipped scales/)");
  cmd->callback([opt] {
    ScaleLibrary scales = ScaleLibrary::load(scales_dir_or_default(opt->scales_dir));
    Project p = read_project(opt->project, scales);
    DeployBundle bundle = make_deploy_bundle(p, opt->deploy);
    write_deploy_bundle(opt->out, bundle);
    fmt::print("wrote {}/ ({}, {} servos): ", opt->out,
                opt->deploy.policy_file.empty() ? "open loop" : "closed loop", p.joints.size());
    for (const auto& [name, content] : bundle.files) fmt::print("{} ", name);
    fmt::print("\nrun: python3 {}/run.py --port /dev/ttyUSB0   (--dry-run OUT.bin to test)\n",
                opt->out);
  });
}

}  // namespace squama::app
