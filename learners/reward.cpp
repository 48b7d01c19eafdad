#include "learners/reward.hpp"

#include <cmath>
#include <span>
#include <string>

#include "env/error.hpp"

namespace mrta {

namespace {

struct Moments {
  double mean = 0.0, sd = 0.0;
};

// Population standard deviation (divides by the count), as numpy.std.
Moments moments(std::span<const double> values) {
  Moments m;
  for (double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  double variance = 0.0;
  for (double v : values) variance += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(variance / static_cast<double>(values.size()));
  return m;
}

}  // namespace

Baseline parse_baseline(std::string_view name) {
  if (name == "batch") return Baseline::batch;
  if (name == "instance") return Baseline::instance;
  throw Error("unknown baseline '" + std::string(name) + "' (known: batch, instance)");
}

std::string_view to_string(Baseline baseline) { return baseline == Baseline::batch ? "batch" : "instance"; }

Rewards combine_rewards(const StepResult& step, const RewardDef& def, int samples) {
  std::vector<RowOutcome> rows(step.plans.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    rows[i] = {step.plans[i].cost, step.plans[i].degenerate, step.rc(static_cast<int>(i))};
  return combine_rewards(rows, def, samples);
}

Rewards combine_rewards(const std::vector<RowOutcome>& outcomes, const RewardDef& def, int samples) {
  const std::size_t rows = outcomes.size();
  if (samples < 1 || rows % static_cast<std::size_t>(samples) != 0)
    throw Error("rewards: " + std::to_string(rows) + " rows are not whole groups of " + std::to_string(samples) +
                " samples");
  if (def.baseline == Baseline::instance && samples < 2)
    throw Error("the instance baseline compares samples of one instance: it needs at least 2 per instance");
  Rewards r;
  r.r0.resize(rows);
  for (std::size_t i = 0; i < rows; ++i) r.r0[i] = outcomes[i].degenerate ? def.penalty : outcomes[i].cost;

  r.z.resize(rows);
  // One group: the whole batch; or each instance's S samples.
  const std::size_t group = def.baseline == Baseline::batch ? rows : static_cast<std::size_t>(samples);
  const bool scale = def.baseline == Baseline::batch || def.scale_advantage;
  for (std::size_t first = 0; first < rows; first += group) {
    const std::span<const double> costs(r.r0.data() + first, group);
    const Moments m = moments(costs);
    for (std::size_t i = first; i < first + group; ++i)
      r.z[i] = scale ? (r.r0[i] - m.mean) / (m.sd + def.eps) : r.r0[i] - m.mean;
  }
  r.total.resize(rows);
  for (std::size_t i = 0; i < rows; ++i)
    r.total[i] = (def.lambda - 1.0) * r.z[i] - (def.mincut_as_loss ? 0.0 : def.lambda * outcomes[i].rc);
  return r;
}

}  // namespace mrta
