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

  // One label per waypoint drawn from its distribution; instance m uses the
  // stream derive_seed(seed, m), so draws do not depend on the batch's other rows.
  void sample(std::uint64_t seed, Labels& labels) const;
  void greedy(Labels& labels) const;  // argmax per waypoint (lowest index on ties)

  // log p(S_m | X_m) = Σ_n log p(labels(m, n) | v_mn), per instance (length M).
  std::vector<double> log_prob(const Labels& labels) const;
  // Mean over the batch's waypoints of -Σ_k p log p (nats).
  double mean_entropy() const;

  // dlogits = d/dlogits of Σ_m weight_m · log p(S_m | X_m): row (m, n) is
  // weight_m · (onehot(labels(m, n)) - p(m, n)). Written into `dlogits`.
  void log_prob_gradient(const Labels& labels, const std::vector<double>& weight, Batch& dlogits) const;

  // Chain rule through the softmax: given g = dL/dprobabilities (M, N, K),
  // adds dL/dlogits = p ⊙ (g - Σ_k p_k g_k) to `dlogits`.
  void add_probability_gradient(const Batch& dprobabilities, Batch& dlogits) const;

 private:
  Batch probabilities_;
};

}  // namespace mrta
