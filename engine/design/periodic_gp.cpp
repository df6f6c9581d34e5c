#include "engine/design/periodic_gp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "engine/util/check.h"

namespace squama {

namespace {

constexpr double kLog2Pi = 1.8378770664093453;

std::vector<double> pack(const GpHyper& h) {
  std::vector<double> x{h.log_signal};
  x.insert(x.end(), h.log_length.begin(), h.log_length.end());
  x.push_back(h.log_noise);
  return x;
}

GpHyper unpack(const std::vector<double>& x) {
  GpHyper h;
  h.log_signal = x.front();
  h.log_length.assign(x.begin() + 1, x.end() - 1);
  h.log_noise = x.back();
  return h;
}

// Half-angle sines of all pairwise differences in dimension i.
Eigen::MatrixXd half_sines(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, int i) {
  Eigen::MatrixXd r(A.rows(), B.rows());
  for (Eigen::Index a = 0; a < A.rows(); ++a)
    for (Eigen::Index b = 0; b < B.rows(); ++b) r(a, b) = std::sin(0.5 * (A(a, i) - B(b, i)));
  return r;
}

// Cholesky of M + jitter I, the jitter growing tenfold until it succeeds.
Eigen::LLT<Eigen::MatrixXd> factor_with_jitter(const Eigen::MatrixXd& M, double jitter) {
  Eigen::LLT<Eigen::MatrixXd> llt;
  for (int attempt = 0; attempt < 10; ++attempt, jitter *= 10.0) {
    Eigen::MatrixXd Mj = M;
    Mj.diagonal().array() += jitter;
    llt.compute(Mj);
    if (llt.info() == Eigen::Success) return llt;
  }
  SQUAMA_ASSERT(false, "GP covariance not positive definite");
  return llt;
}

}  // namespace

Eigen::MatrixXd periodic_kernel(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const GpHyper& h) {
  SQUAMA_ASSERT(A.cols() == B.cols() && static_cast<size_t>(A.cols()) == h.log_length.size(), "dimensions");
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(A.rows(), B.rows());
  for (Eigen::Index i = 0; i < A.cols(); ++i) {
    const double inv_l2 = std::exp(-2.0 * h.log_length[i]);
    e.array() -= 2.0 * inv_l2 * half_sines(A, B, static_cast<int>(i)).array().square();
  }
  return std::exp(h.log_signal) * e.array().exp().matrix();
}

double log_marginal_likelihood(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const GpHyper& h,
                               Eigen::VectorXd* gradient) {
  const Eigen::Index n = X.rows();
  const Eigen::MatrixXd Kf = periodic_kernel(X, X, h);
  const double noise = std::exp(h.log_noise);
  Eigen::MatrixXd K = Kf;
  K.diagonal().array() += noise;
  Eigen::LLT<Eigen::MatrixXd> llt(K);
  if (llt.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  const Eigen::VectorXd alpha = llt.solve(y);
  const Eigen::MatrixXd L = llt.matrixL();
  const double log_det = 2.0 * L.diagonal().array().log().sum();
  const double lml = -0.5 * y.dot(alpha) - 0.5 * log_det - 0.5 * static_cast<double>(n) * kLog2Pi;
  if (gradient) {
    // d lml / d theta = 0.5 tr((alpha alpha^T - K^-1) dK/dtheta)
    const Eigen::MatrixXd W = alpha * alpha.transpose() - llt.solve(Eigen::MatrixXd::Identity(n, n));
    const Eigen::Index k = X.cols();
    gradient->resize(k + 2);
    (*gradient)[0] = 0.5 * (W.array() * Kf.array()).sum();
    for (Eigen::Index i = 0; i < k; ++i) {
      const double inv_l2 = std::exp(-2.0 * h.log_length[i]);
      const Eigen::ArrayXXd dK = Kf.array() * (4.0 * inv_l2) * half_sines(X, X, static_cast<int>(i)).array().square();
      (*gradient)[1 + i] = 0.5 * (W.array() * dK).sum();
    }
    (*gradient)[k + 1] = 0.5 * noise * W.trace();
  }
  return lml;
}

PeriodicGp::PeriodicGp(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const GpHyper& hyper)
    : X_(X), hyper_(hyper) {
  SQUAMA_ASSERT(X.rows() >= 1 && X.rows() == y.size(), "one score per design");
  y_mean_ = y.mean();
  const double var = X.rows() > 1 ? (y.array() - y_mean_).square().sum() / static_cast<double>(y.size() - 1) : 0.0;
  y_scale_ = var > 1e-24 ? std::sqrt(var) : 1.0;
  y_ = (y.array() - y_mean_) / y_scale_;
  condition();
}

PeriodicGp::PeriodicGp(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, Rng& rng, const GpBounds& b,
                       int restarts)
    : PeriodicGp(X, y, GpHyper{0.0, std::vector<double>(X.cols(), 0.0), std::log(1e-3)}) {
  const int k = static_cast<int>(X.cols());
  std::vector<double> lo{std::log(b.signal_lo)}, hi{std::log(b.signal_hi)};
  lo.insert(lo.end(), k, std::log(b.length_lo));
  hi.insert(hi.end(), k, std::log(b.length_hi));
  lo.push_back(std::log(b.noise_lo));
  hi.push_back(std::log(b.noise_hi));

  const Eigen::MatrixXd& Xd = X_;
  const Eigen::VectorXd& yd = y_;
  auto objective = [&](const std::vector<double>& x, std::vector<double>& grad) {
    Eigen::VectorXd g;
    const double v = log_marginal_likelihood(Xd, yd, unpack(x), grad.empty() ? nullptr : &g);
    if (!std::isfinite(v)) {
      std::fill(grad.begin(), grad.end(), 0.0);
      return 1e10;
    }
    for (size_t j = 0; j < grad.size(); ++j) grad[j] = -g[static_cast<Eigen::Index>(j)];
    return -v;
  };
  using Objective = decltype(objective);
  auto trampoline = [](const std::vector<double>& x, std::vector<double>& grad, void* data) {
    return (*static_cast<Objective*>(data))(x, grad);
  };

  std::vector<double> best = pack(hyper_);
  std::vector<double> unused;
  double best_value = objective(best, unused);
  for (int r = 0; r <= restarts; ++r) {
    std::vector<double> x = pack(hyper_);
    if (r > 0)  // random starts, uniform in the log box
      for (size_t j = 0; j < x.size(); ++j) x[j] = lo[j] + (hi[j] - lo[j]) * rng.uniform();
    for (size_t j = 0; j < x.size(); ++j) x[j] = std::clamp(x[j], lo[j], hi[j]);
    nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(x.size()));
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_min_objective(trampoline, &objective);
    opt.set_maxeval(200);
    opt.set_ftol_rel(1e-9);
    double value = 0.0;
    try {
      opt.optimize(x, value);
    } catch (const std::exception&) {
      value = objective(x, unused);  // roundoff-limited: keep where it stopped
    }
    if (std::isfinite(value) && value < best_value) best_value = value, best = x;
  }
  hyper_ = unpack(best);
  condition();
}

void PeriodicGp::condition() {
  llt_ = factor_with_jitter(periodic_kernel(X_, X_, hyper_), std::exp(hyper_.log_noise));
  alpha_ = llt_.solve(y_);
}

std::vector<double> PeriodicGp::lengthscales() const {
  std::vector<double> out;
  for (double l : hyper_.log_length) out.push_back(std::exp(l));
  return out;
}

void PeriodicGp::predict(const Eigen::MatrixXd& Xs, Eigen::VectorXd& mean, Eigen::VectorXd* variance) const {
  const Eigen::MatrixXd Ks = periodic_kernel(X_, Xs, hyper_);
  mean = (Ks.transpose() * alpha_).array() * y_scale_ + y_mean_;
  if (variance) {
    const Eigen::MatrixXd V = llt_.matrixL().solve(Ks);
    *variance = ((std::exp(hyper_.log_signal) - V.colwise().squaredNorm().array()).max(0.0) * y_scale_ * y_scale_)
                    .matrix()
                    .transpose();
  }
}

Eigen::MatrixXd PeriodicGp::samples(const Eigen::MatrixXd& Xs, int count, Rng& rng) const {
  const Eigen::MatrixXd Ks = periodic_kernel(X_, Xs, hyper_);
  const Eigen::MatrixXd V = llt_.matrixL().solve(Ks);
  const Eigen::MatrixXd C = periodic_kernel(Xs, Xs, hyper_) - V.transpose() * V;
  const Eigen::Index m = Xs.rows();
  Eigen::MatrixXd Z(m, count);
  for (int j = 0; j < count; ++j)
    for (Eigen::Index i = 0; i < m; ++i) Z(i, j) = rng.normal();
  const Eigen::LLT<Eigen::MatrixXd> llt = factor_with_jitter(C, 1e-8 * std::exp(hyper_.log_signal));
  const Eigen::MatrixXd F = (llt.matrixL() * Z).colwise() + Ks.transpose() * alpha_;
  return (F.array() * y_scale_ + y_mean_).matrix();
}

}  // namespace squama
