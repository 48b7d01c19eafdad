// ReLU, element-wise: y = max(x, 0). No parameters. Shapes: any R×C, y like x.
// Both functions may be called in place (y and x, or dx and dy, the same matrix).
#pragma once

#include "env/batch.hpp"

namespace mrta {

struct Relu {
  static void forward(const RowMatrix& x, RowMatrix& y);
  // dx = dy ⊙ [y > 0], from the forward output y (the kink at 0 gets gradient 0).
  static void backward(const RowMatrix& y, const RowMatrix& dy, RowMatrix& dx);
};

}  // namespace mrta
