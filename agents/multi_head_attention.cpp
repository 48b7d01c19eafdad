#include "agents/multi_head_attention.hpp"

#include <cmath>
#include <utility>

#include "env/error.hpp"

namespace mrta {

MultiHeadAttention::MultiHeadAttention(int dim, int heads, Pcg64& rng)
    : query_(dim, dim), key_(dim, dim), value_(dim, dim), output_(dim, dim), heads_(heads) {
  for (Linear* layer : {&query_, &key_, &value_, &output_}) layer->init_xavier(rng);
}

namespace {
int group_count(Eigen::Index rows, Eigen::Index group) { return group > 0 ? static_cast<int>(rows / group) : 0; }
}  // namespace

void MultiHeadAttention::forward(const RowMatrix& xq, int query_group, const RowMatrix& xkv, int key_group,
                                 RowMatrix& y, WorkerPool* pool) {
  const Eigen::Index nq = query_group, nk = key_group, dh = dim() / heads_;
  const int groups = group_count(xq.rows(), nq);
  if (group_count(xkv.rows(), nk) != groups)
    throw Error("attention: " + std::to_string(groups) + " query groups but " +
                std::to_string(group_count(xkv.rows(), nk)) + " key groups");
  query_group_ = query_group;
  key_group_ = key_group;
  const double scale = 1.0 / std::sqrt(static_cast<double>(dh));
  query_.forward_tasks(xq, q_, pool);
  key_.forward_tasks(xkv, k_, pool);
  value_.forward_tasks(xkv, v_, pool);
  p_.resize(groups * heads_ * nq, nk);
  a_.resize(xq.rows(), dim());
  run_tasks(pool, groups, [&](int m) {
    for (Eigen::Index h = 0; h < heads_; ++h) {
      auto p = p_.middleRows((m * heads_ + h) * nq, nq);
      p.noalias() = scale * q_.block(m * nq, h * dh, nq, dh) * k_.block(m * nk, h * dh, nk, dh).transpose();
      for (Eigen::Index r = 0; r < nq; ++r) {  // softmax over the keys, shifted by the row maximum
        p.row(r).array() = (p.row(r).array() - p.row(r).maxCoeff()).exp();
        p.row(r) /= p.row(r).sum();
      }
      a_.block(m * nq, h * dh, nq, dh).noalias() = p * v_.block(m * nk, h * dh, nk, dh);
    }
  });
  output_.forward_tasks(a_, y, pool);
}

void MultiHeadAttention::backward(const RowMatrix& xq, const RowMatrix& xkv, const RowMatrix& dy, RowMatrix& dxq,
                                  RowMatrix& dxkv, WorkerPool* pool) {
  const Eigen::Index nq = query_group_, nk = key_group_, dh = dim() / heads_;
  const int groups = group_count(xq.rows(), nq);
  const double scale = 1.0 / std::sqrt(static_cast<double>(dh));
  output_.gradient_tasks(a_, dy, pool);
  output_.backward_tasks(dy, da_, pool);  // the last read of dy
  dq_.resize(xq.rows(), dim());
  dk_.resize(xkv.rows(), dim());
  dv_.resize(xkv.rows(), dim());
  dp_.resize(xq.rows(), nk);
  run_tasks(pool, groups, [&](int m) {
    auto dp = dp_.middleRows(m * nq, nq);
    for (Eigen::Index h = 0; h < heads_; ++h) {
      const auto p = p_.middleRows((m * heads_ + h) * nq, nq);
      const auto q = q_.block(m * nq, h * dh, nq, dh), k = k_.block(m * nk, h * dh, nk, dh),
                 v = v_.block(m * nk, h * dh, nk, dh), da = da_.block(m * nq, h * dh, nq, dh);
      dv_.block(m * nk, h * dh, nk, dh).noalias() = p.transpose() * da;
      dp.noalias() = da * v.transpose();
      for (Eigen::Index r = 0; r < nq; ++r) {  // softmax backward, row by row, then the 1/√d_h
        const double dot = dp.row(r).dot(p.row(r));
        dp.row(r).array() = scale * p.row(r).array() * (dp.row(r).array() - dot);
      }
      dq_.block(m * nq, h * dh, nq, dh).noalias() = dp * k;
      dk_.block(m * nk, h * dh, nk, dh).noalias() = dp.transpose() * q;
    }
  });
  query_.gradient_tasks(xq, dq_, pool);
  key_.gradient_tasks(xkv, dk_, pool);
  value_.gradient_tasks(xkv, dv_, pool);
  query_.backward_add_tasks(dq_, dxq, pool);
  key_.backward_add_tasks(dk_, dxkv, pool);
  value_.backward_add_tasks(dv_, dxkv, pool);
}

std::vector<ParamRef> MultiHeadAttention::parameters(const std::string& prefix) {
  std::vector<ParamRef> refs;
  const std::pair<const char*, Linear*> layers[] = {
      {".query", &query_}, {".key", &key_}, {".value", &value_}, {".output", &output_}};
  for (const auto& [name, layer] : layers)
    for (ParamRef& ref : layer->parameters(prefix + name)) refs.push_back(std::move(ref));
  return refs;
}

}  // namespace mrta
