// One name table per enum of the data model, shared by the project reader,
// the writer, the CLI's choices and every report: the file spelling of each
// value, in one place (as MuJoCo's xml reader and writer share one map per
// attribute).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/model/project.h"

namespace squama {

template <class E>
using NameTable = std::vector<std::pair<E, const char*>>;

const NameTable<TaskType>& task_type_names();    // none, open_loop, point_navigation, delivery, ski
const NameTable<Wave>& wave_names();             // square, sine
const NameTable<TargetPattern>& target_pattern_names();  // random, line
const NameTable<Objective>& objective_names();   // forward_distance, turning, rotation, displacement
const NameTable<SimMode>& sim_mode_names();      // planar, contact
const NameTable<SimEngine>& sim_engine_names();  // automatic, planar_kernel, simbody
const NameTable<Integrator>& integrator_names();  // implicit_euler, rosenbrock2

// The file spelling of `value`.
template <class E>
const char* name_of(const NameTable<E>& table, E value) {
  for (const auto& [v, name] : table)
    if (v == value) return name;
  return table.front().second;
}

// Every spelling, in table order (for choice lists and help texts).
template <class E>
std::vector<std::string> names(const NameTable<E>& table) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.push_back(entry.second);
  return out;
}

// The value spelled `name`; `fallback` when none is (callers check the
// spelling against names() first).
template <class E>
E value_of(const NameTable<E>& table, const std::string& name, E fallback) {
  for (const auto& [v, n] : table)
    if (name == n) return v;
  return fallback;
}

}  // namespace squama
