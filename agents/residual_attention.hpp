// A transformer's attention sub-layer with its residual and optional pre-norm:
//   self:  y = x + MHA(n(x))                within groups of `group` rows
//   cross: y = x + MHA(n(x) -> context)     queries x in groups of `group` rows,
//                                           keys and values `context` in groups of `context_group`
// n is a LayerNorm (norm = true, the pre-LN transformer) or the identity.
// Shapes: x, y R×d; context R'×d with as many groups as x. The last forward's
// x and context must stay alive, unchanged, until its backward: they are not copied.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agents/layer_norm.hpp"
#include "agents/multi_head_attention.hpp"

namespace mrta {

class ResidualAttention {
 public:
  // Draws the attention's Wq, Wk, Wv, Wo from rng (the norm starts at gain 1, bias 0).
  ResidualAttention(int dim, int heads, bool norm, Pcg64& rng);

  void forward(const RowMatrix& x, int group, RowMatrix& y, WorkerPool* pool);
  void forward(const RowMatrix& x, int group, const RowMatrix& context, int context_group, RowMatrix& y,
               WorkerPool* pool);
  // grad: dL/dy on entry, dL/dx on return; every parameter gradient accumulates.
  void backward(RowMatrix& grad, WorkerPool* pool);                        // after a self forward
  void backward(RowMatrix& grad, RowMatrix& context_grad, WorkerPool* pool);  // after a cross forward: ADDS dL/dcontext

  const MultiHeadAttention& attention() const { return attention_; }

  // The norm's "<norm_prefix>.gain/.bias" (if any), then the attention's "<prefix>.query..." and so on.
  std::vector<ParamRef> parameters(const std::string& norm_prefix, const std::string& prefix);

 private:
  MultiHeadAttention attention_;
  std::unique_ptr<LayerNorm> norm_;  // null: identity
  const RowMatrix* input_ = nullptr;
  const RowMatrix* context_ = nullptr;
  RowMatrix normed_, out_, scratch_;  // n(x), MHA(...), backward scratch
};

}  // namespace mrta
