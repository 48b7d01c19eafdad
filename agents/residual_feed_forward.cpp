#include "agents/residual_feed_forward.hpp"

#include "agents/relu.hpp"

namespace mrta {

ResidualFeedForward::ResidualFeedForward(int dim, int hidden, bool norm, Pcg64& rng) : in_(dim, hidden), out_(hidden, dim) {
  in_.init_he(rng);
  out_.init_xavier(rng);
  if (norm) norm_ = std::make_unique<LayerNorm>(dim);
}

void ResidualFeedForward::forward(const RowMatrix& x, RowMatrix& y, WorkerPool* pool) {
  input_ = &x;
  if (norm_) norm_->forward(x, normed_, pool);
  in_.forward_tasks(norm_ ? normed_ : x, hidden_, pool);
  Relu::forward(hidden_, hidden_);
  out_.forward_tasks(hidden_, result_, pool);
  y = x + result_;
}

void ResidualFeedForward::backward(RowMatrix& grad, WorkerPool* pool) {
  out_.gradient_tasks(hidden_, grad, pool);
  out_.backward_tasks(grad, hidden_grad_, pool);
  Relu::backward(hidden_, hidden_grad_, hidden_grad_);
  in_.gradient_tasks(norm_ ? normed_ : *input_, hidden_grad_, pool);
  if (norm_) {
    in_.backward_tasks(hidden_grad_, scratch_, pool);
    norm_->backward(scratch_, grad, pool);
  } else {
    in_.backward_add_tasks(hidden_grad_, grad, pool);
  }
}

std::vector<ParamRef> ResidualFeedForward::parameters(const std::string& norm_prefix, const std::string& prefix) {
  std::vector<ParamRef> refs;
  if (norm_) refs = norm_->parameters(norm_prefix);
  for (ParamRef& ref : in_.parameters(prefix + "0")) refs.push_back(std::move(ref));
  for (ParamRef& ref : out_.parameters(prefix + "1")) refs.push_back(std::move(ref));
  return refs;
}

}  // namespace mrta
