#include "engine/report/project_summary.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>

#include "scale_library_fixture.h"

using namespace squama;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// The rows of the table whose header line starts with `header`, up to the blank line.
std::vector<std::string> table(const std::string& text, const std::string& header) {
  std::vector<std::string> rows;
  bool in = false;
  for (const std::string& l : lines_of(text)) {
    if (l.rfind(header, 0) == 0)
      in = true;
    else if (in && l.empty())
      break;
    if (in) rows.push_back(l);
  }
  return rows;
}

}  // namespace

TEST_CASE("project summary: the robot line counts links, joints, bodies, DOFs and lengths") {
  const std::string s =
      project_summary(test::shipped_project("robot_y_nav.toml"), test::shipped_scales());
  CHECK_THAT(s,
             Catch::Contains("6 links, 5 joints, 1 bodies, 8 DOFs (planar), total length 0.600 m, "
                             "body length 0.400 m (head 'head'), total mass 0.720 kg"));
  CHECK_THAT(s, Catch::Contains("control 2 Hz (500 steps per action)"));
  CHECK_THAT(
      s, Catch::Contains("rearward       mu   0.200 0.200 1.000 1.000 1.000 1.000 1.000 0.200"));
}

TEST_CASE(
    "project summary: link and joint tables stay aligned with names longer than the columns") {
  // robot_y_nav's joints (left_shoulder, right_shoulder) are longer than the default column.
  const std::string s =
      project_summary(test::shipped_project("robot_y_nav.toml"), test::shipped_scales());
  for (const std::string header : {"  #   link", "  #   joint"}) {
    const std::vector<std::string> rows = table(s, header);
    REQUIRE(rows.size() >= 6);
    for (const std::string& r : rows)
      CHECK(r.size() == rows[0].size());  // right-aligned last column
  }
  const std::vector<std::string> joints = table(s, "  #   joint");
  const size_t rest = joints[0].find("rest_deg") + std::string("rest_deg").size();
  for (size_t i = 1; i < joints.size(); ++i)
    CHECK(joints[i].substr(rest - 2, 2) == ".0");  // x.0 ends under it
}

TEST_CASE("scale table: every scale with its raw and effective profile at 45 deg steps") {
  const std::string s = scale_table(test::shipped_scales());
  CHECK_THAT(s, Catch::Contains("0°"));
  CHECK_THAT(s, Catch::Contains("315°"));
  for (const std::string& id : test::shipped_scales().ids()) CHECK_THAT(s, Catch::Contains(id));
  const std::vector<std::string> lines = lines_of(s);
  CHECK(std::count_if(lines.begin(), lines.end(), [](const std::string& l) {
          return l.find(" raw ") != std::string::npos;
        }) == static_cast<long>(test::shipped_scales().ids().size()));
}

TEST_CASE("project summary: a contact-mode robot counts its free bodies' 3D degrees of freedom") {
  const Project p = test::shipped_project("ski.toml");
  const std::string s = project_summary(p, test::shipped_scales());
  // One free body (6) and two hips: 8, where the planar count would say 5.
  CHECK_THAT(s, Catch::Contains("3 links, 2 joints, 1 bodies, 8 DOFs (3D)"));
}
