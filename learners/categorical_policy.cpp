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

void CategoricalPolicy::sample(std::uint64_t seed, Labels& labels, int samples) const {
  const Batch& p = probabilities_;
  labels.resize(static_cast<Eigen::Index>(p.m) * samples, p.n);
  for (Eigen::Index r = 0; r < labels.rows(); ++r) {
    const Eigen::Index m = r / samples;
    Pcg64 rng(derive_seed(seed, static_cast<std::uint64_t>(r)));
    for (int n = 0; n < p.n; ++n) {
      const auto row = p.data.row(m * p.n + n);
      double u = rng.uniform();
      int k = 0;
      // Inverse CDF; the last robot takes any rounding remainder.
      while (k < p.c - 1 && (u -= row(k)) >= 0.0) ++k;
      labels(r, n) = k;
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
  const Eigen::Index samples = p.m > 0 ? labels.rows() / p.m : 1;
  std::vector<double> result(static_cast<std::size_t>(labels.rows()), 0.0);
  for (Eigen::Index r = 0; r < labels.rows(); ++r)
    for (int n = 0; n < p.n; ++n) result[r] += std::log(p.data((r / samples) * p.n + n, labels(r, n)));
  return result;
}

double CategoricalPolicy::mean_entropy() const {
  const auto& p = probabilities_.data.array();
  // 0·log 0 = 0: clamp inside the log only.
  const double total = -(p * p.max(1e-300).log()).sum();
  return probabilities_.data.rows() ? total / static_cast<double>(probabilities_.data.rows()) : 0.0;
}

double CategoricalPolicy::entropy_sum(int m) const {
  const auto p = probabilities_.instance(m).array();
  return -(p * p.max(1e-300).log()).sum();
}

void CategoricalPolicy::log_prob_gradient(const Labels& labels, const std::vector<double>& weight,
                                          Batch& dlogits) const {
  const Batch& p = probabilities_;
  if (dlogits.m != p.m || dlogits.n != p.n || dlogits.c != p.c) dlogits = Batch(p.m, p.n, p.c);
  const Eigen::Index samples = p.m > 0 ? labels.rows() / p.m : 1;
  for (int m = 0; m < p.m; ++m) {
    auto block = dlogits.instance(m);
    double total = 0.0;
    for (Eigen::Index s = 0; s < samples; ++s) total += weight[m * samples + s];
    block = -total * p.instance(m);
    for (Eigen::Index s = 0; s < samples; ++s) {
      const Eigen::Index r = m * samples + s;
      for (int n = 0; n < p.n; ++n) block(n, labels(r, n)) += weight[r];
    }
  }
}

void CategoricalPolicy::add_entropy_gradient(double coefficient, Batch& dlogits) const {
  const auto& p = probabilities_.data.array();
  if (probabilities_.data.rows() == 0) return;
  const Eigen::ArrayXXd log_p = p.max(1e-300).log();
  const Eigen::ArrayXd entropy = -(p * log_p).rowwise().sum();
  const double scale = coefficient / static_cast<double>(probabilities_.data.rows());
  dlogits.data.array() -= scale * p * (log_p.colwise() + entropy);
}

void CategoricalPolicy::add_probability_gradient(const Batch& dprobabilities, Batch& dlogits) const {
  const auto& p = probabilities_.data;
  const Eigen::VectorXd inner = (p.array() * dprobabilities.data.array()).rowwise().sum();
  dlogits.data.array() += p.array() * (dprobabilities.data.colwise() - inner).array();
}

}  // namespace mrta
