// A multi-layer perceptron applied to each row on its own:
//   x (R×in) -> [Linear -> ReLU] × depth -> Linear -> y (R×out), hidden width `width`.
// depth = 1 is the paper's MLP (eq. 3 with one hidden layer of 128); the MoE's
// experts are MLPs too. Hidden layers get He init, the output layer Xavier.
#pragma once

#include <string>
#include <vector>

#include "agents/linear.hpp"
#include "agents/parameter.hpp"
#include "env/batch.hpp"
#include "env/rng.hpp"

namespace mrta {

class Mlp {
 public:
  // depth >= 1 hidden layers; draws every weight from `rng`, layer by layer.
  Mlp(int inputs, int width, int depth, int outputs, Pcg64& rng);

  // y = MLP(x). Keeps each hidden layer's output for backward; buffers are
  // reused, so a warmed-up call with the same R allocates nothing.
  void forward(const RowMatrix& x, RowMatrix& y);
  // Accumulates every layer's parameter gradient for dy (R×out), the loss
  // gradient w.r.t. y, at the input x of the last forward (the caller keeps x).
  void backward(const RowMatrix& x, const RowMatrix& dy);

  // "<prefix>.layer<l>.weight" / ".bias", l = 0..depth (depth = the output layer).
  std::vector<ParamRef> parameters(const std::string& prefix);

 private:
  std::vector<Linear> layers_;     // depth hidden layers, then the output layer
  std::vector<RowMatrix> hidden_;  // hidden_[l]: ReLU output of layer l, R×width
  RowMatrix grad_, grad_below_;    // loss gradient at a hidden layer's output, and at the one below
};

}  // namespace mrta
