#include "engine/bench/sim_bench.h"

#include <algorithm>

#include "engine/bench/accuracy_bench.h"
#include "engine/model/chain_robot.h"
#include "engine/model/enum_names.h"
#include "engine/task/open_loop_run.h"

namespace squama {

SimBenchResult bench_sim(int links, SimMode mode, double seconds, int repeats, const ScaleLibrary& scales,
                         const SimBenchScheme& scheme) {
  ChainSpec spec;
  spec.links = links;
  Project p = make_chain_robot(spec);
  p.sim.mode = mode;
  p.sim.integrator = scheme.integrator;
  p.sim.time_step = scheme.time_step;
  p.sim.engine = scheme.engine;
  SimModel model(p, scales);
  std::vector<double> wall;
  SimBenchResult r;
  for (int i = 0; i < repeats; ++i) {
    Simulator sim(model);
    OpenLoopRun run = run_open_loop(sim, seconds, 0.0);
    wall.push_back(run.summary.wall_seconds);
    r.com_displacement = run.summary.com_displacement;
    r.time_step = p.sim.time_step;
  }
  std::sort(wall.begin(), wall.end());
  double median = wall[wall.size() / 2];
  long steps = std::lround(seconds / p.sim.time_step);
  r.links = links;
  r.mode = mode;
  r.engine = model.engine();
  r.repeats = repeats;
  r.us_per_step = 1e6 * median / steps;
  r.us_per_sim_ms = 1e6 * median / (seconds * 1e3);
  r.realtime_factor = seconds / median;
  r.integrator = scheme.integrator;
  const AccuracyResult a = measure_accuracy({"bench", p, seconds}, {{scheme.integrator, scheme.time_step}}, scales)[0];
  r.com_error = a.com_error;
  r.heading_error_deg = a.heading_error_deg;
  return r;
}

nlohmann::json bench_json(const SimBenchResult& r) {
  return {{"links", r.links},
          {"mode", name_of(sim_mode_names(), r.mode)},
          {"engine", name_of(sim_engine_names(), r.engine)},
          {"us_per_step", r.us_per_step},
          {"us_per_sim_ms", r.us_per_sim_ms},
          {"time_step", r.time_step},
          {"integrator", name_of(integrator_names(), r.integrator)},
          {"com_error", r.com_error},
          {"heading_error_deg", r.heading_error_deg},
          {"realtime_factor", r.realtime_factor},
          {"com_displacement_m", r.com_displacement},
          {"repeats", r.repeats}};
}

}  // namespace squama
