// The allocation policy: an independent categorical distribution per waypoint
// over the K robots, p(k | v) = softmax(logits(v))_k (paper IV-C-1). The
// probability of a whole allocation S of instance m is the product over its
// waypoints, so log p(S|X) is a sum over them.
#pragma once

#include <cstdint>
#include <vector>

#include "env/batch.hpp"

namespace mrta {

class CategoricalPolicy {
 public:
  // logits: Batch(M, N, K). Computes and keeps the probabilities (M, N, K).
  void set_logits(const Batch& logits);

  const Batch& probabilities() const { return probabilities_; }

  // `samples` allocations of each instance, one label per waypoint drawn from
  // its distribution: labels (M·S)×N, row r = m·S + s from the stream
  // derive_seed(seed, r), so draws do not depend on the batch's other rows
  // (and S = 1 draws row m from derive_seed(seed, m)).
  void sample(std::uint64_t seed, Labels& labels, int samples = 1) const;
  void greedy(Labels& labels) const;  // argmax per waypoint (lowest index on ties)

  // log p(S_r | X_m) = Σ_n log p(labels(r, n) | v_mn) per row r of labels ((M·S)×N), instance m = r / S.
  std::vector<double> log_prob(const Labels& labels) const;
  // Mean over the batch's waypoints of -Σ_k p log p (nats).
  double mean_entropy() const;
  // Σ over instance m's waypoints of -Σ_k p log p (nats).
  double entropy_sum(int m) const;

  // dlogits = d/dlogits of Σ_r weight_r · log p(S_r | X_m) for labels (M·S)×N:
  // row (m, n) is Σ_s weight_ms · (onehot(labels(m·S + s, n)) - p(m, n)). Written into `dlogits`.
  void log_prob_gradient(const Labels& labels, const std::vector<double>& weight, Batch& dlogits) const;
  // Adds coefficient · d(mean_entropy())/dlogits to `dlogits`: per row, -p ⊙ (log p + H) / rows.
  void add_entropy_gradient(double coefficient, Batch& dlogits) const;

  // Chain rule through the softmax: given g = dL/dprobabilities (M, N, K),
  // adds dL/dlogits = p ⊙ (g - Σ_k p_k g_k) to `dlogits`.
  void add_probability_gradient(const Batch& dprobabilities, Batch& dlogits) const;

 private:
  Batch probabilities_;
};

}  // namespace mrta
