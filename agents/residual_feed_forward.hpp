// A transformer's feed-forward sub-layer with its residual and optional pre-norm:
//   y = x + W2·relu(W1·n(x) + b1) + b2        per row, d -> hidden -> d
// n is a LayerNorm (norm = true) or the identity. Shapes: x, y R×d. The last
// forward's x must stay alive, unchanged, until its backward (it is not copied).
// Init: W1 He (it feeds a ReLU), then W2 Xavier, from rng.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agents/layer_norm.hpp"
#include "agents/linear.hpp"

namespace mrta {

class ResidualFeedForward {
 public:
  ResidualFeedForward(int dim, int hidden, bool norm, Pcg64& rng);

  void forward(const RowMatrix& x, RowMatrix& y, WorkerPool* pool);
  // grad: dL/dy on entry, dL/dx on return; every parameter gradient accumulates.
  void backward(RowMatrix& grad, WorkerPool* pool);

  // The norm's "<norm_prefix>.gain/.bias" (if any), then "<prefix>0.weight/.bias" and "<prefix>1.weight/.bias".
  std::vector<ParamRef> parameters(const std::string& norm_prefix, const std::string& prefix);

 private:
  Linear in_, out_;
  std::unique_ptr<LayerNorm> norm_;  // null: identity
  const RowMatrix* input_ = nullptr;
  RowMatrix normed_, hidden_, result_, scratch_, hidden_grad_;
};

}  // namespace mrta
