#include "learners/frozen_run.hpp"

#include <fmt/format.h>

#include <cmath>

namespace mrta {

int uniform_policy_steps(const std::vector<MetricsRow>& rows) {
  int count = 0;
  for (auto it = rows.rbegin(); it != rows.rend(); ++it, ++count)
    if (it->robots <= 1 || it->entropy < uniform_entropy_share * std::log(static_cast<double>(it->robots))) break;
  return count;
}

std::optional<std::string> frozen_run_warning(const std::vector<MetricsRow>& rows, double entropy_bonus) {
  if (uniform_policy_steps(rows) != frozen_run_window) return std::nullopt;
  const MetricsRow& last = rows.back();
  std::string message = fmt::format(
      "step {}: the policy has been uniform for {} steps (mean entropy {:.4f} nats, log K = {:.4f} at K = {}; "
      "gradient norm {:.2g}): the run is not learning. A gradient norm near 0 means its logits have saturated "
      "and it will not move again: start it afresh with another --seed or a lower --lr (for fleet, its option "
      "centre=1, the default, prevents this)",
      last.step, frozen_run_window, last.entropy, std::log(static_cast<double>(last.robots)), last.robots,
      last.grad_norm);
  if (entropy_bonus > 0)
    message += fmt::format("; or the entropy bonus (--entropy {:g}) outweighs the reward: lower it", entropy_bonus);
  return message;
}

}  // namespace mrta
