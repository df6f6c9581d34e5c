#include "engine/design/design_search.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>
#include <thread>

#include "engine/design/design_method.h"
#include "engine/design/design_table.h"
#include "engine/design/free_links.h"
#include "engine/design/trust_region.h"
#include "engine/io/json_file.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace fs = std::filesystem;

namespace {

constexpr const char* kCheckpointFormat = "squama-design-checkpoint-2";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string canonical(const std::string& m) {
  if (m == "bo_rl") return "bo";
  if (m == "random_rl") return "random";
  return m;
}

DesignLoopSettings loop_settings(const DesignSearchOptions& o) {
  DesignLoopSettings s;
  s.format = kCheckpointFormat;
  s.identity = {{"command", "design"}, {"method", canonical(o.method)}, {"seed", o.seed}, {"batch", o.batch}};
  if (canonical(o.method) == "nlopt") s.identity["nlopt_algorithm"] = o.settings.nlopt_algorithm;
  s.out_dir = o.out_dir;
  s.resume = o.resume;
  s.evaluations = o.evaluations;
  s.objective = o.score_name;
  s.progress = o.progress;
  return s;
}

class Search {
 public:
  Search(const Project& p, const ObjectiveFactory& make, const DesignSearchOptions& o)
      : p_(p), make_(make), o_(o), method_name_(canonical(o.method)), free_(p), loop_(p, loop_settings(o)) {
    if (free_.empty()) throw UserError(p.source_file + ": [design] frozen: every link is frozen; nothing to optimize");
  }

  DesignRunResult run() {
    if (method_name_ == "nlopt")
      run_nlopt();
    else
      run_method();
    return loop_.result();
  }

 private:
  bool stopping() const {
    return loop_.done() || (o_.stop_after > 0 && loop_.size() - loop_.recorded() >= o_.stop_after);
  }

  std::vector<double> embed(const DesignVector& x) const { return free_.embed(x); }
  DesignVector free_part(const std::vector<double>& full) const { return free_.free_part(full); }

  // Scores designs (from the checkpoint when replaying), in parallel, and
  // records them as round `round_`; returns the scores the method is told
  // (a diverged design: the worst score so far).
  std::vector<double> evaluate(const std::vector<std::vector<double>>& designs, int restart) {
    const int first = loop_.size();
    const size_t n = designs.size();
    std::vector<std::optional<double>> scores(n);
    std::vector<const DesignRecord*> replayed(n, nullptr);
    std::vector<size_t> todo;
    for (size_t i = 0; i < n; ++i) {
      replayed[i] = loop_.replay(first + static_cast<int>(i), designs[i]);
      if (!replayed[i]) todo.push_back(i);
    }
    const size_t w = std::min<size_t>(static_cast<size_t>(std::max(1, o_.workers)), todo.size());
    while (objectives_.size() < w) objectives_.push_back(make_());
    const auto t = std::chrono::steady_clock::now();
    auto work = [&](size_t worker) {
      for (size_t k = worker; k < todo.size(); k += w) scores[todo[k]] = objectives_[worker]->score(designs[todo[k]]);
    };
    if (w <= 1) {
      if (!todo.empty()) work(0);
    } else {
      std::vector<std::thread> threads;
      for (size_t k = 0; k < w; ++k) threads.emplace_back(work, k);
      for (std::thread& th : threads) th.join();
    }
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    std::vector<double> told;
    for (size_t i = 0; i < n; ++i) {
      DesignRecord r;
      if (replayed[i]) {
        r = *replayed[i];
      } else {
        r.round = round_;
        r.restart = restart;
        r.orientation = designs[i];
        r.diverged = !scores[i].has_value();
        r.score = scores[i].value_or(kNaN);
        r.score_se = kNaN;  // a deterministic simulation
        r.region_length = kNaN;
        r.control_steps = o_.control_steps_per_evaluation * (loop_.size() + 1);
        r.wall_seconds = (loop_.size() > 0 ? loop_.history().back().wall_seconds : 0.0) +
                         spent / static_cast<double>(todo.size());
      }
      const DesignRecord& added = loop_.add(r);
      told.push_back(added.diverged ? (std::isfinite(loop_.worst()) ? loop_.worst() : -1.0) : added.score);
    }
    ++round_;
    return told;
  }

  // Sets the region side of the round's records (after the method was told).
  void set_region(int count, double side) {
    std::vector<DesignRecord>& h = loop_.history();
    for (size_t i = h.size() - static_cast<size_t>(count); i < h.size(); ++i) h[i].region_length = side;
  }

  void finish_round() const {
    loop_.write(nullptr);
    const DesignRecord& last = loop_.history().back();
    loop_.progress(fmt::format("round {}  eval {}/{}  score {}", last.round, loop_.size(), o_.evaluations,
                               last.diverged ? "diverged" : fmt::format("{:.4g}", last.score)),
                   loop_.size() - loop_.recorded(), o_.evaluations - loop_.size());
  }

