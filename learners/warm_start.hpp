// Warm start (`mrta train --init-from`): a fresh run begins from the weights
// of a trained agent of the same kind instead of its seeded init, e.g. to
// fine-tune a shipped model on one's own instances, or to give a model a new
// input (an agent option that adds features) without losing what it learned.
//
// Parameter by parameter, by name:
//   same shape in both                 -> copied
//   the same columns, more rows here   -> the source's rows first, zeros below: a weight
//                                         matrix x·W that gained inputs (the new inputs
//                                         start with no effect)
//   only here                          -> keeps its fresh init (a new layer or scalar)
// Anything else (another agent, a parameter only the source has, a shape that
// does not fit) is an mrta::Error naming `source_name` and the parameter, and
// leaves `agent` unchanged.
#pragma once

#include <string>

#include "agents/agent.hpp"

namespace mrta {

struct WarmStartCounts {
  int copied = 0, grown = 0, fresh = 0;  // parameters of `agent`, by the rule that set them
};

WarmStartCounts warm_start(Agent& agent, Agent& source, const std::string& source_name);

// The agent options a run warm-started from `source` builds its agent with:
// the source's own (every option, defaults filled in) where `source` is the
// same agent, with `given` on top. So `--init-from MODEL` builds MODEL's
// architecture without the user repeating its options, and an option the
// user does give (a new input, say) wins. Another agent: `given` unchanged
// (warm_start then names the misfit).
AgentOptions warm_start_options(const std::string& agent, const AgentOptions& given, const Agent& source);

}  // namespace mrta
