#include "engine/model/enum_names.h"

namespace squama {

const NameTable<TaskType>& task_type_names() {
  static const NameTable<TaskType> t = {
      {TaskType::none, "none"}, {TaskType::open_loop, "open_loop"}, {TaskType::point_navigation, "point_navigation"},
      {TaskType::delivery, "delivery"}, {TaskType::ski, "ski"}};
  return t;
}

const NameTable<Wave>& wave_names() {
  static const NameTable<Wave> t = {{Wave::square, "square"}, {Wave::sine, "sine"}};
  return t;
}

const NameTable<TargetPattern>& target_pattern_names() {
  static const NameTable<TargetPattern> t = {{TargetPattern::random, "random"},
                                             {TargetPattern::line, "line"}};
  return t;
}

const NameTable<Objective>& objective_names() {
  static const NameTable<Objective> t = {{Objective::forward_distance, "forward_distance"},
                                         {Objective::turning, "turning"},
                                         {Objective::rotation, "rotation"},
                                         {Objective::displacement, "displacement"}};
  return t;
}

const NameTable<SimEngine>& sim_engine_names() {
  static const NameTable<SimEngine> t = {{SimEngine::automatic, "automatic"},
                                         {SimEngine::planar_kernel, "planar_kernel"},
                                         {SimEngine::simbody, "simbody"}};
  return t;
}

const NameTable<SimMode>& sim_mode_names() {
  static const NameTable<SimMode> t = {{SimMode::planar, "planar"}, {SimMode::contact, "contact"}};
  return t;
}

const NameTable<Integrator>& integrator_names() {
  static const NameTable<Integrator> t = {{Integrator::implicit_euler, "implicit_euler"},
                                          {Integrator::rosenbrock2, "rosenbrock2"}};
  return t;
}

}  // namespace squama
