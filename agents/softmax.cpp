#include "agents/softmax.hpp"

namespace mrta {

void Softmax::forward(const RowMatrix& x, RowMatrix& y) {
  y.resize(x.rows(), x.cols());
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    y.row(r) = (x.row(r).array() - x.row(r).maxCoeff()).exp();
    y.row(r) /= y.row(r).sum();
  }
}

void Softmax::backward(const RowMatrix& y, const RowMatrix& dy, RowMatrix& dx) {
  dx.resize(y.rows(), y.cols());
  for (Eigen::Index r = 0; r < y.rows(); ++r) {
    const double dot = dy.row(r).dot(y.row(r));
    dx.row(r) = y.row(r).array() * (dy.row(r).array() - dot);
  }
}

}  // namespace mrta
