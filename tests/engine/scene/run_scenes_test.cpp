#include "engine/scene/run_scenes.h"

#include <catch2/catch.hpp>

#include <algorithm>

#include "engine/io/csv_table.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::scene;

namespace {

bool has_label(const Scene& s, const std::string& text) {
  return std::any_of(s.labels.begin(), s.labels.end(),
                     [&](const Label& l) { return l.text == text; });
}

}  // namespace

TEST_CASE("run scenes: a learning curve becomes one chart per numeric column, two charts wide") {
  const CsvTable t = parse_csv(
      "iteration,mean_return,success_rate,speed_m_s,note\n1,0.5,0.1,0.01,a\n2,1.5,0.3,0.02,b\n3,2."
      "5,0.4,0.05,c\n",
      "curves.csv");
  const Scene s = run_curves_scene(t, "run");
  CHECK(s.title == "run");
  CHECK(has_label(s, "run: mean_return"));
  CHECK(has_label(s, "success_rate"));
  CHECK(has_label(s, "speed_m_s"));
  CHECK_FALSE(has_label(s, "note"));  // not numeric
  CHECK(run_curves_offset(0, 3).x == 0.0);
  CHECK(run_curves_offset(1, 3).x == kChartColumnStride);
  CHECK(run_curves_offset(2, 3).y == -kChartStride);
  CHECK(run_curves_offset(1, 2).y == -kChartStride);  // two charts: one column
}

TEST_CASE("run scenes: a method comparison is one chart of every method's mean best score") {
  const CsvTable t = parse_csv(
      "evaluation,bo_mean,bo_min,bo_max,random_mean,random_min,random_max\n1,1,0,2,0.5,0,1\n",
      "best_so_far.csv");
  const Scene s = run_curves_scene(t);
  CHECK(has_label(s, "best_so_far.csv: mean best score so far"));
}

TEST_CASE("run scenes: a design history stacks orientation, score and trust-region side") {
  const CsvTable t =
      parse_csv("iteration,head_deg,tail_deg,score,tr_side_deg\n0,0,10,1.0,30\n1,5,12,1.5,60\n",
                "design_history.csv");
  const Scene s = design_history_scene(t, "codesign");
  CHECK(has_label(s, "codesign: orientation (deg)"));
  CHECK(has_label(s, "score"));
  CHECK(has_label(s, "trust-region side [deg]"));
  const CsvTable no_side = parse_csv("iteration,score\n0,1\n1,2\n", "h.csv");
  const Scene one = design_history_scene(no_side);
  CHECK(has_label(one, "h.csv: score"));  // the first present chart carries the title
  CHECK_FALSE(has_label(one, "trust-region side [deg]"));
}

TEST_CASE(
    "run scenes: a batch's curves.csv is one band chart per project, a legend entry per method") {
  const CsvTable t = parse_csv(
      "project,method,round,control_steps,speed_m_s_mean,speed_m_s_std,seeds\n"
      "robot_i_nav,trust_region,0,2048,0.01,0.005,3\nrobot_i_nav,trust_region,1,4096,0.05,0.01,3\n"
      "robot_i_nav,fixed_rl,0,2048,0.02,0.0,3\nrobot_i_nav,fixed_rl,1,4096,0.04,0.02,3\n"
      "robot_s_nav,trust_region,0,2048,0.03,0.01,3\nrobot_s_nav,trust_region,1,4096,0.06,0.01,3\n",
      "curves.csv");
  REQUIRE(t.text(0, 0) == "robot_i_nav");
  const Scene s = run_curves_scene(t, "fig6");
  CHECK(has_label(s, "fig6: robot_i_nav: speed_m_s (mean ± std over seeds)"));
  CHECK(has_label(s, "robot_s_nav: speed_m_s (mean ± std over seeds)"));
  CHECK(has_label(s, "fixed_rl"));
  CHECK(std::count_if(s.polylines.begin(), s.polylines.end(), [](const Polyline& l) {
          return l.fill.a > 0;
        }) == 3);  // one band segment per method and project
}

TEST_CASE("run scenes: a table with nothing to plot is a user error naming the file") {
  CHECK_THAT(
      test::error_of([] { design_history_scene(parse_csv("iteration,note\n0,x\n", "h.csv")); }),
      Catch::StartsWith("h.csv: no design history to plot"));
  CHECK_THAT(test::error_of([] { run_curves_scene(parse_csv("name,note\na,b\n", "c.csv")); }),
             Catch::Contains("c.csv"));
}
