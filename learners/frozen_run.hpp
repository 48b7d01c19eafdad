// Noticing a run that has stopped learning because its policy went uniform.
// `fleet` with uncentred keys (centre=0) can push all K logits of every
// waypoint into its clip·tanh saturation together: the policy is then uniform
// (mean entropy log K nats) and its gradient about 0 for good. On N up to 200
// it did so within 50 steps (docs/agents.md), gradient norms 0.001-0.1 where a
// learning run's are about 3, and would have trained on for an hour at the
// uniform policy's cost. A policy held uniform for another reason (an
// --entropy bonus that outweighs the reward) is not learning either. A policy
// that merely starts near uniform and learns stays below the band: fleet with
// key_init=small sat at 0.999 · log K for 300 steps on that run, then learned,
// and was not warned. The trainer warns once per session (a resumed run is told again).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "learners/metrics.hpp"

namespace mrta {

inline constexpr int frozen_run_window = 200;  // the last steps looked at
// A run is frozen when this many of the window's steps had a uniform policy: not all,
// because a frozen policy still twitches out of the band now and then (the N ≤ 200 run
// left it for one step in about 200).
inline constexpr int frozen_run_uniform_steps = 190;
// entropy ≥ this · log K counts as uniform; the frozen runs sat at 0.99999 and above.
inline constexpr double uniform_entropy_share = 0.9999;

// How many of the last frozen_run_window rows (or of all, if fewer) had a uniform policy:
// entropy ≥ uniform_entropy_share · log K of the row's K. A row with K ≤ 1 (no choice) or
// K unknown (0, a metrics.csv from before the robots column) does not count as uniform.
int uniform_steps_in_window(const std::vector<MetricsRow>& rows);

// What the warning may name as causes.
struct FrozenRunCauses {
  double entropy_bonus = 0.0;    // the run's β (--entropy); named when > 0
  bool uncentred_fleet = false;  // fleet with centre=0, whose logits can saturate together
  bool small_keys = false;       // ... already started with key_init=small: that advice is moot
};

// The warning for the run whose rows these are, if it is frozen by the rule above; else nothing.
std::optional<std::string> frozen_run_warning(const std::vector<MetricsRow>& rows, const FrozenRunCauses& causes);

}  // namespace mrta
