// The paper's benchmark robots (Sec. 7, Fig. 6): S, I and Y topologies for
// point navigation at 1 ms physics and 2 Hz control, every friction
// coefficient from {0.2, 1.0}; each simulates an episode of random actions
// without diverging.
#include <catch2/catch.hpp>

#include "engine/learn/evaluate.h"
#include "engine/model/topology.h"
#include "engine/problem/navigation_problem.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("benchmark robots: S, I and Y are letter-shaped navigation robots with {0.2, 1.0} friction") {
  struct Robot {
    const char* file;
    size_t links;
    double body_length;
  };
  for (const Robot& r : {Robot{"robot_i_nav.toml", 5, 0.5}, Robot{"robot_s_nav.toml", 6, 0.6},
                         Robot{"robot_y_nav.toml", 6, 0.4}}) {
    INFO(r.file);
    const NavigationProblem nav =
        load_navigation_problem(test::project_path(r.file).string(), "", test::shipped_scales());
    const Project& p = nav.project;
    CHECK(p.links.size() == r.links);
    CHECK(p.body_length() == Approx(r.body_length));
    CHECK(p.sim.time_step == 0.001);
    CHECK(p.sim.control_rate == 2.0);
    for (const Link& l : p.links)
      for (double mu : test::shipped_scales().at(l.scale).mu) CHECK((mu == 0.2 || mu == 1.0));
    std::unique_ptr<Environment> env = nav.make_env();
    const Evaluation e = evaluate(*env, random_actions(env->action_size(), 3), 1, 5);
    CHECK(e.summary.diverged == 0);
    CHECK(e.control_steps == 64);
  }
  // The Y branches: its body has three joints (neck and both shoulders).
  const Project y = test::shipped_project("robot_y_nav.toml");
  int at_body = 0;
  for (const Joint& j : y.joints) at_body += (j.parent == 1 || j.child == 1) ? 1 : 0;
  CHECK(at_body == 3);
}
