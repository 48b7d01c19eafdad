#include "agents/self_attention.hpp"

#include <cmath>
#include <utility>

namespace mrta {

SelfAttention::SelfAttention(int dim, int heads, Pcg64& rng)
    : query_(dim, dim), key_(dim, dim), value_(dim, dim), output_(dim, dim), heads_(heads) {
  for (Linear* layer : {&query_, &key_, &value_, &output_}) layer->init_xavier(rng);
}

void SelfAttention::forward(const RowMatrix& x, int group, RowMatrix& y, WorkerPool* pool) {
  group_ = group;
  const Eigen::Index rows = x.rows(), n = group, dh = dim() / heads_;
  const int groups = n > 0 ? static_cast<int>(rows / n) : 0;
  const double scale = 1.0 / std::sqrt(static_cast<double>(dh));
  query_.forward_tasks(x, q_, pool);
  key_.forward_tasks(x, k_, pool);
  value_.forward_tasks(x, v_, pool);
  p_.resize(groups * heads_ * n, n);
  a_.resize(rows, dim());
  run_tasks(pool, groups, [&](int m) {
    for (Eigen::Index h = 0; h < heads_; ++h) {
      auto p = p_.middleRows((m * heads_ + h) * n, n);
      p.noalias() = scale * q_.block(m * n, h * dh, n, dh) * k_.block(m * n, h * dh, n, dh).transpose();
      for (Eigen::Index r = 0; r < n; ++r) {  // softmax over the keys, shifted by the row maximum
        p.row(r).array() = (p.row(r).array() - p.row(r).maxCoeff()).exp();
        p.row(r) /= p.row(r).sum();
      }
      a_.block(m * n, h * dh, n, dh).noalias() = p * v_.block(m * n, h * dh, n, dh);
    }
  });
  output_.forward_tasks(a_, y, pool);
}

void SelfAttention::backward(const RowMatrix& x, const RowMatrix& dy, RowMatrix& dx, WorkerPool* pool) {
  const Eigen::Index rows = x.rows(), n = group_, dh = dim() / heads_;
  const int groups = n > 0 ? static_cast<int>(rows / n) : 0;
  const double scale = 1.0 / std::sqrt(static_cast<double>(dh));
  output_.gradient_tasks(a_, dy, pool);
  output_.backward_tasks(dy, da_, pool);  // the last read of dy
  dq_.resize(rows, dim());
  dk_.resize(rows, dim());
  dv_.resize(rows, dim());
  dp_.resize(rows, n);
  run_tasks(pool, groups, [&](int m) {
    auto dp = dp_.middleRows(m * n, n);
    for (Eigen::Index h = 0; h < heads_; ++h) {
      const auto p = p_.middleRows((m * heads_ + h) * n, n);
      const auto q = q_.block(m * n, h * dh, n, dh), k = k_.block(m * n, h * dh, n, dh),
                 v = v_.block(m * n, h * dh, n, dh), da = da_.block(m * n, h * dh, n, dh);
      dv_.block(m * n, h * dh, n, dh).noalias() = p.transpose() * da;
      dp.noalias() = da * v.transpose();
      for (Eigen::Index r = 0; r < n; ++r) {  // softmax backward, row by row, then the 1/√d_h
        const double dot = dp.row(r).dot(p.row(r));
        dp.row(r).array() = scale * p.row(r).array() * (dp.row(r).array() - dot);
      }
      dq_.block(m * n, h * dh, n, dh).noalias() = dp * k;
      dk_.block(m * n, h * dh, n, dh).noalias() = dp.transpose() * q;
    }
  });
  query_.gradient_tasks(x, dq_, pool);
  key_.gradient_tasks(x, dk_, pool);
  value_.gradient_tasks(x, dv_, pool);
  query_.backward_add_tasks(dq_, dx, pool);
  key_.backward_add_tasks(dk_, dx, pool);
  value_.backward_add_tasks(dv_, dx, pool);
}

std::vector<ParamRef> SelfAttention::parameters(const std::string& prefix) {
  std::vector<ParamRef> refs;
  const std::pair<const char*, Linear*> layers[] = {
      {".query", &query_}, {".key", &key_}, {".value", &value_}, {".output", &output_}};
  for (const auto& [name, layer] : layers)
    for (ParamRef& ref : layer->parameters(prefix + name)) refs.push_back(std::move(ref));
  return refs;
}

}  // namespace mrta
