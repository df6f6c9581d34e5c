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

constexpr const char* kCheckpointFormat = "squama-design-checkpoint-1";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Cached {
  std::vector<double> orientation;
  std::optional<double> score;
  double wall = 0.0;
};

class Search {
 public:
  Search(const Project& p, const ObjectiveFactory& make, const DesignSearchOptions& o)
      : p_(p), make_(make), o_(o), method_name_(canonical(o.method)), free_(p) {
    if (free_.empty()) throw UserError(p.source_file + ": [design] frozen: every link is frozen; nothing to optimize");
    if (o.evaluations < 1) throw UserError("evaluations: must be at least 1");
    checkpoint_file_ = fs::path(o.out_dir) / "checkpoint.json";
    if (o.resume) load_checkpoint();
  }

  DesignSearchResult run() {
    t0_ = std::chrono::steady_clock::now();
    if (method_name_ == "nlopt")
      run_nlopt();
    else
      run_method();
    result_.finished = static_cast<int>(result_.history.size()) >= o_.evaluations;
    return result_;
  }

 private:
  static std::string canonical(const std::string& m) {
    if (m == "bo_rl") return "bo";
    if (m == "random_rl") return "random";
    return m;
  }

  bool stopping() const {
    const int total = static_cast<int>(result_.history.size());
    return total >= o_.evaluations || (o_.stop_after > 0 && total - resumed_ >= o_.stop_after);
  }

  std::vector<double> embed(const DesignVector& x) const { return free_.embed(x); }
  DesignVector free_part(const std::vector<double>& full) const { return free_.free_part(full); }

  // Scores designs (from the checkpoint when replaying), in parallel.
  std::vector<std::optional<double>> evaluate(const std::vector<std::vector<double>>& designs,
                                              std::vector<double>& walls) {
    const size_t first = result_.history.size();
    const size_t n = designs.size();
    std::vector<std::optional<double>> out(n);
    walls.assign(n, 0.0);
    std::vector<size_t> todo;
    for (size_t i = 0; i < n; ++i) {
      const size_t e = first + i;
      if (e < cache_.size()) {
        if (cache_[e].orientation != designs[i])
          throw UserError(fmt::format("{}: evaluation {}: the replayed design differs from the recorded one "
                                      "(the project, method or seed changed since the checkpoint)",
                                      checkpoint_file_.string(), e));
        out[i] = cache_[e].score;
        walls[i] = cache_[e].wall;
      } else {
        todo.push_back(i);
      }
    }
    const size_t w = std::min<size_t>(static_cast<size_t>(std::max(1, o_.workers)), todo.size());
    while (objectives_.size() < w) objectives_.push_back(make_());
    const auto t = std::chrono::steady_clock::now();
    auto work = [&](size_t worker) {
      for (size_t k = worker; k < todo.size(); k += w) out[todo[k]] = objectives_[worker]->score(designs[todo[k]]);
    };
    if (w <= 1) {
      if (!todo.empty()) work(0);
    } else {
      std::vector<std::thread> threads;
      for (size_t k = 0; k < w; ++k) threads.emplace_back(work, k);
      for (std::thread& th : threads) th.join();
    }
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    for (size_t i : todo) walls[i] = spent / static_cast<double>(todo.size());
    return out;
  }

  // Records a round and writes the outputs; returns the scores the method is told.
  std::vector<double> record(const std::vector<std::vector<double>>& designs,
                             const std::vector<std::optional<double>>& scores, const std::vector<double>& walls,
                             double region_length, int restart) {
    std::vector<double> told;
    for (size_t i = 0; i < designs.size(); ++i) {
      DesignRecord r;
      r.evaluation = static_cast<int>(result_.history.size());
      r.round = round_;
      r.restart = restart;
      r.orientation = designs[i];
      r.diverged = !scores[i].has_value();
      r.score = scores[i].value_or(kNaN);
      if (!r.diverged) {
        worst_ = std::min(worst_, r.score);
        if (best_ < 0 || r.score > result_.history[static_cast<size_t>(best_)].score) best_ = r.evaluation;
      }
      r.best_score = best_ < 0 ? kNaN : best_ == r.evaluation ? r.score : result_.history[static_cast<size_t>(best_)].score;
      r.region_length = region_length;
      r.control_steps = o_.control_steps_per_evaluation * (r.evaluation + 1);
      wall_ += walls[i];
      r.wall_seconds = wall_;
      result_.history.push_back(r);
      result_.best = std::max(best_, 0);
      told.push_back(r.diverged ? (std::isfinite(worst_) ? worst_ : -1.0) : r.score);
    }
    ++round_;
    return told;
  }

