#include "engine/parsing/project_reader.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/model/topology.h"
#include "engine/util/angles.h"
#include "engine/util/user_error.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

struct Expectation {
  std::string message;
  int line = 0;  // 0: not checked
};

// A broken file states what it expects in header comments:
//   # expect: <substring of the error>
//   # expect-line-of: <text on the offending line>
Expectation read_expectation(const fs::path& file) {
  std::ifstream in(file);
  std::string row, token;
  Expectation e;
  int n = 0;
  while (std::getline(in, row)) {
    ++n;
    if (row.rfind("# expect: ", 0) == 0) e.message = row.substr(10);
    if (row.rfind("# expect-line-of: ", 0) == 0) token = row.substr(18);
    if (!token.empty() && e.line == 0 && row[0] != '#' && row.find(token) != std::string::npos)
      e.line = n;
  }
  return e;
}

}  // namespace

TEST_CASE("project reader: every shipped project is valid") {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(test::source_dir() / "projects")) {
    if (entry.path().extension() != ".toml") continue;
    INFO(entry.path().string());
    CHECK_NOTHROW(read_project(entry.path().string(), test::shipped_scales()));
    ++count;
  }
  CHECK(count >= 7);
}

TEST_CASE("project reader: each broken file fails with its expected message, file and line") {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(test::data_path("broken"))) {
    Expectation e = read_expectation(entry.path());
    REQUIRE(!e.message.empty());
    INFO(entry.path().filename().string() << " expects: " << e.message);
    std::string what;
    try {
      read_project(entry.path().string(), test::shipped_scales());
    } catch (const UserError& err) {
      what = err.what();
    }
    INFO("got: " << what);
    CHECK(what.find(e.message) != std::string::npos);
    CHECK(what.rfind(entry.path().string() + ":", 0) == 0);
    if (e.line > 0) CHECK(what.rfind(entry.path().string() + ":" + std::to_string(e.line) + ":", 0) == 0);
    ++count;
  }
  CHECK(count >= 20);
}

TEST_CASE("project reader: a missing file is a clear error, not a crash") {
  try {
    read_project("/nonexistent/robot.toml", test::shipped_scales());
    FAIL("expected an error");
  } catch (const UserError& e) {
    CHECK(std::string(e.what()) == "/nonexistent/robot.toml: no such file");
  }
}

TEST_CASE("project reader: the three-link robot reads with SI units and defaults") {
  Project p = read_project(test::project_path("three_link_square_rearward.toml").string(), test::shipped_scales());
  REQUIRE(p.links.size() == 3);
  REQUIRE(p.joints.size() == 2);
  CHECK(p.links[0].name == "head");
  CHECK(p.links[0].scale == "rearward");
  CHECK(p.joints[0].lower == Approx(deg_to_rad(-120)));
  CHECK(p.joints[1].servo_id == 2);
  CHECK(p.joints[0].parent_anchor.x == Approx(-0.05));
  CHECK(p.total_length() == Approx(0.3));
  CHECK(p.task.type == TaskType::open_loop);
  REQUIRE(p.task.gait.size() == 2);
  CHECK(p.task.gait[0].amplitude == Approx(kPi / 2));
  CHECK(p.task.gait[1].phase == Approx(kPi));
  Topology t = build_topology(p);
  CHECK(t.body_count() == 1);
  CHECK(planar_dofs(t, p) == 5);
}

TEST_CASE("project reader: eight independent boxes are eight bodies with their own initial state") {
  Project p = read_project(test::project_path("fig4_boxes.toml").string(), test::shipped_scales());
  Topology t = build_topology(p);
  CHECK(t.body_count() == 8);
  REQUIRE(p.initial.bodies.size() == 8);
  CHECK(p.initial.bodies[2].position.y == Approx(1.0));
  CHECK(p.initial.bodies[2].velocity.y == Approx(1.0));
  CHECK(p.initial.bodies[2].velocity.x == Approx(0.0).margin(1e-12));
}

TEST_CASE("project reader: orientations wrap into 0..360 deg and frozen links are recorded") {
  fs::path dir = test::temp_dir("reader_design");
  std::ifstream in(test::project_path("three_link_square_rearward.toml"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  std::string from = "orientation_deg = [0.0, 0.0, 0.0]";
  text.replace(text.find(from), from.size(), "orientation_deg = [-90, 450, 180]\nfrozen = [\"mid\"]");
  fs::path file = dir / "p.toml";
  std::ofstream(file) << text;
  Project p = read_project(file.string(), test::shipped_scales());
  CHECK(p.design.orientation[0] == Approx(deg_to_rad(270)));
  CHECK(p.design.orientation[1] == Approx(deg_to_rad(90)));
  CHECK(p.design.orientation[2] == Approx(kPi));
  CHECK(p.design.frozen == std::vector<bool>{false, true, false});
}
