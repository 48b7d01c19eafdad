#include "agents/log_softmax.hpp"

#include <cmath>

namespace mrta {

void LogSoftmax::forward(const RowMatrix& x, RowMatrix& y) {
  y.resize(x.rows(), x.cols());
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    const double shift = x.row(r).maxCoeff();
    const double log_sum = std::log((x.row(r).array() - shift).exp().sum());
    y.row(r) = x.row(r).array() - (shift + log_sum);
  }
}

void LogSoftmax::backward(const RowMatrix& y, const RowMatrix& dy, RowMatrix& dx) {
  dx.resize(y.rows(), y.cols());
  for (Eigen::Index r = 0; r < y.rows(); ++r) {
    const double total = dy.row(r).sum();
    dx.row(r) = dy.row(r).array() - y.row(r).array().exp() * total;
  }
}

}  // namespace mrta
