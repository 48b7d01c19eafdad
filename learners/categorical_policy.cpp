#include "learners/categorical_policy.hpp"

#include <cmath>

#include "env/rng.hpp"

namespace mrta {

void CategoricalPolicy::set_logits(const Batch& logits) {
  if (probabilities_.m != logits.m || probabilities_.n != logits.n || probabilities_.c != logits.c)
    probabilities_ = Batch(logits.m, logits.n, logits.c);
  // Subtracting the row maximum keeps exp() finite for any logits.
  probabilities_.data = (logits.data.colwise() - logits.data.rowwise().maxCoeff()).array().exp().matrix();
  probabilities_.data.array().colwise() /= probabilities_.data.rowwise().sum().array();
}

void CategoricalPolicy::sample(std::uint64_t seed, Labels& labels) const {
  const Batch& p = probabilities_;
  labels.resize(p.m, p.n);
  for (int m = 0; m < p.m; ++m) {
    Pcg64 rng(derive_seed(seed, static_cast<std::uint64_t>(m)));
    for (int n = 0; n < p.n; ++n) {
      const auto row = p.data.row(static_cast<Eigen::Index>(m) * p.n + n);
      double u = rng.uniform();
      int k = 0;
      // Inverse CDF; the last robot takes any rounding remainder.
      while (k < p.c - 1 && (u -= row(k)) >= 0.0) ++k;
      labels(m, n) = k;
    }
  }
}

void CategoricalPolicy::greedy(Labels& labels) const {
  const Batch& p = probabilities_;
  labels.resize(p.m, p.n);
  for (int m = 0; m < p.m; ++m)
    for (int n = 0; n < p.n; ++n) {
      Eigen::Index k;
      p.data.row(static_cast<Eigen::Index>(m) * p.n + n).maxCoeff(&k);
      labels(m, n) = static_cast<int>(k);
    }
}

std::vector<double> CategoricalPolicy::log_prob(const Labels& labels) const {
  const Batch& p = probabilities_;
  std::vector<double> result(p.m, 0.0);
  for (int m = 0; m < p.m; ++m)
    for (int n = 0; n < p.n; ++n) result[m] += std::log(p.data(static_cast<Eigen::Index>(m) * p.n + n, labels(m, n)));
  return result;
}

double CategoricalPolicy::mean_entropy() const {
  const auto& p = probabilities_.data.array();
  // 0·log 0 = 0: clamp inside the log only.
  const double total = -(p * p.max(1e-300).log()).sum();
  return probabilities_.data.rows() ? total / static_cast<double>(probabilities_.data.rows()) : 0.0;
}

void CategoricalPolicy::log_prob_gradient(const Labels& labels, const std::vector<double>& weight,
                                          Batch& dlogits) const {
  const Batch& p = probabilities_;
  if (dlogits.m != p.m || dlogits.n != p.n || dlogits.c != p.c) dlogits = Batch(p.m, p.n, p.c);
  for (int m = 0; m < p.m; ++m) {
    auto block = dlogits.instance(m);
    block = -weight[m] * p.instance(m);
    for (int n = 0; n < p.n; ++n) block(n, labels(m, n)) += weight[m];
  }
}

void CategoricalPolicy::add_probability_gradient(const Batch& dprobabilities, Batch& dlogits) const {
  const auto& p = probabilities_.data;
  const Eigen::VectorXd inner = (p.array() * dprobabilities.data.array()).rowwise().sum();
  dlogits.data.array() += p.array() * (dprobabilities.data.colwise() - inner).array();
}

}  // namespace mrta
