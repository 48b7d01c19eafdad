// A multi-layer perceptron applied to each row on its own:
//   x (R×in) -> [Linear -> ReLU] × depth -> Linear -> y (R×out), hidden width `width`.
// depth = 1 is the paper's MLP (eq. 3 with one hidden layer of 128); the MoE's
// experts are MLPs too. Hidden layers get He init, the output layer Xavier.
//
// Rows are independent, so forward and the backward pass to each layer run in
// chunks of rows, and the parameter gradients in blocks of output columns: a
// fixed partition (agents/row_tasks.hpp), so the result is the same with or
// without a pool and on any number of threads.
#pragma once

#include <string>
#include <vector>

#include "agents/linear.hpp"
#include "agents/parameter.hpp"
#include "agents/row_tasks.hpp"
#include "env/batch.hpp"
#include "env/rng.hpp"

namespace mrta {

class Mlp {
 public:
  // depth >= 1 hidden layers; draws every weight from `rng`, layer by layer.
  Mlp(int inputs, int width, int depth, int outputs, Pcg64& rng);

  // y = MLP(x). Keeps each hidden layer's output for backward; buffers are
  // reused, so a warmed-up call with the same R allocates nothing.
  void forward(const RowMatrix& x, RowMatrix& y, WorkerPool* pool = nullptr);
  // Accumulates every layer's parameter gradient for dy (R×out), the loss
  // gradient w.r.t. y, at the input x of the last forward (the caller keeps x).
  void backward(const RowMatrix& x, const RowMatrix& dy, WorkerPool* pool = nullptr);

  // The same work as independent tasks, for a caller that runs several MLPs in
  // one parallel loop (the MoE's experts):
  //   forward  = resize(R, y); forward_rows for every row chunk (any order, concurrently);
  //   backward = backward_rows for every row chunk; then gradient_task for
  //              every task in [0, gradient_tasks()) (any order, concurrently).
  void resize(Eigen::Index rows, RowMatrix& y);
  void forward_rows(const RowMatrix& x, RowMatrix& y, IndexRange rows);
  void backward_rows(const RowMatrix& dy, IndexRange rows);
  int gradient_tasks() const;
  void gradient_task(const RowMatrix& x, const RowMatrix& dy, int task);

  // "<prefix>.layer<l>.weight" / ".bias", l = 0..depth (depth = the output layer).
  std::vector<ParamRef> parameters(const std::string& prefix);

 private:
  std::vector<Linear> layers_;     // depth hidden layers, then the output layer
  std::vector<RowMatrix> hidden_;  // hidden_[l]: ReLU output of layer l, R×width
  std::vector<RowMatrix> delta_;   // delta_[l]: loss gradient at layer l's pre-activation, R×width
};

}  // namespace mrta
