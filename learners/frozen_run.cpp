#include "learners/frozen_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace mrta {

int uniform_steps_in_window(const std::vector<MetricsRow>& rows) {
  const auto window = static_cast<std::ptrdiff_t>(std::min<std::size_t>(rows.size(), frozen_run_window));
  const auto uniform = [](const MetricsRow& r) {
    return r.robots > 1 && r.entropy >= uniform_entropy_share * std::log(static_cast<double>(r.robots));
  };
  return static_cast<int>(std::count_if(rows.end() - window, rows.end(), uniform));
}

std::optional<std::string> frozen_run_warning(const std::vector<MetricsRow>& rows, const FrozenRunCauses& causes) {
  const int uniform = uniform_steps_in_window(rows);
  if (uniform < frozen_run_uniform_steps) return std::nullopt;
  const MetricsRow& last = rows.back();
  std::string message = fmt::format(
      "step {}: the policy was uniform in {} of the last {} steps (mean entropy {:.4f} nats, log K = {:.4f} at "
      "K = {}; gradient norm {:.2g}): the run is not learning. A gradient norm near 0 means its logits have "
      "saturated and it will not move again: start it afresh with another --seed or a lower --lr",
      last.step, uniform, std::min<std::size_t>(rows.size(), frozen_run_window), last.entropy,
      std::log(static_cast<double>(last.robots)), last.robots, last.grad_norm);
  if (causes.uncentred_fleet)
    message += std::string(" (or with fleet's option centre=1, which keeps its logits from saturating together") +
               (causes.small_keys ? ")" : ", or key_init=small, which starts them unsaturated)");
  if (causes.entropy_bonus > 0)
    message += fmt::format("; or the entropy bonus (--entropy {:g}) outweighs the reward: lower it",
                           causes.entropy_bonus);
  return message;
}

}  // namespace mrta
