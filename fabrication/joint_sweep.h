// Turning each joint through its limits in the assembly and checking that no
// part on the parent's side touches one on the child's (CGAL, exact
// predicates). A link's side is its stack, its scales, the servo cases in its
// seats and the adapter parts of the joint it hangs from.
#pragma once

#include <string>
#include <vector>

#include "engine/model/project.h"
#include "fabrication/fabricate.h"

namespace squama::fab {

struct Interference {
  int joint = -1;
  double angle = 0.0;  // rad
  std::string parent_part, child_part;
  // Siblings (sweep_siblings): the other child's joint and angle; child_part
  // is then the other child's part.
  int other_joint = -1;
  double other_angle = 0.0;
};

// Angles from lower to upper in steps of at most `step` (rad), both limits included.
std::vector<double> sweep_angles(const Joint& joint, double step);

// Every interference found over the sweep of every joint (empty: all clear).
std::vector<Interference> sweep_joints(const Project& project, const FabricationResult& fab,
                                       double step);

// Two children of one parent turned together over a grid of their angles
// (steps of at most `step` each): every pair of their parts that touch
// (parent_part: the first child's, child_part: the second's).
std::vector<Interference> sweep_siblings(const Project& project, const FabricationResult& fab, double step);

}  // namespace squama::fab
