#include "learners/reward.hpp"

#include <cmath>

namespace mrta {

Rewards combine_rewards(const StepResult& step, const RewardDef& def) {
  const std::size_t m = step.plans.size();
  Rewards r;
  r.r0.resize(m);
  for (std::size_t i = 0; i < m; ++i) r.r0[i] = step.plans[i].degenerate ? def.penalty : step.plans[i].cost;

  double mean = 0.0;
  for (double v : r.r0) mean += v;
  mean /= static_cast<double>(m);
  double variance = 0.0;
  for (double v : r.r0) variance += (v - mean) * (v - mean);
  // Population standard deviation (divides by M), as numpy.std.
  const double sd = std::sqrt(variance / static_cast<double>(m));

  r.z.resize(m);
  r.total.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    r.z[i] = (r.r0[i] - mean) / (sd + def.eps);
    r.total[i] = (def.lambda - 1.0) * r.z[i] - (def.mincut_as_loss ? 0.0 : def.lambda * step.rc(static_cast<int>(i)));
  }
  return r;
}

}  // namespace mrta
