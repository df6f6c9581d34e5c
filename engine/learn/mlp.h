// A multi-layer perceptron over a flat parameter vector: tanh hidden layers,
// a linear output layer. The parameters live outside (one flat vector per
// actor-critic, so Adam and gradient clipping see a single vector); an
// MlpLayout says where each layer's weights and biases sit.
//
// Hot path: mlp_forward / mlp_backward work on batches (one column per sample)
// inside an MlpCache whose matrices keep their size between calls, so a
// steady loop of same-sized batches allocates nothing.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "engine/util/rng.h"

namespace squama {

struct MlpLayout {
  std::vector<int> sizes;  // input, hidden..., output
  std::vector<int> w_off;  // per layer: offset of W (out x in, column-major)
  std::vector<int> b_off;  // per layer: offset of b (out)
  int offset = 0;          // first parameter in the flat vector
  int count = 0;           // number of parameters

  int layers() const { return static_cast<int>(sizes.size()) - 1; }
  int inputs() const { return sizes.front(); }
  int outputs() const { return sizes.back(); }
};

// Parameters start at `offset` in the flat vector.
MlpLayout make_mlp_layout(const std::vector<int>& sizes, int offset);

using ConstWeights = Eigen::Map<const Eigen::MatrixXd>;
using ConstBias = Eigen::Map<const Eigen::VectorXd>;
inline ConstWeights mlp_weights(const MlpLayout& m, const double* p, int l) {
  return ConstWeights(p + m.w_off[l], m.sizes[l + 1], m.sizes[l]);
}
inline ConstBias mlp_bias(const MlpLayout& m, const double* p, int l) {
  return ConstBias(p + m.b_off[l], m.sizes[l + 1]);
}

// Orthogonal weights (hidden layers gain `hidden_gain`, output `output_gain`),
// zero biases: CleanRL's layer_init.
void mlp_init_orthogonal(const MlpLayout& m, double* p, Rng& rng, double hidden_gain,
                         double output_gain);

struct MlpCache {
  std::vector<Eigen::MatrixXd> act;    // act[0] input, act[l] layer outputs (tanh applied)
  std::vector<Eigen::MatrixXd> delta;  // backward: dLoss/d(pre-activation) per layer
  const Eigen::MatrixXd& output() const { return act.back(); }
};

// Forward pass on a batch x (inputs x B). Output in cache.output() (outputs x B).
void mlp_forward(const MlpLayout& m, const double* p, const Eigen::Ref<const Eigen::MatrixXd>& x,
                 MlpCache& cache);
// Adds dLoss/dparams to grad (same flat indexing as p), given dLoss/doutput
// (outputs x B) for the batch of the last mlp_forward on `cache`.
void mlp_backward(const MlpLayout& m, const double* p,
                  const Eigen::Ref<const Eigen::MatrixXd>& d_out, MlpCache& cache, double* grad);

}  // namespace squama
