// `squama train`, `eval` and `bench rollout` on projects/three_link_nav.toml,
// with a one-iteration budget; the trained policy deploys as a closed-loop bundle.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/scene/palette.h"
#include "engine/util/atomic_file.h"
#include "png_probe.h"
#include "test_paths.h"

using squama::test::run_squama;
namespace fs = std::filesystem;

namespace {
std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}
std::string nav() {
  return q(squama::test::project_path("three_link_nav.toml"));
}
}  // namespace

TEST_CASE(
    "train cli: one iteration writes policy curves eval and checkpoint and the policy deploys") {
  fs::path out = squama::test::temp_dir("train_cli");
  auto r = run_squama("train " + nav() +
                      " --steps 2048 --seed 3 --eval-episodes 2 --workers 2 --out " + q(out));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("ETA") != std::string::npos);
  for (const char* f : {"policy.json", "curves.csv", "eval.json", "checkpoint.json", "project.toml", "run.json"})
    CHECK(fs::exists(out / f));
  auto manifest = nlohmann::json::parse(squama::read_file(out / "run.json"));
  CHECK(manifest["finished"] == true);
  CHECK(manifest["seed"] == 3);
  CHECK(manifest["control_steps"] == 2048);
  CHECK(manifest["orientation_deg"].size() == 3);
  auto eval = nlohmann::json::parse(squama::read_file(out / "eval.json"));
  CHECK(eval["episodes"] == 2);
  CHECK(eval.contains("speed_m_s"));

  auto e = run_squama("eval " + nav() + " --policy " + q(out / "policy.json") +
                      " --episodes 1 --seed 4 --out " + q(out / "eval"));
  INFO(e.output);
  REQUIRE(e.exit_code == 0);
  std::string traj = squama::read_file(out / "eval" / "trajectory.csv");
  CHECK(traj.rfind("episode,step,t,head_x", 0) == 0);
  CHECK(std::count(traj.begin(), traj.end(), '\n') ==
        1 + 65);  // header, reset row, 64 control steps

  auto d = run_squama("deploy " + nav() + " --policy " + q(out / "policy.json") + " --out " +
                      q(out / "bundle"));
  INFO(d.output);
  CHECK(d.exit_code == 0);
  CHECK(fs::exists(out / "bundle" / "policy.json"));

  // The run folder renders: its project.toml with its policy.json driving
  // the live simulation; the target ring is drawn.
  CHECK(fs::exists(out / "project.toml"));
  auto v = run_squama("render " + q(out) + " --view simulation --time 2 --width 320 --height 240 --out " +
                      q(out / "nav.png"));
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
  auto bad = run_squama("render " + q(squama::test::project_path("three_link_square_rearward.toml")) +
                        " --view simulation --time 1 --policy " + q(out / "policy.json") + " --out " +
                        q(out / "bad.png"));
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("no point_navigation task") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "bad.png"));
}

TEST_CASE("train cli: resuming with other options names the checkpoint field and exits 2") {
  fs::path out = squama::test::temp_dir("train_cli_resume");
  REQUIRE(run_squama("train " + nav() + " --steps 2048 --seed 3 --eval-episodes 1 --out " + q(out))
              .exit_code == 0);
  auto r = run_squama("train " + nav() + " --steps 2048 --seed 4 --resume --out " + q(out));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("checkpoint.json: config.seed") != std::string::npos);
}

TEST_CASE("eval cli: a project without point navigation is a user error") {
  auto r = run_squama("eval " + q(squama::test::project_path("three_link_square_rearward.toml")) +
                      " --baseline zero --out " + q(squama::test::temp_dir("eval_cli_bad")));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("task.type") != std::string::npos);
}