  void run_method() {
    OptimizerSettings settings = o_.settings;
    settings.trust_region = with_defaults(settings.trust_region, search_region_defaults());
    std::unique_ptr<DesignMethod> method = make_design_method(method_name_, free_.size(), settings);
    Rng rng(o_.seed, 0x5EED);
    {  // evaluation 0: the project's own design
      const std::vector<std::vector<double>> d0{embed(free_part(p_.design.orientation))};
      const std::vector<double> told = evaluate(d0, 0);
      method->observe({free_part(d0[0])}, told);
      set_region(1, method->region_length());
      finish_round();
    }
    while (!stopping()) {
      int count = std::min(o_.batch, o_.evaluations - loop_.size());
      if (o_.stop_after > 0) count = std::min(count, o_.stop_after - (loop_.size() - loop_.recorded()));
      const int restart = method->restarts();
      std::vector<DesignVector> proposals = method->propose(std::max(count, 1), rng);
      std::vector<std::vector<double>> designs;
      for (const DesignVector& x : proposals) designs.push_back(embed(x));
      const std::vector<double> told = evaluate(designs, restart);
      std::vector<DesignVector> free_designs;
      for (const auto& d : designs) free_designs.push_back(free_part(d));
      method->observe(free_designs, told);
      set_region(static_cast<int>(designs.size()), method->region_length());
      finish_round();
    }
  }

  void run_nlopt() {
    const std::string& name = o_.settings.nlopt_algorithm;
    const nlopt_algorithm a = nlopt_algorithm_from_string(name.c_str());
    if (static_cast<int>(a) < 0 || name.size() < 3 || name[1] != 'N')
      throw UserError(fmt::format("[optimizer] nlopt_algorithm: '{}' is not a derivative-free NLopt algorithm "
                                  "(e.g. LN_COBYLA, LN_BOBYQA, LN_NELDERMEAD, LN_SBPLX, GN_DIRECT_L, GN_CRS2_LM)",
                                  name));
    nlopt::srand(o_.seed);  // stochastic algorithms draw from NLopt's own generator
    const std::vector<double> d0 = embed(free_part(p_.design.orientation));
    const double s0 = evaluate({d0}, 0)[0];
    finish_round();
    if (stopping()) return;
    const unsigned dims = static_cast<unsigned>(free_.size());
    nlopt::opt opt(static_cast<nlopt::algorithm>(a), dims);
    // The torus cut open half a turn away from the start, so a local method
    // begins in the middle of its box, not against a bound.
    std::vector<double> lower = free_part(d0), upper = lower;
    for (unsigned i = 0; i < dims; ++i) lower[i] -= kPi, upper[i] += kPi;
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_maxeval(o_.evaluations);  // NLopt's own count; stopping() ends the search exactly
    struct Context {
      Search* search;
      nlopt::opt* opt;
      std::vector<double> d0;
      double s0;
      bool first = true;
    } ctx{this, &opt, d0, s0, true};
    opt.set_max_objective(
        [](const std::vector<double>& x, std::vector<double>&, void* data) {
          Context& c = *static_cast<Context*>(data);
          Search& s = *c.search;
          const std::vector<double> d = s.embed(x);
          if (c.first && d == c.d0) {  // NLopt starts where evaluation 0 already is
            c.first = false;
            return c.s0;
          }
          c.first = false;
          if (s.stopping()) {
            c.opt->force_stop();
            return std::isfinite(s.loop_.worst()) ? s.loop_.worst() : -1e30;
          }
          const double told = s.evaluate({d}, 0)[0];
          s.finish_round();
          if (s.stopping()) c.opt->force_stop();
          return told;
        },
        &ctx);
    std::vector<double> x = free_part(d0);
    double fx = 0.0;
    try {
      opt.optimize(x, fx);
    } catch (const nlopt::forced_stop&) {
    } catch (const nlopt::roundoff_limited&) {
    }
    // Converged before the budget (e.g. COBYLA's trust radius): restart from
    // the best design so far with a fresh NLopt run until the budget is spent.
    while (!stopping()) {
      const int before = loop_.size();
      ctx.first = false;
      x = free_part(loop_.history()[static_cast<size_t>(std::max(loop_.best(), 0))].orientation);
      Rng rng(o_.seed, 0xA110 + static_cast<std::uint64_t>(before));
      for (unsigned i = 0; i < dims; ++i) {  // the best design, nudged, unwrapped into the box
        x[i] = wrap_two_pi(x[i] + 0.5 * (rng.uniform() - 0.5));
        while (x[i] < lower[i]) x[i] += 2.0 * kPi;
        while (x[i] > upper[i]) x[i] -= 2.0 * kPi;
      }
      try {
        opt.optimize(x, fx);
      } catch (const nlopt::forced_stop&) {
      } catch (const nlopt::roundoff_limited&) {
      }
      if (loop_.size() == before) break;  // NLopt made no progress at all
    }
  }

  const Project& p_;
  const ObjectiveFactory& make_;
  const DesignSearchOptions& o_;
  std::string method_name_;
  FreeLinks free_;
  DesignLoop loop_;
  std::vector<std::unique_ptr<DesignObjective>> objectives_;
  int round_ = 0;
};

}  // namespace

DesignRunResult run_design_search(const Project& p, const ObjectiveFactory& make, const DesignSearchOptions& o) {
  return Search(p, make, o).run();
}

}  // namespace squama
