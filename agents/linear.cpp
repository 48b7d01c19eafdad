#include "agents/linear.hpp"

#include <cmath>

#include "agents/parameter_budget.hpp"

namespace mrta {

Linear::Linear(int inputs, int outputs)
    : weight((claim_parameters((static_cast<std::uint64_t>(inputs) + 1) * static_cast<std::uint64_t>(outputs)),
              RowMatrix::Zero(inputs, outputs))),
      bias(RowMatrix::Zero(1, outputs)),
      weight_grad(RowMatrix::Zero(inputs, outputs)),
      bias_grad(RowMatrix::Zero(1, outputs)) {}

void Linear::init_he(Pcg64& rng) {
  const double sd = std::sqrt(2.0 / static_cast<double>(inputs()));
  for (Eigen::Index i = 0; i < weight.size(); ++i) weight.data()[i] = sd * rng.normal();
  bias.setZero();
}

void Linear::init_xavier(Pcg64& rng) {
  const double a = std::sqrt(6.0 / static_cast<double>(inputs() + outputs()));
  for (Eigen::Index i = 0; i < weight.size(); ++i) weight.data()[i] = a * (2.0 * rng.uniform() - 1.0);
  bias.setZero();
}

void Linear::forward(const RowMatrix& x, RowMatrix& y) const {
  y.resize(x.rows(), outputs());
  forward_rows(x, y, {0, x.rows()});
}

void Linear::forward_rows(const RowMatrix& x, RowMatrix& y, IndexRange rows) const {
  auto out = y.middleRows(rows.begin, rows.count);
  out.noalias() = x.middleRows(rows.begin, rows.count) * weight;
  out.rowwise() += bias.row(0);
}

void Linear::backward(const RowMatrix& dy, RowMatrix& dx) const { dx.noalias() = dy * weight.transpose(); }

void Linear::gradient(const RowMatrix& x, const RowMatrix& dy) { gradient_columns(x, dy, {0, outputs()}); }

void Linear::gradient_columns(const RowMatrix& x, const RowMatrix& dy, IndexRange columns) {
  const auto dy_block = dy.middleCols(columns.begin, columns.count);
  weight_grad.middleCols(columns.begin, columns.count).noalias() += x.transpose() * dy_block;
  bias_grad.middleCols(columns.begin, columns.count) += dy_block.colwise().sum();
}

void Linear::forward_tasks(const RowMatrix& x, RowMatrix& y, WorkerPool* pool) const {
  y.resize(x.rows(), outputs());
  run_tasks(pool, range_count(x.rows(), row_chunk),
            [&](int chunk) { forward_rows(x, y, range_at(chunk, x.rows(), row_chunk)); });
}

void Linear::backward_tasks(const RowMatrix& dy, RowMatrix& dx, WorkerPool* pool) const {
  dx.resize(dy.rows(), inputs());
  run_tasks(pool, range_count(dy.rows(), row_chunk), [&](int chunk) {
    const IndexRange r = range_at(chunk, dy.rows(), row_chunk);
    dx.middleRows(r.begin, r.count).noalias() = dy.middleRows(r.begin, r.count) * weight.transpose();
  });
}

void Linear::backward_add_tasks(const RowMatrix& dy, RowMatrix& dx, WorkerPool* pool) const {
  run_tasks(pool, range_count(dy.rows(), row_chunk), [&](int chunk) {
    const IndexRange r = range_at(chunk, dy.rows(), row_chunk);
    dx.middleRows(r.begin, r.count).noalias() += dy.middleRows(r.begin, r.count) * weight.transpose();
  });
}

void Linear::gradient_tasks(const RowMatrix& x, const RowMatrix& dy, WorkerPool* pool) {
  run_tasks(pool, range_count(outputs(), column_block),
            [&](int block) { gradient_columns(x, dy, range_at(block, outputs(), column_block)); });
}

std::vector<ParamRef> Linear::parameters(const std::string& prefix) {
  return {{prefix + ".weight", &weight, &weight_grad}, {prefix + ".bias", &bias, &bias_grad}};
}

}  // namespace mrta
