// Linear layer on a batch of rows: y = x·W + b.
//   x: R×in, W: in×out, b: 1×out, y: R×out, for any row count R.
// The mlpack split: forward (outputs), backward (gradient w.r.t. the input),
// gradient (accumulates the parameter gradients). The *_rows / *_columns forms
// do one slice of the same work, so callers can spread it over threads
// (agents/row_tasks.hpp); outputs must already have their full size.
#pragma once

#include <string>
#include <vector>

#include "agents/parameter.hpp"
#include "agents/row_tasks.hpp"
#include "env/batch.hpp"
#include "env/rng.hpp"

namespace mrta {

class Linear {
 public:
  Linear(int inputs, int outputs);  // zero weights and bias; call an init_* before use

  // He (Kaiming) normal init, for a layer followed by ReLU: W ~ N(0, 2/in), b = 0.
  void init_he(Pcg64& rng);
  // Xavier (Glorot) uniform init, for a layer feeding softmax: W ~ U(±sqrt(6/(in+out))), b = 0.
  void init_xavier(Pcg64& rng);

  int inputs() const { return static_cast<int>(weight.rows()); }
  int outputs() const { return static_cast<int>(weight.cols()); }

  // y = x·W + b; `y` is resized (no allocation when its size is unchanged).
  void forward(const RowMatrix& x, RowMatrix& y) const;
  // dx = dy·Wᵀ: the loss gradient w.r.t. the input, given dy (R×out) w.r.t. the output.
  void backward(const RowMatrix& dy, RowMatrix& dx) const;
  // dW += xᵀ·dy, db += Σ_rows dy, for the input x the output gradient dy belongs to.
  void gradient(const RowMatrix& x, const RowMatrix& dy);

  // The same passes cut into the fixed tasks of row_tasks.hpp (row chunks,
  // column blocks), run on `pool` or in order without one: the bits depend on
  // the shapes only, never on the pool (but may differ from the uncut forms).
  void forward_tasks(const RowMatrix& x, RowMatrix& y, WorkerPool* pool) const;      // y = x·W + b, resized
  void backward_tasks(const RowMatrix& dy, RowMatrix& dx, WorkerPool* pool) const;   // dx = dy·Wᵀ, resized
  void backward_add_tasks(const RowMatrix& dy, RowMatrix& dx, WorkerPool* pool) const;  // dx += dy·Wᵀ
  void gradient_tasks(const RowMatrix& x, const RowMatrix& dy, WorkerPool* pool);

  // y.rows(r) = x.rows(r)·W + b.
  void forward_rows(const RowMatrix& x, RowMatrix& y, IndexRange rows) const;
  // dW[:, c] += xᵀ·dy[:, c], db[c] += Σ_rows dy[:, c], for the output columns c.
  void gradient_columns(const RowMatrix& x, const RowMatrix& dy, IndexRange columns);

  // "<prefix>.weight" and "<prefix>.bias".
  std::vector<ParamRef> parameters(const std::string& prefix);

  RowMatrix weight, bias;            // in×out, 1×out
  RowMatrix weight_grad, bias_grad;  // same shapes
};

}  // namespace mrta
