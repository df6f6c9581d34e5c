#include "engine/learn/mlp.h"

#include <algorithm>

#include "engine/util/check.h"

namespace squama {

MlpLayout make_mlp_layout(const std::vector<int>& sizes, int offset) {
  SQUAMA_ASSERT(sizes.size() >= 2, "an MLP needs an input and an output size");
  MlpLayout m;
  m.sizes = sizes;
  m.offset = offset;
  int at = offset;
  for (size_t l = 0; l + 1 < sizes.size(); ++l) {
    m.w_off.push_back(at);
    at += sizes[l + 1] * sizes[l];
    m.b_off.push_back(at);
    at += sizes[l + 1];
  }
  m.count = at - offset;
  return m;
}

void mlp_init_orthogonal(const MlpLayout& m, double* p, Rng& rng, double hidden_gain,
                         double output_gain) {
  for (int l = 0; l < m.layers(); ++l) {
    const int rows = m.sizes[l + 1], cols = m.sizes[l];
    const int big = std::max(rows, cols), small = std::min(rows, cols);
    Eigen::MatrixXd g(big, small);
    for (int j = 0; j < small; ++j)
      for (int i = 0; i < big; ++i) g(i, j) = rng.normal();
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(g);
    Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(big, small);
    Eigen::MatrixXd r = qr.matrixQR().topRows(small).triangularView<Eigen::Upper>();
    for (int j = 0; j < small; ++j)  // sign fix: a uniform (Haar) distribution
      if (r(j, j) < 0) q.col(j) = -q.col(j);
    const double gain = l + 1 == m.layers() ? output_gain : hidden_gain;
    Eigen::Map<Eigen::MatrixXd> w(p + m.w_off[l], rows, cols);
    if (rows >= cols)
      w = gain * q;
    else
      w = gain * q.transpose();
    Eigen::Map<Eigen::VectorXd>(p + m.b_off[l], rows).setZero();
  }
}

void mlp_forward(const MlpLayout& m, const double* p, const Eigen::Ref<const Eigen::MatrixXd>& x,
                 MlpCache& c) {
  SQUAMA_ASSERT(x.rows() == m.inputs(), "MLP input size");
  const int n = m.layers();
  c.act.resize(n + 1);
  c.act[0] = x;
  for (int l = 0; l < n; ++l) {
    Eigen::MatrixXd& out = c.act[l + 1];
    out.resize(m.sizes[l + 1], x.cols());
    out.noalias() = mlp_weights(m, p, l) * c.act[l];
    out.colwise() += mlp_bias(m, p, l);
    if (l + 1 < n) out = out.array().tanh();
  }
}

void mlp_backward(const MlpLayout& m, const double* p,
                  const Eigen::Ref<const Eigen::MatrixXd>& d_out, MlpCache& c, double* grad) {
  const int n = m.layers();
  SQUAMA_ASSERT(static_cast<int>(c.act.size()) == n + 1, "mlp_backward needs a forward pass first");
  c.delta.resize(n + 1);
  c.delta[n] = d_out;
  for (int l = n - 1; l >= 0; --l) {
    Eigen::Map<Eigen::MatrixXd> gw(grad + m.w_off[l], m.sizes[l + 1], m.sizes[l]);
    Eigen::Map<Eigen::VectorXd> gb(grad + m.b_off[l], m.sizes[l + 1]);
    gw.noalias() += c.delta[l + 1] * c.act[l].transpose();
    gb.noalias() += c.delta[l + 1].rowwise().sum();
    if (l == 0) break;
    Eigen::MatrixXd& d = c.delta[l];
    d.resize(m.sizes[l], d_out.cols());
    d.noalias() = mlp_weights(m, p, l).transpose() * c.delta[l + 1];
    d.array() *= 1.0 - c.act[l].array().square();
  }
}

}  // namespace squama
