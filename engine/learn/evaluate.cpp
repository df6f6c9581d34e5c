#include "engine/learn/evaluate.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace squama {

ActionRule deterministic_policy(const Policy& policy) {
  auto p = std::make_shared<Policy>(policy);
  auto ws = std::make_shared<ActWorkspace>();
  auto norm = std::make_shared<std::vector<double>>(policy.ac.observations());
  return [p, ws, norm](const double* obs, double* action) {
    p->obs_norm.apply(obs, norm->data());
    act_mean(p->ac, norm->data(), *ws, action);
  };
}

ActionRule zero_actions() {
  return [](const double*, double*) {};  // actions arrive zeroed (see evaluate)
}

ActionRule random_actions(int actions, std::uint64_t seed) {
  auto rng = std::make_shared<Rng>(seed, 7);
  return [rng, actions](const double*, double* action) {
    for (int j = 0; j < actions; ++j) action[j] = 2.0 * rng->uniform() - 1.0;
  };
}

double Evaluation::return_standard_error() const {
  const size_t n = returns.size();
  if (n < 2) return 0.0;
  double mean = 0.0, ss = 0.0;
  for (double r : returns) mean += r;
  mean /= static_cast<double>(n);
  for (double r : returns) ss += (r - mean) * (r - mean);
  return std::sqrt(ss / static_cast<double>(n - 1) / static_cast<double>(n));
}

Evaluation evaluate(Environment& env, const ActionRule& rule, int episodes, std::uint64_t seed,
                    const StepObserver& observer) {
  Evaluation out;
  std::vector<double> obs(env.observation_size()), action(env.action_size());
  for (int k = 0; k < episodes; ++k) {
    Rng rng(seed, std::uint64_t(k));
    env.reset(rng);
    if (observer) observer(k, -1, env);
    double total = 0;
    for (int t = 0;; ++t) {
      env.observe(obs.data());
      std::fill(action.begin(), action.end(), 0.0);
      rule(obs.data(), action.data());
      const StepResult r = env.step(action.data(), rng);
      ++out.control_steps;
      total += r.reward;
      if (observer) observer(k, t, env);
      if (r.done()) break;
    }
    out.episodes.push_back(env.metrics());
    out.returns.push_back(total);
  }
  out.summary = env.summarize(out.episodes, out.returns);
  return out;
}

}  // namespace squama
