#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/design/design_method.h"
#include "engine/design/periodic_gp.h"
#include "engine/design/trust_region.h"
#include "engine/util/angles.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

struct Data {
  std::vector<DesignVector> X;
  std::vector<double> y;

  // A design told again replaces its earlier score: co-design refreshes the
  // incumbent's score with the current controller.
  void add(const std::vector<DesignVector>& d, const std::vector<double>& s) {
    for (size_t i = 0; i < d.size(); ++i) {
      const auto it = std::find(X.begin(), X.end(), d[i]);
      if (it != X.end()) {
        y[static_cast<size_t>(it - X.begin())] = s[i];
      } else {
        X.push_back(d[i]);
        y.push_back(s[i]);
      }
    }
  }
  bool contains(const DesignVector& d) const { return std::find(X.begin(), X.end(), d) != X.end(); }
  // Index of the best score (-1 when empty).
  Eigen::Index best() const {
    if (y.empty()) return -1;
    return static_cast<Eigen::Index>(std::max_element(y.begin(), y.end()) - y.begin());
  }
  Eigen::MatrixXd matrix() const {
    Eigen::MatrixXd M(static_cast<Eigen::Index>(X.size()), X.empty() ? 0 : static_cast<Eigen::Index>(X[0].size()));
    for (size_t r = 0; r < X.size(); ++r)
      for (size_t c = 0; c < X[r].size(); ++c) M(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = X[r][c];
    return M;
  }
  Eigen::VectorXd scores() const { return Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size())); }
};

DesignVector row(const Eigen::MatrixXd& M, Eigen::Index r) {
  DesignVector d(static_cast<size_t>(M.cols()));
  for (Eigen::Index c = 0; c < M.cols(); ++c) d[static_cast<size_t>(c)] = M(r, c);
  return d;
}

// The initial designs of a (re)start, drawn once and handed out in order.
struct InitialDesign {
  std::vector<DesignVector> pending;
  void draw(int count, int dims, Rng& rng) {
    const Eigen::MatrixXd X = latin_hypercube(count, dims, rng);
    pending.clear();
    for (Eigen::Index r = 0; r < X.rows(); ++r) pending.push_back(row(X, r));
  }
  std::vector<DesignVector> take(int count) {
    const int n = std::min<int>(count, static_cast<int>(pending.size()));
    std::vector<DesignVector> out(pending.begin(), pending.begin() + n);
    pending.erase(pending.begin(), pending.begin() + n);
    return out;
  }
};

class TrustRegionMethod final : public DesignMethod {
 public:
  TrustRegionMethod(int dims, const TrustRegionSettings& s, bool local) : dims_(dims), settings_(s), local_(local) {
    restart();
  }

  std::vector<DesignVector> propose(int count, Rng& rng) override {
    if (local_ && data_.X.size() < 2) {  // too little for a GP: uniform in the region around the best
      const Eigen::MatrixXd C = region_candidates(
          best_design(), region_sides(state_.length, std::vector<double>(dims_, 1.0), settings_.side_max), count, rng);
      std::vector<DesignVector> out;
      for (Eigen::Index r = 0; r < C.rows(); ++r) out.push_back(row(C, r));
      return out;
    }
    if (!local_ && !drawn_) init_.draw(2 * dims_, dims_, rng), drawn_ = true;
    if (!local_ && static_cast<int>(data_.X.size()) < 2 * dims_ && !init_.pending.empty()) return init_.take(count);
    PeriodicGp gp(data_.matrix(), data_.scores(), rng);
    // Centre: the best design observed (paper Sec. 5; in co-design its score
    // is refreshed by the current controller every round).
    const std::vector<double> sides = region_sides(state_.length, gp.lengthscales(), settings_.side_max);
    const Eigen::MatrixXd C = region_candidates(best_design(), sides, settings_.candidates, rng);
    std::vector<DesignVector> out;
    std::vector<bool> taken(static_cast<size_t>(C.rows()), false);
    const Eigen::MatrixXd F = gp.samples(C, count, rng);
    for (int q = 0; q < count && q < C.rows(); ++q) {
      const Eigen::VectorXd f = F.col(q);
      Eigen::Index pick = -1;
      for (Eigen::Index c = 0; c < C.rows(); ++c)
        if (!taken[static_cast<size_t>(c)] && (pick < 0 || f[c] > f[pick])) pick = c;
      taken[static_cast<size_t>(pick)] = true;
      out.push_back(row(C, pick));
    }
    return out;
  }

  void observe(const std::vector<DesignVector>& d, const std::vector<double>& s) override {
    const bool initial = !local_ && static_cast<int>(data_.X.size()) < 2 * dims_;
    // Designs told again (refreshed scores) first: they set the incumbent the
    // new designs are compared with, by the same controller.
    std::vector<DesignVector> fresh;
    std::vector<double> fresh_scores;
    for (size_t i = 0; i < d.size(); ++i) {
      if (data_.contains(d[i])) {
        data_.add({d[i]}, {s[i]});
      } else {
        fresh.push_back(d[i]);
        fresh_scores.push_back(s[i]);
      }
    }
    if (const Eigen::Index b = data_.best(); b >= 0) state_.best = data_.y[static_cast<size_t>(b)];
    data_.add(fresh, fresh_scores);
    if (const Eigen::Index b = data_.best(); b >= 0)
      best_ = data_.X[static_cast<size_t>(b)], best_score_ = data_.y[static_cast<size_t>(b)];
    if (fresh.empty()) return;
    const double round_best = *std::max_element(fresh_scores.begin(), fresh_scores.end());
    if (initial) {
      state_.best = std::max(state_.best, round_best);
      return;
    }
    if (update_trust_region(state_, settings_, dims_, round_best)) {
      ++restarts_;
      restart();
    }
  }

