// `squama train`, `eval` and `bench rollout` on projects/three_link_nav.toml,
// with a one-iteration budget; the trained policy deploys as a closed-loop bundle.
#include <catch2/catch.hpp>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "engine/scene/palette.h"
#include "engine/util/atomic_file.h"
#include "png_probe.h"
#include "test_paths.h"

using squama::test::run_squama;
using squama::test::shell_arg;
namespace fs = std::filesystem;

namespace {
std::string nav() {
  return shell_arg(squama::test::project_path("three_link_nav.toml"));
}
}  // namespace

TEST_CASE(
    "train cli: one iteration writes policy curves eval and checkpoint and the policy deploys") {
  fs::path out = squama::test::temp_dir("train_cli");
  auto r =
      run_squama("train " + nav() + " --steps 2048 --seed 3 --eval-episodes 2 --workers 2 --out " +
                 shell_arg(out));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("ETA") != std::string::npos);
  for (const char* f :
       {"policy.json", "curves.csv", "eval.json", "checkpoint.json", "project.toml", "run.json"})
    CHECK(fs::exists(out / f));
  auto manifest = nlohmann::json::parse(squama::read_file(out / "run.json"));
  CHECK(manifest["finished"] == true);
  CHECK(manifest["seed"] == 3);
  CHECK(manifest["control_steps"] == 2048);
  CHECK(manifest["orientation_deg"].size() == 3);
  auto eval = nlohmann::json::parse(squama::read_file(out / "eval.json"));
  CHECK(eval["episodes"] == 2);
  CHECK(eval.contains("speed_m_s"));
  // Trained on the planar kernel (the planar default), cross-checked on
  // Simbody: the same policy and episodes, both recorded, and they agree.
  CHECK(eval["engine"] == "planar_kernel");
  REQUIRE(eval.contains("engine_check"));
  CHECK(eval["engine_check"]["reference_engine"] == "simbody");
  CHECK(eval["engine_check"]["mean_return"] == eval["mean_return"]);
  CHECK(eval["engine_check"]["agree"] == true);
  CHECK(std::abs(eval["engine_check"]["return_gap"].get<double>()) <=
        eval["engine_check"]["allowed_gap"].get<double>());
  CHECK(manifest["engine"] == "planar_kernel");
  CHECK(manifest["engine_check"] == eval["engine_check"]);

  auto e = run_squama("eval " + nav() + " --policy " + shell_arg(out / "policy.json") +
                      " --episodes 1 --seed 4 --out " + shell_arg(out / "eval"));
  INFO(e.output);
  REQUIRE(e.exit_code == 0);
  std::string traj = squama::read_file(out / "eval" / "trajectory.csv");
  CHECK(traj.rfind("episode,step,t,head_x", 0) == 0);
  CHECK(std::count(traj.begin(), traj.end(), '\n') ==
        1 + 65);  // header, reset row, 64 control steps

  auto d = run_squama("deploy " + nav() + " --policy " + shell_arg(out / "policy.json") +
                      " --out " + shell_arg(out / "bundle"));
  INFO(d.output);
  CHECK(d.exit_code == 0);
  CHECK(fs::exists(out / "bundle" / "policy.json"));

  // The run folder renders: its project.toml with its policy.json driving
  // the live simulation; the target ring is drawn.
  CHECK(fs::exists(out / "project.toml"));
  auto v = run_squama("render " + shell_arg(out) +
                      " --view simulation --time 2 --width 320 --height 240 --out " +
                      shell_arg(out / "nav.png"));
  INFO(v.output);
  REQUIRE(v.exit_code == 0);
  squama::test::Png png = squama::test::load_png(out / "nav.png");
  int green = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x) {
      const unsigned char* c = png.at(x, y);
      const auto t = squama::scene::palette::target;
      green += std::abs(c[0] - t.r) + std::abs(c[1] - t.g) + std::abs(c[2] - t.b) < 40;
    }
  CHECK(green > 20);
  auto bad = run_squama("render " +
                        shell_arg(squama::test::project_path("three_link_square_rearward.toml")) +
                        " --view simulation --time 1 --policy " + shell_arg(out / "policy.json") +
                        " --out " + shell_arg(out / "bad.png"));
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("no point_navigation or delivery task to run a policy on") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "bad.png"));
}

TEST_CASE("train cli: resuming with other options names the checkpoint field and exits 2") {
  fs::path out = squama::test::temp_dir("train_cli_resume");
  REQUIRE(run_squama("train " + nav() + " --steps 2048 --seed 3 --eval-episodes 1 --out " +
                     shell_arg(out))
              .exit_code == 0);
  auto r = run_squama("train " + nav() + " --steps 2048 --seed 4 --resume --out " + shell_arg(out));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("checkpoint.json: config.seed") != std::string::npos);
}

TEST_CASE("eval cli: a project without point navigation is a user error") {
  auto r = run_squama(
      "eval " + shell_arg(squama::test::project_path("three_link_square_rearward.toml")) +
      " --baseline zero --out " + shell_arg(squama::test::temp_dir("eval_cli_bad")));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("task.type") != std::string::npos);
}

TEST_CASE(
    "train cli: a tampered checkpoint is refused naming the field, and nothing is overwritten") {
  const fs::path out = squama::test::temp_dir("train_cli_tampered");
  const std::string nav = "'" + squama::test::data_path("projects/tiny_nav.toml").string() + "'";
  const std::string args =
      "train " + nav + " --steps 6144 --workers 1 --out '" + out.string() + "'";
  auto first =
      run_squama("train " + nav + " --steps 6144 --workers 1 --out '" + out.string() + "'");
  REQUIRE(first.exit_code == 0);
  const std::string good = squama::read_file(out / "checkpoint.json");
  const std::string policy = squama::read_file(out / "policy.json");
  struct Case {
    const char* what;
    std::function<void(nlohmann::json&)> tamper;
    const char* message;
  };
  for (const Case& c :
       {Case{"negative Adam step", [](nlohmann::json& j) { j["adam"]["t"] = -5; },
             "adam.t: expected an integer within"},
        Case{"negative Adam variance", [](nlohmann::json& j) { j["adam"]["v"][3] = -1.0; },
             "adam.v[3]: expected a finite number >= 0"},
        Case{"iteration -1", [](nlohmann::json& j) { j["iteration"] = -1; },
             "iteration: expected an integer within [0, 3]"},
        Case{"control steps that do not match",
             [](nlohmann::json& j) { j["control_steps"] = 6144; },
             "control_steps: expected iteration x 2048"},
        Case{"negative observation variance",
             [](nlohmann::json& j) { j["obs_rms"]["var"][0] = -2.0; }, "obs_rms.var[0]"}}) {
    INFO(c.what);
    nlohmann::json j = nlohmann::json::parse(good);
    j["iteration"] = 2;  // a checkpoint part-way through the 3-iteration budget
    j["control_steps"] = 2 * 2048;
    j["adam"]["t"] = 2 * 10 * 32;
    c.tamper(j);
    squama::write_file_atomic(out / "checkpoint.json", j.dump());
    auto r = run_squama(args + " --resume");
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("checkpoint.json") != std::string::npos);
    CHECK(r.output.find(c.message) != std::string::npos);
    CHECK(squama::read_file(out / "policy.json") == policy);  // nothing was overwritten
  }
}
