// The learner's reward (paper eq. 9-14) from the environment's reward parts:
//   R0'  = R0, or the penalty p for a degenerate allocation
//   z    = (R0' - mean(R0')) / (std(R0') + eps)        over the batch (eq. 10)
//   R    = (λ - 1)·z - λ·Rc                            (eq. 14)
// Lower cost means higher R. With `mincut_as_loss` the Rc term leaves R and is
// trained as a differentiable loss λ·Rc(P) through the probabilities instead,
// the way MinCut pooling is normally trained.
#pragma once

#include <vector>

#include "env/task_allocation_env.hpp"

namespace mrta {

struct RewardDef {
  double lambda = 0.5;          // λ, the weight of the clustering term
  double penalty = 10.0;        // R0 of a degenerate allocation: 10× the (unit-square) workspace side
  double eps = 1e-8;            // keeps z finite when every R0 of the batch is equal
  bool mincut_as_loss = false;  // Rc as a differentiable loss instead of a reward
};

struct Rewards {
  std::vector<double> r0;     // per instance, after the penalty (unit-square units)
  std::vector<double> z;      // normalised R0
  std::vector<double> total;  // R, the policy-gradient weight (held constant)
};

Rewards combine_rewards(const StepResult& step, const RewardDef& def);

}  // namespace mrta
