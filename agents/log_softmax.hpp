// Log-softmax over the last axis (each row): y_rc = x_rc − log Σ_c' exp(x_rc').
// No parameters. Shapes: R×C, y like x. The policy's log-probabilities
// log p(k | waypoint) come from here, without forming p and taking its log.
#pragma once

#include "env/batch.hpp"

namespace mrta {

struct LogSoftmax {
  // Log-sum-exp shifted by each row's maximum: finite for any finite input.
  static void forward(const RowMatrix& x, RowMatrix& y);
  // dx = dy − exp(y) · Σ_c dy, from the forward output y. dx may be dy (in place).
  static void backward(const RowMatrix& y, const RowMatrix& dy, RowMatrix& dx);
};

}  // namespace mrta
