#include "engine/bench/accuracy_bench.h"

#include <cmath>

#include "engine/io/data_dir.h"
#include "engine/model/chain_robot.h"
#include "engine/model/enum_names.h"
#include "engine/parsing/project_reader.h"
#include "engine/task/open_loop_run.h"
#include "engine/util/angles.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

RunSummary run(Project p, Integrator integrator, double h, double seconds,
               const ScaleLibrary& scales) {
  p.sim.integrator = integrator;
  p.sim.time_step = h;
  // The planar kernel steps implicit Euler only: ROS2 (the reference) is Simbody's.
  if (integrator != Integrator::implicit_euler && p.sim.engine == SimEngine::planar_kernel)
    p.sim.engine = SimEngine::simbody;
  SimModel model(p, scales);
  Simulator sim(model);
  return run_open_loop(sim, seconds, 0.0).summary;
}

}  // namespace

std::vector<AccuracyCase> accuracy_cases(const ScaleLibrary& scales) {
  auto shipped = [&](const char* file) {
    return read_project((data_dir() / "projects" / file).string(), scales);
  };
  std::vector<AccuracyCase> out;
  out.push_back({"square_wave_rearward", shipped("three_link_square_rearward.toml")});
  ChainSpec spec;
  spec.links = 5;
  out.push_back({"chain5_sine", make_chain_robot(spec)});
  out.push_back({"fig2_directional", shipped("fig2_directional.toml")});
  out.push_back({"square_wave_contact", shipped("three_link_square_contact.toml")});
  return out;
}

std::vector<AccuracyResult> measure_accuracy(const AccuracyCase& c,
                                             const std::vector<Scheme>& schemes,
                                             const ScaleLibrary& scales) {
  RunSummary ref = run(c.project, Integrator::rosenbrock2, kReferenceStep, c.seconds, scales);
  std::vector<AccuracyResult> out;
  for (const Scheme& scheme : schemes) {
    AccuracyResult r;
    r.name = c.name;
    r.integrator = scheme.integrator;
    r.time_step = scheme.time_step;
    r.reference_step = kReferenceStep;
    RunSummary cand;
    try {
      cand = run(c.project, scheme.integrator, scheme.time_step, c.seconds, scales);
    } catch (const UserError& e) {  // a scheme that diverges is a result, not a failed benchmark
      r.diverged = e.what();
      out.push_back(r);
      continue;
    }
    r.com_m = cand.com_displacement;
    r.reference_com_m = ref.com_displacement;
    r.com_error = std::abs(cand.com_displacement - ref.com_displacement) / ref.com_displacement;
    r.heading_deg = rad_to_deg(cand.heading_change);
    r.reference_heading_deg = rad_to_deg(ref.heading_change);
    r.heading_error_deg = std::abs(r.heading_deg - r.reference_heading_deg);
    r.us_per_sim_ms = 1e6 * cand.wall_seconds / (c.seconds * 1e3);
    out.push_back(r);
  }
  return out;
}

nlohmann::json accuracy_json(const AccuracyResult& r) {
  if (!r.diverged.empty())
    return {{"case", r.name},
            {"integrator", name_of(integrator_names(), r.integrator)},
            {"time_step", r.time_step},
            {"diverged", r.diverged}};
  return {{"case", r.name},
          {"integrator", name_of(integrator_names(), r.integrator)},
          {"time_step", r.time_step},
          {"reference_step", r.reference_step},
          {"com_displacement_m", r.com_m},
          {"reference_com_displacement_m", r.reference_com_m},
          {"com_error", r.com_error},
          {"heading_change_deg", r.heading_deg},
          {"reference_heading_change_deg", r.reference_heading_deg},
          {"heading_error_deg", r.heading_error_deg},
          {"us_per_sim_ms", r.us_per_sim_ms}};
}

}  // namespace squama
