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

  void add(const std::vector<DesignVector>& d, const std::vector<double>& s) {
    X.insert(X.end(), d.begin(), d.end());
    y.insert(y.end(), s.begin(), s.end());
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
      const Eigen::MatrixXd C =
          region_candidates(best_design(), region_sides(state_.length, std::vector<double>(dims_, 1.0)), count, rng);
      std::vector<DesignVector> out;
      for (Eigen::Index r = 0; r < C.rows(); ++r) out.push_back(row(C, r));
      return out;
    }
    if (!local_ && !drawn_) init_.draw(2 * dims_, dims_, rng), drawn_ = true;
    if (!local_ && static_cast<int>(data_.X.size()) < 2 * dims_ && !init_.pending.empty()) return init_.take(count);
    PeriodicGp gp(data_.matrix(), data_.scores(), rng);
    // Centre: the observed design with the best posterior mean (scores are noisy).
    Eigen::VectorXd mean;
    gp.predict(data_.matrix(), mean);
    Eigen::Index best = 0;
    mean.maxCoeff(&best);
    const std::vector<double> sides = region_sides(state_.length, gp.lengthscales());
    const Eigen::MatrixXd C = region_candidates(data_.X[static_cast<size_t>(best)], sides, settings_.candidates, rng);
    std::vector<DesignVector> out;
    std::vector<bool> taken(static_cast<size_t>(C.rows()), false);
    const Eigen::MatrixXd F = gp.samples(C, count, rng);
    for (int q = 0; q < count; ++q) {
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
    for (size_t i = 0; i < d.size(); ++i)
      if (best_.empty() || s[i] > best_score_) best_ = d[i], best_score_ = s[i];
    const bool initial = !local_ && static_cast<int>(data_.X.size()) < 2 * dims_;
    data_.add(d, s);
    const double round_best = *std::max_element(s.begin(), s.end());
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
    state_.length = settings_.length_init;
    data_ = Data{};
    drawn_ = false;
    if (local_ && !best_.empty()) {  // keep the best design: the region restarts around it
      data_.add({best_}, {best_score_});
      state_.best = best_score_;
    }
  }

  DesignVector best_design() const {
    if (!data_.X.empty()) {
      const auto it = std::max_element(data_.y.begin(), data_.y.end());
      return data_.X[static_cast<size_t>(it - data_.y.begin())];
    }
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
    for (int q = 0; q < count; ++q) {
      const PeriodicGp gp = q == 0 ? fitted : PeriodicGp(believed.matrix(), believed.scores(), hyper);
      Eigen::VectorXd mean, var;
      gp.predict(C, mean, &var);
      const double best = *std::max_element(believed.y.begin(), believed.y.end());
      Eigen::Index pick = 0;
      double top = -1.0;
      for (Eigen::Index c = 0; c < C.rows(); ++c) {
        const double ei = expected_improvement(mean[c], var[c], best);
        if (ei > top) top = ei, pick = c;
      }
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
  if (name == "bo" || name == "bo_rl") return make_global_bo_method(dims, s.trust_region.candidates);
  if (name == "random" || name == "random_rl") return make_random_method(dims);
  throw UserError(fmt::format("optimizer method '{}' cannot propose designs here (design methods: trust_region, "
                              "bo, random, nlopt)", name));
}

}  // namespace squama
