#include "agents/layer_norm.hpp"

#include "agents/parameter_budget.hpp"
#include "agents/row_tasks.hpp"

namespace mrta {

LayerNorm::LayerNorm(int dim)
    : gain((claim_parameters(2 * static_cast<std::uint64_t>(dim)), RowMatrix::Ones(1, dim))), bias(RowMatrix::Zero(1, dim)),
      gain_grad(RowMatrix::Zero(1, dim)), bias_grad(RowMatrix::Zero(1, dim)) {}

void LayerNorm::forward(const RowMatrix& x, RowMatrix& y, WorkerPool* pool) {
  mean_.resize(x.rows());
  inv_std_.resize(x.rows());
  normed_.resize(x.rows(), x.cols());
  y.resize(x.rows(), x.cols());
  run_tasks(pool, range_count(x.rows(), row_chunk), [&](int chunk) {
    const IndexRange r = range_at(chunk, x.rows(), row_chunk);
    auto mean = mean_.segment(r.begin, r.count), inv_std = inv_std_.segment(r.begin, r.count);
    auto normed = normed_.middleRows(r.begin, r.count);
    mean = x.middleRows(r.begin, r.count).array().rowwise().mean();
    normed = x.middleRows(r.begin, r.count).array().colwise() - mean;
    inv_std = (normed.array().square().rowwise().mean() + epsilon).rsqrt();
    normed.array().colwise() *= inv_std;
    y.middleRows(r.begin, r.count) = (normed.array().rowwise() * gain.row(0).array()).rowwise() + bias.row(0).array();
  });
}

void LayerNorm::backward(const RowMatrix& dy, RowMatrix& dx, WorkerPool* pool) {
  run_tasks(pool, range_count(dy.cols(), column_block), [&](int block) {
    const IndexRange c = range_at(block, dy.cols(), column_block);
    const auto d = dy.middleCols(c.begin, c.count);
    gain_grad.middleCols(c.begin, c.count) += (d.array() * normed_.middleCols(c.begin, c.count).array()).colwise().sum().matrix();
    bias_grad.middleCols(c.begin, c.count) += d.colwise().sum();
  });
  g_.resize(dy.rows(), dy.cols());
  g_mean_.resize(dy.rows());
  gx_mean_.resize(dy.rows());
  run_tasks(pool, range_count(dy.rows(), row_chunk), [&](int chunk) {
    const IndexRange r = range_at(chunk, dy.rows(), row_chunk);
    const auto normed = normed_.middleRows(r.begin, r.count);
    auto g = g_.middleRows(r.begin, r.count);
    g = dy.middleRows(r.begin, r.count).array().rowwise() * gain.row(0).array();
    auto g_mean = g_mean_.segment(r.begin, r.count), gx_mean = gx_mean_.segment(r.begin, r.count);
    g_mean = g.array().rowwise().mean();
    gx_mean = (g.array() * normed.array()).rowwise().mean();
    g.array().colwise() -= g_mean;
    g.array() -= normed.array().colwise() * gx_mean;
    g.array().colwise() *= inv_std_.segment(r.begin, r.count);
    dx.middleRows(r.begin, r.count) += g;
  });
}

std::vector<ParamRef> LayerNorm::parameters(const std::string& prefix) {
  return {{prefix + ".gain", &gain, &gain_grad}, {prefix + ".bias", &bias, &bias_grad}};
}

}  // namespace mrta
