// A named view of one learnable parameter and its gradient, for optimisers and
// checkpoints that handle every agent the same way. Both matrices belong to a
// layer inside the agent; the pointers stay valid for the agent's lifetime.
#pragma once

#include <string>

#include "env/batch.hpp"

namespace mrta {

struct ParamRef {
  std::string name;          // unique within the agent, e.g. "expert1.layer2.weight"
  RowMatrix* value = nullptr;
  RowMatrix* grad = nullptr;  // same shape as *value; backward() adds to it, zero_grad() clears it
};

}  // namespace mrta