  double region_length() const override { return state_.length; }
  int restarts() const override { return restarts_; }

 private:
  void restart() {
    state_ = TrustRegionState{};
    state_.length = settings_.side_init;
    data_ = Data{};
    drawn_ = false;
    if (local_ && !best_.empty()) {  // keep the best design: the region restarts around it
      data_.add({best_}, {best_score_});
      state_.best = best_score_;
    }
  }

  DesignVector best_design() const {
    if (const Eigen::Index b = data_.best(); b >= 0) return data_.X[static_cast<size_t>(b)];
    return best_.empty() ? DesignVector(static_cast<size_t>(dims_), 0.0) : best_;
  }

  int dims_;
  TrustRegionSettings settings_;
  bool local_ = false;
  DesignVector best_;  // best design seen (all restarts)
  double best_score_ = 0.0;
  TrustRegionState state_;
  Data data_;  // since the last restart
  InitialDesign init_;
  bool drawn_ = false;
  int restarts_ = 0;
};

double expected_improvement(double mean, double var, double best) {
  const double sd = std::sqrt(std::max(var, 1e-18));
  const double z = (mean - best) / sd;
  const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * kPi);
  const double cdf = 0.5 * std::erfc(-z / std::sqrt(2.0));
  return (mean - best) * cdf + sd * pdf;
}

class GlobalBoMethod final : public DesignMethod {
 public:
  GlobalBoMethod(int dims, int candidates) : dims_(dims), candidates_(candidates) {}

  std::vector<DesignVector> propose(int count, Rng& rng) override {
    if (!drawn_) init_.draw(2 * dims_, dims_, rng), drawn_ = true;
    if (static_cast<int>(data_.X.size()) < 2 * dims_ && !init_.pending.empty()) return init_.take(count);
    Data believed = data_;
    const PeriodicGp fitted(data_.matrix(), data_.scores(), rng);
    const GpHyper hyper = fitted.hyper();
    Eigen::MatrixXd C = latin_hypercube(candidates_, dims_, rng);
    std::vector<DesignVector> out;
    // A candidate once picked is out of the batch: with a noisy GP the
    // believer's fake observation can leave its EI the highest still.
    std::vector<bool> taken(static_cast<size_t>(C.rows()), false);
    for (int q = 0; q < count && q < C.rows(); ++q) {
      const PeriodicGp gp = q == 0 ? fitted : PeriodicGp(believed.matrix(), believed.scores(), hyper);
      Eigen::VectorXd mean, var;
      gp.predict(C, mean, &var);
      const double best = *std::max_element(believed.y.begin(), believed.y.end());
      Eigen::Index pick = -1;
      double top = -1.0;
      for (Eigen::Index c = 0; c < C.rows(); ++c) {
        if (taken[static_cast<size_t>(c)]) continue;
        const double ei = expected_improvement(mean[c], var[c], best);
        if (pick < 0 || ei > top) top = ei, pick = c;
      }
      taken[static_cast<size_t>(pick)] = true;
      out.push_back(row(C, pick));
      believed.add({out.back()}, {mean[pick]});  // kriging believer
    }
    return out;
  }

  void observe(const std::vector<DesignVector>& d, const std::vector<double>& s) override { data_.add(d, s); }

 private:
  int dims_, candidates_;
  Data data_;
  InitialDesign init_;
  bool drawn_ = false;
};

class RandomMethod final : public DesignMethod {
 public:
  explicit RandomMethod(int dims) : dims_(dims) {}
  std::vector<DesignVector> propose(int count, Rng& rng) override {
    std::vector<DesignVector> out(static_cast<size_t>(count), DesignVector(static_cast<size_t>(dims_)));
    for (DesignVector& d : out)
      for (double& v : d) v = 2.0 * kPi * rng.uniform();
    return out;
  }
  void observe(const std::vector<DesignVector>&, const std::vector<double>&) override {}

 private:
  int dims_;
};

}  // namespace

std::unique_ptr<DesignMethod> make_trust_region_method(int dims, const TrustRegionSettings& s, bool local) {
  return std::make_unique<TrustRegionMethod>(dims, s, local);
}
std::unique_ptr<DesignMethod> make_global_bo_method(int dims, int candidates) {
  return std::make_unique<GlobalBoMethod>(dims, candidates);
}
std::unique_ptr<DesignMethod> make_random_method(int dims) { return std::make_unique<RandomMethod>(dims); }

std::unique_ptr<DesignMethod> make_design_method(const std::string& name, int dims, const OptimizerSettings& s,
                                                 bool local) {
  if (name == "trust_region") return make_trust_region_method(dims, s.trust_region, local);
  if (name == "bo" || name == "bo_rl" || name == "bo_shared") return make_global_bo_method(dims, s.trust_region.candidates);
  if (name == "random" || name == "random_rl" || name == "random_shared") return make_random_method(dims);
  throw UserError(fmt::format("optimizer method '{}' cannot propose designs here (design methods: trust_region, "
                              "bo, random, nlopt)", name));
}

}  // namespace squama
