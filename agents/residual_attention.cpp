#include "agents/residual_attention.hpp"

namespace mrta {

ResidualAttention::ResidualAttention(int dim, int heads, bool norm, Pcg64& rng) : attention_(dim, heads, rng) {
  if (norm) norm_ = std::make_unique<LayerNorm>(dim);
}

void ResidualAttention::forward(const RowMatrix& x, int group, RowMatrix& y, WorkerPool* pool) {
  input_ = &x;
  context_ = nullptr;
  if (norm_) norm_->forward(x, normed_, pool);
  const RowMatrix& in = norm_ ? normed_ : x;
  attention_.forward(in, group, in, group, out_, pool);
  y = x + out_;
}

void ResidualAttention::forward(const RowMatrix& x, int group, const RowMatrix& context, int context_group,
                                RowMatrix& y, WorkerPool* pool) {
  input_ = &x;
  context_ = &context;
  if (norm_) norm_->forward(x, normed_, pool);
  attention_.forward(norm_ ? normed_ : x, group, context, context_group, out_, pool);
  y = x + out_;
}

// The residual passes grad through unchanged; the attention adds its part at its input.
void ResidualAttention::backward(RowMatrix& grad, WorkerPool* pool) {
  if (norm_) {
    scratch_.setZero(grad.rows(), grad.cols());
    attention_.backward(normed_, grad, scratch_, pool);
    norm_->backward(scratch_, grad, pool);
  } else {
    attention_.backward(*input_, grad, grad, pool);
  }
}

void ResidualAttention::backward(RowMatrix& grad, RowMatrix& context_grad, WorkerPool* pool) {
  if (norm_) {
    scratch_.setZero(grad.rows(), grad.cols());
    attention_.backward(normed_, *context_, grad, scratch_, context_grad, pool);
    norm_->backward(scratch_, grad, pool);
  } else {
    attention_.backward(*input_, *context_, grad, grad, context_grad, pool);
  }
}

std::vector<ParamRef> ResidualAttention::parameters(const std::string& norm_prefix, const std::string& prefix) {
  std::vector<ParamRef> refs;
  if (norm_) refs = norm_->parameters(norm_prefix);
  for (ParamRef& ref : attention_.parameters(prefix)) refs.push_back(std::move(ref));
  return refs;
}

}  // namespace mrta