  void finish_round() const {
    write_outputs();
    progress();
  }

  void run_method() {
    OptimizerSettings settings = o_.settings;
    settings.trust_region = with_defaults(settings.trust_region, search_region_defaults());
    std::unique_ptr<DesignMethod> method = make_design_method(method_name_, free_.size(), settings);
    Rng rng(o_.seed, 0x5EED);
    std::vector<double> walls;
    {  // evaluation 0: the project's own design
      const std::vector<std::vector<double>> d0{embed(free_part(p_.design.orientation))};
      const auto s0 = evaluate(d0, walls);
      const std::vector<double> told = record(d0, s0, walls, method->region_length(), 0);
      method->observe({free_part(d0[0])}, told);
      finish_round();
    }
    while (!stopping()) {
      int count = std::min(o_.batch, o_.evaluations - static_cast<int>(result_.history.size()));
      if (o_.stop_after > 0) count = std::min(count, o_.stop_after - (static_cast<int>(result_.history.size()) - resumed_));
      const int restart = method->restarts();
      std::vector<DesignVector> proposals = method->propose(std::max(count, 1), rng);
      std::vector<std::vector<double>> designs;
      for (const DesignVector& x : proposals) designs.push_back(embed(x));
      const auto scores = evaluate(designs, walls);
      std::vector<DesignVector> free_designs;
      for (const auto& d : designs) free_designs.push_back(free_part(d));
      const std::vector<double> told = record(designs, scores, walls, kNaN, restart);
      method->observe(free_designs, told);
      for (size_t i = result_.history.size() - designs.size(); i < result_.history.size(); ++i)
        result_.history[i].region_length = method->region_length();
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
    std::vector<double> walls;
    const std::vector<double> d0 = embed(free_part(p_.design.orientation));
    const double s0 = record({d0}, evaluate({d0}, walls), walls, kNaN, 0)[0];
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
      std::vector<double> walls;
    } ctx{this, &opt, d0, s0, true, {}};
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
            return std::isfinite(s.worst_) ? s.worst_ : -1e30;
          }
          const double told = s.record({d}, s.evaluate({d}, c.walls), c.walls, kNaN, 0)[0];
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
      const size_t before = result_.history.size();
      ctx.first = false;
      x = free_part(result_.history[static_cast<size_t>(result_.best)].orientation);
      Rng rng(o_.seed, 0xA110 + before);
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
      if (result_.history.size() == before) break;  // NLopt made no progress at all
    }
  }

  void load_checkpoint() {
    if (!fs::exists(checkpoint_file_))
      throw UserError(checkpoint_file_.string() + ": no checkpoint to resume (run without --resume first)");
    const nlohmann::json j = parse_json_text(checkpoint_file_.string(), read_file(checkpoint_file_));
    auto expect = [&](const char* key, const nlohmann::json& want) {
      if (!j.contains(key) || j[key] != want)
        throw UserError(fmt::format("{}: {}: the checkpoint has {}, this run {} (resume with the same options)",
                                    checkpoint_file_.string(), key, j.contains(key) ? j[key].dump() : "nothing",
                                    want.dump()));
    };
    expect("format", kCheckpointFormat);
    expect("method", method_name_);
    expect("seed", o_.seed);
    expect("batch", o_.batch);
    if (method_name_ == "nlopt") expect("nlopt_algorithm", o_.settings.nlopt_algorithm);
    const std::string file = checkpoint_file_.string();
    if (!j.contains("records") || !j["records"].is_array())
      throw UserError(file + ": records: expected an array of evaluations (what squama design writes)");
    for (size_t k = 0; k < j["records"].size(); ++k) {
      const nlohmann::json& r = j["records"][k];
      const std::string at = fmt::format("{}: records[{}]", file, k);
      Cached c;
      if (!r.is_object() || !r.contains("orientation_rad") || !r["orientation_rad"].is_array() ||
          r["orientation_rad"].size() != p_.links.size())
        throw UserError(fmt::format("{}.orientation_rad: expected {} numbers (one per link)", at, p_.links.size()));
      for (const nlohmann::json& v : r["orientation_rad"]) {
        if (!v.is_number() || !std::isfinite(v.get<double>()))
          throw UserError(fmt::format("{}.orientation_rad: expected finite numbers, found {}", at, v.dump()));
        c.orientation.push_back(v.get<double>());
      }
      if (!r.contains("score") || !(r["score"].is_null() || r["score"].is_number()))
        throw UserError(fmt::format("{}.score: expected a number or null (diverged), found {}", at,
                                    r.contains("score") ? r["score"].dump() : "nothing"));
      if (!r["score"].is_null()) c.score = r["score"].get<double>();
      if (c.score && !std::isfinite(*c.score)) throw UserError(at + ".score: expected a finite number");
      const nlohmann::json wall = r.value("wall_seconds", nlohmann::json(0.0));
      if (!wall.is_number()) throw UserError(at + ".wall_seconds: expected a number");
      c.wall = wall.get<double>();
      cache_.push_back(std::move(c));
    }
    resumed_ = static_cast<int>(cache_.size());
  }

  void write_outputs() const {
    const fs::path dir = o_.out_dir;
    write_file_atomic(dir / "design_history.csv", design_history_csv(p_, result_.history));
    const DesignRecord& b = result_.history[static_cast<size_t>(result_.best)];
    nlohmann::json best;
    best["orientation_deg"] = to_degrees(b.orientation);
    best["orientation_rad"] = b.orientation;  // exact: `simulate --design` reproduces the score bit for bit
    best["score"] = b.diverged ? nlohmann::json(nullptr) : nlohmann::json(b.score);
    best["objective"] = o_.score_name;
    best["evaluation"] = b.evaluation;
    best["method"] = method_name_;
    best["seed"] = o_.seed;
    write_file_atomic(dir / "best_design.json", best.dump(2) + "\n");
    nlohmann::json ck = {{"format", kCheckpointFormat},
                         {"method", method_name_},
                         {"seed", o_.seed},
                         {"batch", o_.batch},
                         {"nlopt_algorithm", o_.settings.nlopt_algorithm},
                         {"records", nlohmann::json::array()}};
    for (const DesignRecord& r : result_.history)
      ck["records"].push_back({{"orientation_rad", r.orientation},
                               {"score", r.diverged ? nlohmann::json(nullptr) : nlohmann::json(r.score)},
                               {"wall_seconds", r.wall_seconds - (r.evaluation > 0 ? result_.history[r.evaluation - 1].wall_seconds : 0.0)}});
    write_file_atomic(checkpoint_file_, ck.dump() + "\n");
  }

  void progress() const {
    if (!o_.progress) return;
    const DesignRecord& last = result_.history.back();
    const DesignRecord& b = result_.history[static_cast<size_t>(result_.best)];
    const int n = static_cast<int>(result_.history.size());
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const int done_here = n - resumed_;
    const double eta = done_here > 0 ? elapsed / done_here * (o_.evaluations - n) : 0.0;
    std::string line = fmt::format("round {}  eval {}/{}  score {}  best {:.4g} at ({}) deg", last.round, n,
                                   o_.evaluations, last.diverged ? "diverged" : fmt::format("{:.4g}", last.score),
                                   b.score, degrees_text(b.orientation));
    if (std::isfinite(last.region_length)) line += fmt::format("  tr {:.3g} deg", rad_to_deg(last.region_length));
    line += fmt::format("  wall {:.0f} s  ETA {:.0f} s", elapsed, eta);
    o_.progress(line);
  }

  const Project& p_;
  const ObjectiveFactory& make_;
  const DesignSearchOptions& o_;
  std::string method_name_;
  FreeLinks free_;
  fs::path checkpoint_file_;
  std::vector<Cached> cache_;
  int resumed_ = 0;
  std::vector<std::unique_ptr<DesignObjective>> objectives_;
  DesignSearchResult result_;
  int round_ = 0;
  double wall_ = 0.0;
  double worst_ = std::numeric_limits<double>::infinity();
  int best_ = -1;  // best finite evaluation
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace

DesignSearchResult run_design_search(const Project& p, const ObjectiveFactory& make, const DesignSearchOptions& o) {
  return Search(p, make, o).run();
}

std::string design_history_csv(const Project& p, const std::vector<DesignRecord>& history) {
  std::string out = "iteration,evaluation,restart" + link_degree_header(p) +
                    ",score,best_score,tr_side_deg,diverged,control_steps,wall_seconds\n";
  for (const DesignRecord& r : history)
    out += fmt::format("{},{},{}{},{},{},{},{},{},{:.3f}\n", r.round, r.evaluation, r.restart, degree_cells(r.orientation),
                       csv_number(r.score), csv_number(r.best_score), csv_number(rad_to_deg(r.region_length)), r.diverged ? 1 : 0,
                       r.control_steps, r.wall_seconds);
  return out;
}

}  // namespace squama
