// The surrogate of the trust-region search: a periodic ARD Gaussian process
// whose likelihood gradient is exact, which treats d and d + 2 pi as one
// design, interpolates what it has seen, learns which dimension varies
// fastest, and whose Thompson samples follow its posterior.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/design/periodic_gp.h"
#include "engine/design/trust_region.h"
#include "engine/util/angles.h"

using namespace squama;

namespace {

Eigen::MatrixXd random_designs(int n, int k, Rng& rng) { return latin_hypercube(n, k, rng); }

Eigen::VectorXd f_of(const Eigen::MatrixXd& X, double (*f)(const Eigen::RowVectorXd&)) {
  Eigen::VectorXd y(X.rows());
  for (Eigen::Index r = 0; r < X.rows(); ++r) y[r] = f(X.row(r));
  return y;
}

double slow_fast(const Eigen::RowVectorXd& x) { return std::cos(x[0]) + 0.8 * std::cos(3.0 * x[1]); }

}  // namespace

TEST_CASE("periodic gp: the log marginal likelihood gradient matches finite differences") {
  Rng rng(3);
  const Eigen::MatrixXd X = random_designs(12, 3, rng);
  Eigen::VectorXd y(12);
  for (int i = 0; i < 12; ++i) y[i] = std::sin(X(i, 0)) - 0.5 * std::cos(X(i, 2)) + 0.1 * rng.normal();
  GpHyper h{0.3, {-0.2, 0.5, 0.1}, std::log(0.02)};
  Eigen::VectorXd g;
  log_marginal_likelihood(X, y, h, &g);
  REQUIRE(g.size() == 5);
  auto at = [&](int j, double delta) {
    GpHyper q = h;
    if (j == 0) q.log_signal += delta;
    else if (j == 4) q.log_noise += delta;
    else q.log_length[j - 1] += delta;
    return log_marginal_likelihood(X, y, q);
  };
  for (int j = 0; j < 5; ++j) {
    const double fd = (at(j, 1e-6) - at(j, -1e-6)) / 2e-6;
    INFO("parameter " << j);
    CHECK(g[j] == Approx(fd).epsilon(1e-5).margin(1e-7));
  }
}

TEST_CASE("periodic gp: designs a full turn apart are the same point") {
  GpHyper h{std::log(2.0), {0.0, 0.0}, std::log(1e-4)};
  Eigen::MatrixXd a(1, 2), b(1, 2);
  a << 0.3, 5.9;
  b << 0.3 + 2 * kPi, 5.9 - 4 * kPi;
  CHECK(periodic_kernel(a, b, h)(0, 0) == Approx(2.0).epsilon(1e-12));
  b << 0.3 + kPi, 5.9;  // half a turn away: the least correlated
  CHECK(periodic_kernel(a, b, h)(0, 0) == Approx(2.0 * std::exp(-2.0)).epsilon(1e-12));
}

TEST_CASE("periodic gp: the posterior interpolates its data and is uncertain between") {
  Rng rng(5);
  const Eigen::MatrixXd X = random_designs(20, 2, rng);
  const Eigen::VectorXd y = f_of(X, slow_fast);
  const PeriodicGp gp(X, y, rng);
  Eigen::VectorXd mean, var;
  gp.predict(X, mean, &var);
  CHECK((mean - y).cwiseAbs().maxCoeff() < 0.02);
  const double seen = var.maxCoeff();
  CHECK(seen < 1e-3);
  // Held-out designs: predictions close, with real uncertainty.
  const Eigen::MatrixXd T = random_designs(50, 2, rng);
  const Eigen::VectorXd truth = f_of(T, slow_fast);
  gp.predict(T, mean, &var);
  CHECK((mean - truth).cwiseAbs().mean() < 0.1);
  CHECK(var.mean() > 10 * seen);
}

TEST_CASE("periodic gp: fitting gives the fast-varying dimension the shorter lengthscale") {
  Rng rng(9);
  const Eigen::MatrixXd X = random_designs(40, 2, rng);
  const PeriodicGp gp(X, f_of(X, slow_fast), rng);
  const std::vector<double> l = gp.lengthscales();
  CHECK(l[1] < 0.6 * l[0]);
}

TEST_CASE("periodic gp: Thompson samples have the posterior mean and variance") {
  Rng rng(11);
  const Eigen::MatrixXd X = random_designs(6, 2, rng);
  const PeriodicGp gp(X, f_of(X, slow_fast), GpHyper{0.0, {0.0, -0.5}, std::log(1e-3)});
  Eigen::MatrixXd T(3, 2);
  T << 0.1, 0.2, 2.0, 4.0, 5.0, 1.0;
  Eigen::VectorXd mean, var;
  gp.predict(T, mean, &var);
  const int n = 4000;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(3), sum2 = Eigen::VectorXd::Zero(3);
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd s = gp.sample(T, rng);
    sum += s;
    sum2 += s.cwiseProduct(s);
  }
  for (int j = 0; j < 3; ++j) {
    const double m = sum[j] / n, v = sum2[j] / n - m * m;
    INFO("point " << j);
    CHECK(std::abs(m - mean[j]) < 5.0 * std::sqrt(var[j] / n) + 1e-9);
    CHECK(v == Approx(var[j]).epsilon(0.1));
  }
}

TEST_CASE("periodic gp: Thompson samples are joint draws: nearby points move together") {
  // A sampler that drew every point independently would have the right
  // marginals (the test above) but var(f(a) - f(b)) = var(a) + var(b); a
  // joint posterior sample keeps two points 1e-3 rad apart within a fraction of that.
  Rng rng(12);
  const Eigen::MatrixXd X = random_designs(6, 2, rng);
  const PeriodicGp gp(X, f_of(X, slow_fast), GpHyper{0.0, {0.0, -0.5}, std::log(1e-3)});
  Eigen::MatrixXd T(3, 2);
  T << 2.0, 4.0, 2.001, 4.0, 2.0 + kPi, 4.0 + kPi;  // a near twin, and a point far away
  const Eigen::MatrixXd S = gp.samples(T, 4000, rng);
  auto var = [](const Eigen::VectorXd& v) { return (v.array() - v.mean()).square().mean(); };
  const double spread = var(S.row(0).transpose());
  REQUIRE(spread > 1e-4);  // the point is uncertain: the check below is not trivial
  CHECK(var((S.row(0) - S.row(1)).transpose()) < 0.01 * spread);
  CHECK(var((S.row(0) - S.row(2)).transpose()) > 0.2 * spread);  // far points are not one value
}
