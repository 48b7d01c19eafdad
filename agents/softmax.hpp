// Softmax over the last axis (each row): y_rc = exp(x_rc) / Σ_c' exp(x_rc').
// No parameters. Shapes: R×C, y like x; every row of y is a probability vector.
#pragma once

#include "env/batch.hpp"

namespace mrta {

struct Softmax {
  // Shifts each row by its maximum first, so large logits cannot overflow.
  static void forward(const RowMatrix& x, RowMatrix& y);
  // dx = y ⊙ (dy − Σ_c dy⊙y), from the forward output y. dx may be dy (in place).
  static void backward(const RowMatrix& y, const RowMatrix& dy, RowMatrix& dx);
};

}  // namespace mrta
