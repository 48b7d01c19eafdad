// The learner's reward (paper eq. 9-14) from the environment's reward parts,
// for a step of M instances with S samples each (row m·S + s):
//   R0'  = R0, or the penalty p for a degenerate allocation
//   z    = the normalised R0', by the baseline:
//          batch     (R0' - mean(R0')) / (std(R0') + eps) over all M·S rows (the paper's eq. 10)
//          instance  R0' - mean over the S samples of the same instance (POMO's, RL4CO's
//                    shared baseline), divided by their std + eps with scale_advantage
//   R    = (λ - 1)·z - λ·Rc                            (eq. 14)
// Lower cost means higher R. With `mincut_as_loss` the Rc term leaves R and is
// trained as a differentiable loss λ·Rc(P) through the probabilities instead,
// the way MinCut pooling is normally trained.
#pragma once

#include <string_view>
#include <vector>

#include "env/task_allocation_env.hpp"

namespace mrta {

enum class Baseline { batch, instance };
Baseline parse_baseline(std::string_view name);  // "batch" | "instance"; else mrta::Error
std::string_view to_string(Baseline baseline);

struct RewardDef {
  double lambda = 0.5;          // λ, the weight of the clustering term
  double penalty = 10.0;        // R0 of a degenerate allocation: 10× the (unit-square) workspace side
  double eps = 1e-8;            // keeps z finite when every R0 of the batch is equal
  bool mincut_as_loss = false;  // Rc as a differentiable loss instead of a reward
  Baseline baseline = Baseline::batch;
  bool scale_advantage = false;  // instance baseline: divide by the instance's std of R0'
};

struct Rewards {
  std::vector<double> r0;     // per row, after the penalty (unit-square units)
  std::vector<double> z;      // normalised R0
  std::vector<double> total;  // R, the policy-gradient weight (held constant)
};

// What the reward reads of one planned row.
struct RowOutcome {
  double cost = 0.0;  // R0 (unit-square units)
  bool degenerate = false;
  double rc = 0.0;    // Rc = Rcc + Rco
};

// rows: M·S, row m·S + s the s-th sample of instance m. The instance
// baseline needs S >= 2 (mrta::Error otherwise).
Rewards combine_rewards(const std::vector<RowOutcome>& rows, const RewardDef& def, int samples = 1);
// The same for every row of an environment step.
Rewards combine_rewards(const StepResult& step, const RewardDef& def, int samples = 1);

}  // namespace mrta
