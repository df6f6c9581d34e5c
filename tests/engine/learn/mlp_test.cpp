#include <catch2/catch.hpp>

#include "engine/learn/mlp.h"

using namespace squama;

TEST_CASE("mlp: backward matches finite differences of a scalar loss") {
  MlpLayout m = make_mlp_layout({3, 5, 4, 2}, 2);  // offset 2: layouts honour their offset
  Eigen::VectorXd p(2 + m.count);
  Rng rng(7);
  for (int i = 0; i < p.size(); ++i) p[i] = 0.7 * rng.normal();
  Eigen::MatrixXd x(3, 4), w(2, 4);
  for (int i = 0; i < x.size(); ++i) x.data()[i] = rng.normal();
  for (int i = 0; i < w.size(); ++i) w.data()[i] = rng.normal();
  MlpCache c;
  auto loss = [&](const Eigen::VectorXd& q) {  // L = sum(w .* out)
    mlp_forward(m, q.data(), x, c);
    return (c.output().array() * w.array()).sum();
  };
  loss(p);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(p.size());
  mlp_backward(m, p.data(), w, c, g.data());
  CHECK(g[0] == 0.0);
  CHECK(g[1] == 0.0);
  double worst = 0;
  for (int i = 2; i < p.size(); ++i) {
    Eigen::VectorXd a = p, b = p;
    a[i] += 1e-6;
    b[i] -= 1e-6;
    worst = std::max(worst, std::abs((loss(a) - loss(b)) / 2e-6 - g[i]));
  }
  CHECK(worst < 1e-7);
}

TEST_CASE("mlp: orthogonal init gives orthonormal rows or columns times the gain") {
  MlpLayout m = make_mlp_layout({6, 8, 3}, 0);
  Eigen::VectorXd p = Eigen::VectorXd::Ones(m.count);
  Rng rng(3);
  mlp_init_orthogonal(m, p.data(), rng, 2.0, 0.5);
  Eigen::MatrixXd w0 = mlp_weights(m, p.data(), 0);  // 8 x 6: orthonormal columns
  Eigen::MatrixXd w1 = mlp_weights(m, p.data(), 1);  // 3 x 8: orthonormal rows
  CHECK((w0.transpose() * w0 - 4.0 * Eigen::MatrixXd::Identity(6, 6)).norm() < 1e-12);
  CHECK((w1 * w1.transpose() - 0.25 * Eigen::MatrixXd::Identity(3, 3)).norm() < 1e-12);
  CHECK(mlp_bias(m, p.data(), 0).norm() == 0.0);
  CHECK(mlp_bias(m, p.data(), 1).norm() == 0.0);
}
