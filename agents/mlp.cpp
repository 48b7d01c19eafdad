#include "agents/mlp.hpp"

#include <utility>

#include "agents/relu.hpp"

namespace mrta {

Mlp::Mlp(int inputs, int width, int depth, int outputs, Pcg64& rng) : hidden_(static_cast<std::size_t>(depth)) {
  layers_.reserve(static_cast<std::size_t>(depth) + 1);
  for (int l = 0; l < depth; ++l) {
    layers_.emplace_back(l == 0 ? inputs : width, width);
    layers_.back().init_he(rng);
  }
  layers_.emplace_back(width, outputs);
  layers_.back().init_xavier(rng);
}

void Mlp::forward(const RowMatrix& x, RowMatrix& y) {
  const RowMatrix* in = &x;
  for (std::size_t l = 0; l < hidden_.size(); ++l) {
    layers_[l].forward(*in, hidden_[l]);
    Relu::forward(hidden_[l], hidden_[l]);
    in = &hidden_[l];
  }
  layers_.back().forward(*in, y);
}

void Mlp::backward(const RowMatrix& x, const RowMatrix& dy) {
  const std::size_t depth = hidden_.size();
  layers_[depth].gradient(hidden_[depth - 1], dy);
  layers_[depth].backward(dy, grad_);
  for (std::size_t l = depth; l-- > 0;) {
    Relu::backward(hidden_[l], grad_, grad_);
    layers_[l].gradient(l == 0 ? x : hidden_[l - 1], grad_);
    if (l == 0) break;  // the input's own gradient is not needed: observations are data
    layers_[l].backward(grad_, grad_below_);
    std::swap(grad_, grad_below_);  // swaps storage, allocates nothing
  }
}

std::vector<ParamRef> Mlp::parameters(const std::string& prefix) {
  std::vector<ParamRef> refs;
  for (std::size_t l = 0; l < layers_.size(); ++l)
    for (ParamRef& ref : layers_[l].parameters(prefix + ".layer" + std::to_string(l))) refs.push_back(std::move(ref));
  return refs;
}

}  // namespace mrta
