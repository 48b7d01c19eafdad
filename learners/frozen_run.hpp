// Noticing a run that has stopped learning because its policy went uniform.
// A softmax policy whose every waypoint has K equal probabilities (mean
// entropy log K nats) has, through the agents' clip·tanh logits, a policy
// gradient of about zero, so the run never leaves that point: fleet with
// centre=0 froze there within 100 steps on N up to 200 (docs/agents.md), its
// gradient norm 0.0003 where a learning run's is about 3, and would have
// trained on for an hour at the uniform policy's cost. A policy that stays
// uniform for other reasons (an --entropy bonus that outweighs the reward) is
// not learning either. The trainer warns once when the last
// `frozen_run_window` steps were all uniform.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "learners/metrics.hpp"

namespace mrta {

inline constexpr int frozen_run_window = 200;          // steps in a row
// entropy ≥ this · log K counts as uniform. The frozen run sat at log K to all digits shown, while
// a fresh policy that is learning leaves this band within a few steps.
inline constexpr double uniform_entropy_share = 0.9999;

// How many of the last rows had a uniform policy (entropy ≥ uniform_entropy_share · log K
// of the row's K). A row with K ≤ 1 (no choice) or K unknown (0, a metrics.csv from
// before the robots column) ends the count.
int uniform_policy_steps(const std::vector<MetricsRow>& rows);

// The warning for the run whose rows these are, exactly when the last row completes a
// window of frozen_run_window uniform steps (so once per frozen stretch); else nothing.
// entropy_bonus: the run's β (--entropy), named in the warning as a possible cause when > 0.
std::optional<std::string> frozen_run_warning(const std::vector<MetricsRow>& rows, double entropy_bonus);

}  // namespace mrta
