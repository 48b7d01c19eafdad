#include "agents/relu.hpp"

namespace mrta {

void Relu::forward(const RowMatrix& x, RowMatrix& y) { y = x.cwiseMax(0.0); }

void Relu::backward(const RowMatrix& y, const RowMatrix& dy, RowMatrix& dx) {
  dx = (y.array() > 0.0).select(dy, 0.0);
}

}  // namespace mrta
