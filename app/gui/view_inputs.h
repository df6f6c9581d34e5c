// What a rendered view needs, loaded from the files a user names: the
// project (or a run directory holding project.toml and trajectory.csv), an
// optional design file, trajectory and CSV; and the scene of each view.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "engine/io/csv_table.h"
#include "engine/io/trajectory.h"
#include "engine/model/project.h"
#include "engine/scale/scale_library.h"
#include "engine/scene/scene.h"
#include "engine/learn/evaluate.h"
#include "engine/sim/sim_model.h"
#include "engine/problem/live_run.h"
#include "fabrication/mesh_io.h"

namespace squama::gui {

inline constexpr const char* kViewNames =
    "friction, topology, simulation, simulation3d, curves, history, fabrication";

struct ViewRequest {
  std::string source;  // project file or run directory
  std::string view;    // one of kViewNames
  std::string design_file;
  std::string trajectory_file;
  std::string csv_file;
  std::string link;
  std::string scales_dir;
  std::string policy_file;  // a policy task: default RUN/policy.json when present
  std::optional<double> time;
  double explode_mm = 0.0;  // fabrication view: lift each stack level by this much (exploded view)
  // Live simulation of a policy task: the start of episode `episode` of
  // `squama eval --seed seed` (targets, the delivery object).
  std::uint64_t seed = 1;
  std::uint64_t episode = 0;
};

struct ViewInputs {
  ViewRequest request;
  ScaleLibrary scales;
  Project project;
  std::optional<Trajectory> trajectory;
  std::optional<CsvTable> csv;
  std::string policy_file;  // the policy in use (empty: none)
  ActionRule policy;        // point navigation's action rule (null: zero actions)
  std::vector<fab::NamedMesh> meshes;  // fabrication view, mm
};

inline bool is_simulation_view(const std::string& view) { return view == "simulation" || view == "simulation3d"; }

// Reads and validates everything the view needs; UserError (file:line) otherwise.
ViewInputs load_view_inputs(const ViewRequest& request);

// The robot at time t of the trajectory (its first link's path drawn).
// Without a trajectory the project is simulated live up to t (its gait, or
// point navigation with the policy; COM path, friction arrows and targets
// drawn); t <= 0 shows the rest pose. `in.request.view` == "simulation3d"
// draws it in 3D.
scene::Scene simulation_scene(const ViewInputs& in, double t);

// Frames at increasing times: from the trajectory, or from one live
// simulation of the project that each call carries forward.
class SimulationFrames {
 public:
  explicit SimulationFrames(const ViewInputs& in);
  ~SimulationFrames();
  double start() const;
  // The default span of a sequence: the trajectory's end, or --time, or the
  // project's simulation.duration.
  double end() const;
  scene::Scene at(double t);

 private:
  const ViewInputs& in_;
  std::unique_ptr<SimModel> model_;
  std::unique_ptr<LiveRun> run_;
};

// The scene of request.view.
scene::Scene view_scene(const ViewInputs& in);

}  // namespace squama::gui
