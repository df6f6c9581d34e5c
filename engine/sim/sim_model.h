// The compiled, read-only simulation model of a project: a Simbody multibody
// system with anisotropic friction and servo force elements. One SimModel is
// shared by any number of Simulators (one per worker), each owning its state.
#pragma once

#include <memory>
#include <vector>

#include "engine/friction/friction_law.h"
#include "engine/model/project.h"
#include "engine/model/topology.h"
#include "engine/scale/scale_library.h"
#include "engine/sim/servo_model.h"

namespace squama {

// One friction contact: a point in a link frame carrying part of its weight.
struct ContactPoint {
  int link = -1;
  Vec2 local;        // m, link frame
  double fn = 0.0;   // N, normal force (planar mode)
};

struct SimModelImpl;  // Simbody internals (sim/sim_model_impl.h)

class SimModel {
 public:
  // Builds the Simbody system. The project must have passed read_project().
  SimModel(const Project& project, const ScaleLibrary& scales);
  ~SimModel();
  SimModel(const SimModel&) = delete;
  SimModel& operator=(const SimModel&) = delete;

  const Project& project() const { return project_; }
  const Topology& topology() const { return topology_; }
  int link_count() const { return static_cast<int>(project_.links.size()); }
  int joint_count() const { return static_cast<int>(project_.joints.size()); }
  const std::vector<ContactPoint>& contacts() const { return contacts_; }
  const FrictionPolygon& polygon(int link) const { return polygons_[link]; }
  const FrictionLaw& friction_law() const { return law_; }
  const ServoParams& servo(int joint) const { return servos_[joint]; }
  int steps_per_control() const { return steps_per_control_; }

  const SimModelImpl& impl() const { return *impl_; }

 private:
  Project project_;
  Topology topology_;
  std::vector<ContactPoint> contacts_;
  std::vector<FrictionPolygon> polygons_;
  std::vector<ServoParams> servos_;
  FrictionLaw law_;
  int steps_per_control_ = 500;
  std::unique_ptr<SimModelImpl> impl_;
};

// Contact points per link along its axis: 2-point Gauss-Legendre stations
// x = +-L/(2 sqrt 3), which reproduce a uniformly loaded link's rotational
// friction moment (second moment L^2/12), each carrying half the weight.
std::vector<ContactPoint> planar_contact_points(const Project& project);

}  // namespace squama
