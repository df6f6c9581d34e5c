// The compiled simulation model of a project: a Simbody multibody system with
// anisotropic friction and servo force elements. Any number of Simulators
// (each owning its state) may use one SimModel, but only from one thread at a
// time: Simbody 3.7's GeneralForceSubsystem keeps a single task object that
// realize(Dynamics) fills in, so two threads realizing one System race. Parallel
// workers therefore build a SimModel each from the shared, read-only Project;
// Simulator::step() detects concurrent use and throws.
#pragma once

#include <array>

#include <atomic>
#include <memory>
#include <vector>

#include "engine/contact/collision_world.h"
#include "engine/friction/friction_law.h"
#include "engine/model/project.h"
#include "engine/model/topology.h"
#include "engine/scale/scale_library.h"
#include "engine/sim/servo_model.h"

namespace squama {

// One friction contact: a point in a body frame carrying part of its weight.
struct ContactPoint {
  int link = -1;     // the body: a link, or link_count() + k for object k
  Vec2 local;        // m, link frame (x, y)
  double z = 0.0;    // m, link frame height (contact mode: the bottom face)
  double fn = 0.0;   // N: the normal force (planar), the static share of the weight (contact)
  double stiffness = 0.0;  // N/m, contact mode penalty spring
  double damping = 0.0;    // N*s/m, contact mode penalty damper
};

// A contact's whole force (friction + normal) and the point it acts at, world.
struct ContactForce3 {
  std::array<double, 3> point{};  // m
  std::array<double, 3> force{};  // N
};

struct SimModelImpl;  // Simbody internals (sim/sim_model_impl.h)
namespace kernel {
struct KernelModel;  // the planar kernel's compiled model (sim/kernel/kernel_model.h)
}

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
  // Planar mode's movable objects ([[world.object]]) are bodies after the
  // links: body i < link_count() is link i, body link_count() + k object k.
  int object_count() const { return static_cast<int>(project_.world.objects.size()); }
  int body_count() const { return link_count() + object_count(); }
  double body_mass(int body) const {
    return body < link_count() ? project_.links[body].mass : project_.world.objects[body - link_count()].mass;
  }
  // Object k's centre of mass (its Simbody body frame's origin) in its own
  // frame, and its inertia about it.
  const PlanarMass& object_mass_properties(int k) const { return object_mass_[k]; }
  const std::vector<ContactPoint>& contacts() const { return contacts_; }
  const FrictionPolygon& polygon(int link) const { return polygons_[link]; }
  const FrictionLaw& friction_law() const { return law_; }
  const ServoParams& servo(int joint) const { return servos_[joint]; }
  int steps_per_control() const { return steps_per_control_; }
  bool contact_mode() const { return project_.sim.mode == SimMode::contact; }
  // Planar mode: what links touch besides the ground (empty in contact mode).
  const CollisionWorld& collision_world() const { return collision_; }

  const SimModelImpl& impl() const { return *impl_; }
  // The engine that steps this model: resolved_engine() of the project's
  // settings. The planar kernel's model exists when it is the planar kernel.
  SimEngine engine() const { return engine_; }
  const kernel::KernelModel* kernel() const { return kernel_.get(); }

  // Marks the model busy for one Simbody computation; throws InternalError
  // when another thread is already inside (see the class comment).
  class Exclusive {
   public:
    explicit Exclusive(const SimModel& model);
    ~Exclusive();
    Exclusive(const Exclusive&) = delete;
    Exclusive& operator=(const Exclusive&) = delete;

   private:
    const SimModel& model_;
  };

 private:
  Project project_;
  Topology topology_;
  std::vector<ContactPoint> contacts_;
  std::vector<FrictionPolygon> polygons_;
  std::vector<ServoParams> servos_;
  FrictionLaw law_;
  CollisionWorld collision_;
  std::vector<PlanarMass> object_mass_;
  int steps_per_control_ = 500;
  std::unique_ptr<SimModelImpl> impl_;
  SimEngine engine_ = SimEngine::simbody;
  std::unique_ptr<kernel::KernelModel> kernel_;
  mutable std::atomic<int> users_{0};
};

// Contact points per link along its axis: 2-point Gauss-Legendre stations
// x = +-L/(2 sqrt 3), which reproduce a uniformly loaded link's rotational
// friction moment (second moment L^2/12), each carrying half the weight.
std::vector<ContactPoint> planar_contact_points(const Project& project);

// Contact mode: the four bottom corners of a link's footprint at the Gauss
// stations x = +-L/(2 sqrt 3), y = +-W/2, z = -H/2, each a penalty
// spring-damper sized so the link rests at simulation.contact_sinkage with
// damping ratio simulation.contact_damping_ratio.
std::vector<ContactPoint> ground_contact_points(const Project& project, const Topology& topology);

}  // namespace squama
