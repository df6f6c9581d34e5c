// `squama bench accuracy`: how far a scheme and step are from the converged
// answer. Every convergence case (the robots the convergence tests run) is
// simulated open loop for 10 s with the candidate (integrator, step) and with
// the reference, ROS2 at 1/16 of the paper's 1 ms; the COM displacement's
// relative error and the final heading's error are what the integrator issue
// holds to <= 2% and <= 2 deg.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"

namespace squama {

struct AccuracyCase {
  std::string name;
  Project project;
  double seconds = 10.0;
};

// The square-wave rearward 3-link robot, the 5-link travelling sine, the
// Fig. 2 directional robot and the square wave in contact mode.
std::vector<AccuracyCase> accuracy_cases(const ScaleLibrary& scales);

struct AccuracyResult {
  std::string name;
  Integrator integrator = Integrator::implicit_euler;
  double time_step = 0.0, reference_step = 0.0;  // s
  double com_m = 0.0, reference_com_m = 0.0;     // COM displacement after the run
  double com_error = 0.0;                        // relative
  double heading_deg = 0.0, reference_heading_deg = 0.0;
  double heading_error_deg = 0.0;
  double us_per_sim_ms = 0.0;  // wall time of the candidate run
  std::string diverged;        // the divergence message, if the candidate diverged
};

// ROS2 at 1/16 of 1 ms: on the square-wave robot it agrees with ROS2 at 1/32
// within 0.02% (COM) and 0.01 deg (heading); implicit Euler at 1/32 is still
// 0.1 deg away.
constexpr double kReferenceStep = 6.25e-5;  // s

struct Scheme {
  Integrator integrator = Integrator::implicit_euler;
  double time_step = 1e-3;  // s
};

// One result per scheme, each against one reference run of the case.
std::vector<AccuracyResult> measure_accuracy(const AccuracyCase& c,
                                             const std::vector<Scheme>& schemes,
                                             const ScaleLibrary& scales);
nlohmann::json accuracy_json(const AccuracyResult& r);

}  // namespace squama
