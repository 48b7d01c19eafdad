#include "agents/mlp.hpp"

#include <utility>

namespace mrta {

Mlp::Mlp(int inputs, int width, int depth, int outputs, Pcg64& rng)
    : hidden_(static_cast<std::size_t>(depth)), delta_(static_cast<std::size_t>(depth)) {
  layers_.reserve(static_cast<std::size_t>(depth) + 1);
  for (int l = 0; l < depth; ++l) {
    layers_.emplace_back(l == 0 ? inputs : width, width);
    layers_.back().init_he(rng);
  }
  layers_.emplace_back(width, outputs);
  layers_.back().init_xavier(rng);
}

void Mlp::resize(Eigen::Index rows, RowMatrix& y) {
  for (std::size_t l = 0; l < hidden_.size(); ++l) {
    hidden_[l].resize(rows, layers_[l].outputs());
    delta_[l].resize(rows, layers_[l].outputs());
  }
  y.resize(rows, layers_.back().outputs());
}

void Mlp::forward_rows(const RowMatrix& x, RowMatrix& y, IndexRange rows) {
  const RowMatrix* in = &x;
  for (std::size_t l = 0; l < hidden_.size(); ++l) {
    layers_[l].forward_rows(*in, hidden_[l], rows);
    auto h = hidden_[l].middleRows(rows.begin, rows.count);
    h = h.cwiseMax(0.0);  // ReLU
    in = &hidden_[l];
  }
  layers_.back().forward_rows(*in, y, rows);
}

void Mlp::backward_rows(const RowMatrix& dy, IndexRange rows) {
  // delta_l = (delta_{l+1} · W_{l+1}ᵀ) ⊙ [h_l > 0], from the output layer down;
  // the input's own gradient is not needed: observations are data.
  const RowMatrix* above = &dy;
  for (std::size_t l = hidden_.size(); l-- > 0;) {
    auto d = delta_[l].middleRows(rows.begin, rows.count);
    d.noalias() = above->middleRows(rows.begin, rows.count) * layers_[l + 1].weight.transpose();
    d = (hidden_[l].middleRows(rows.begin, rows.count).array() > 0.0).select(d, 0.0);
    above = &delta_[l];
  }
}

int Mlp::gradient_tasks() const {
  int tasks = 0;
  for (const Linear& layer : layers_) tasks += range_count(layer.outputs(), column_block);
  return tasks;
}

void Mlp::gradient_task(const RowMatrix& x, const RowMatrix& dy, int task) {
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const int blocks = range_count(layers_[l].outputs(), column_block);
    if (task >= blocks) {
      task -= blocks;
      continue;
    }
    const RowMatrix& input = l == 0 ? x : hidden_[l - 1];
    const RowMatrix& delta = l == hidden_.size() ? dy : delta_[l];
    layers_[l].gradient_columns(input, delta, range_at(task, layers_[l].outputs(), column_block));
    return;
  }
}

void Mlp::forward(const RowMatrix& x, RowMatrix& y, WorkerPool* pool) {
  resize(x.rows(), y);
  run_tasks(pool, range_count(x.rows(), row_chunk),
            [&](int chunk) { forward_rows(x, y, range_at(chunk, x.rows(), row_chunk)); });
}

void Mlp::backward(const RowMatrix& x, const RowMatrix& dy, WorkerPool* pool) {
  run_tasks(pool, range_count(dy.rows(), row_chunk),
            [&](int chunk) { backward_rows(dy, range_at(chunk, dy.rows(), row_chunk)); });
  run_tasks(pool, gradient_tasks(), [&](int task) { gradient_task(x, dy, task); });
}

std::vector<ParamRef> Mlp::parameters(const std::string& prefix) {
  std::vector<ParamRef> refs;
  for (std::size_t l = 0; l < layers_.size(); ++l)
    for (ParamRef& ref : layers_[l].parameters(prefix + ".layer" + std::to_string(l))) refs.push_back(std::move(ref));
  return refs;
}

}  // namespace mrta
