#include "engine/design/robustness.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "engine/design/design_objective.h"
#include "engine/design/design_table.h"
#include "engine/sim/divergence.h"
#include "engine/sim/sim_model.h"
#include "engine/sim/simulator.h"
#include "engine/task/open_loop_run.h"
#include "engine/util/angles.h"
#include "engine/util/rng.h"
#include "engine/util/statistics.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

RobustnessTrial run_trial(Simulator& sim, const Project& p, std::vector<double> orientation) {
  RobustnessTrial t;
  t.orientation = std::move(orientation);
  sim.reset(t.orientation);
  try {
    const RunSummary s = run_open_loop(sim, p.sim.duration, 0.0).summary;
    t.rotation_deg = rad_to_deg(std::abs(s.heading_change));
    t.score = objective_score(p, s);
  } catch (const SimulationDiverged&) {
    t.diverged = true;
  }
  return t;
}

}  // namespace

RobustnessResult evaluate_robustness(const Project& p, const ScaleLibrary& scales,
                                     const std::vector<double>& design,
                                     const RobustnessOptions& o) {
  if (p.task.type != TaskType::open_loop)
    throw UserError(
        p.source_file +
        ": [task] type: robustness runs the frozen open-loop gait; it needs \"open_loop\"");
  RobustnessResult r;
  r.trials.resize(static_cast<size_t>(std::max(0, o.trials)));
  std::atomic<int> next{-1};  // -1: the nominal design
  auto worker = [&] {
    const SimModel model(p, scales);  // one model per thread (sim_model.h)
    Simulator sim(model);
    for (int k; (k = next.fetch_add(1)) < o.trials;) {
      if (k < 0) {
        r.nominal = run_trial(sim, p, design);
        continue;
      }
      Rng rng(o.seed, static_cast<std::uint64_t>(k));
      std::vector<double> d = design;
      for (double& x : d) x = wrap_two_pi(x + o.perturb * (2.0 * rng.uniform() - 1.0));
      r.trials[static_cast<size_t>(k)] = run_trial(sim, p, std::move(d));
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < std::max(1, o.workers); ++w) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  std::vector<double> rotation, score;
  for (const RobustnessTrial& t : r.trials) {
    if (t.diverged) {
      ++r.diverged;
      continue;
    }
    rotation.push_back(t.rotation_deg);
    score.push_back(t.score);
  }
  if (!rotation.empty()) {
    r.mean_rotation_deg = mean_of(rotation);
    r.std_rotation_deg = sample_std(rotation);
    r.min_rotation_deg = *std::min_element(rotation.begin(), rotation.end());
    r.max_rotation_deg = *std::max_element(rotation.begin(), rotation.end());
    r.mean_score = mean_of(score);
    r.min_score = *std::min_element(score.begin(), score.end());
  }
  return r;
}

nlohmann::json robustness_json(const Project& p, const RobustnessResult& r,
                               const RobustnessOptions& o) {
  const std::string label = objective_label(p);
  return {{"project", p.source_file},
          {"design_deg", to_degrees(r.nominal.orientation)},
          {"perturb_deg", rad_to_deg(o.perturb)},
          {"seed", o.seed},
          {"trials", static_cast<int>(r.trials.size())},
          {"diverged_trials", r.diverged},
          {"nominal_rotation_deg", r.nominal.rotation_deg},
          {"mean_rotation_deg", r.mean_rotation_deg},
          {"min_rotation_deg", r.min_rotation_deg},
          {"max_rotation_deg", r.max_rotation_deg},
          {"std_rotation_deg", r.std_rotation_deg},
          {"retained_rotation",
           r.nominal.rotation_deg > 0 ? r.mean_rotation_deg / r.nominal.rotation_deg : 0.0},
          {"objective", label},
          {"nominal_" + label, r.nominal.score},
          {"mean_" + label, r.mean_score},
          {"min_" + label, r.min_score}};
}

std::string robustness_trials_csv(const Project& p, const RobustnessResult& r) {
  std::string out =
      "trial" + link_degree_header(p) + ",rotation_deg," + objective_label(p) + ",diverged\n";
  auto row = [&](const std::string& name, const RobustnessTrial& t) {
    out += name + degree_cells(t.orientation) + "," +
           csv_number(t.diverged ? NAN : t.rotation_deg) + "," +
           csv_number(t.diverged ? NAN : t.score) + "," + (t.diverged ? "1" : "0") + "\n";
  };
  row("nominal", r.nominal);
  for (size_t k = 0; k < r.trials.size(); ++k) row(std::to_string(k), r.trials[k]);
  return out;
}

}  // namespace squama
