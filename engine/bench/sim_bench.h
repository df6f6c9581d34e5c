// `squama bench sim`: the benchmark chain robot (model/chain_robot.h) run
// open loop for a fixed simulated time, median over repeats.
#pragma once

#include <nlohmann/json.hpp>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"

namespace squama {

struct SimBenchResult {
  int links = 0;
  SimMode mode = SimMode::planar;
  SimEngine engine = SimEngine::simbody;  // the engine that ran it
  double us_per_step = 0.0;       // median wall time per physics step
  double us_per_sim_ms = 0.0;     // median wall time per simulated millisecond
  double realtime_factor = 0.0;   // simulated seconds per wall second
  double com_displacement = 0.0;  // m
  double time_step = 0.0;
  Integrator integrator = Integrator::implicit_euler;
  int repeats = 0;
  // Beside the speed, the accuracy of the same run against ROS2 at 1/16 ms
  // (bench/accuracy_bench.h): COM displacement (relative) and final heading.
  double com_error = 0.0, heading_error_deg = 0.0;
};

struct SimBenchScheme {
  Integrator integrator = Integrator::implicit_euler;
  double time_step = 1e-3;  // s
  SimEngine engine = SimEngine::automatic;
};

SimBenchResult bench_sim(int links, SimMode mode, double seconds, int repeats, const ScaleLibrary& scales,
                         const SimBenchScheme& scheme = {});
nlohmann::json bench_json(const SimBenchResult& r);

}  // namespace squama
