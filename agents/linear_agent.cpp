// `linear`: one linear layer per waypoint, logits = x·W + b (W: F×K, b: 1×K).
// obs (M, N, F) -> logits (M, N, K) for any N. The smallest real agent, and the
// worked example of docs/adding-an-agent.md: a class, its forward and
// backward, and an AgentSpec that agents/registry.cpp lists.
#include "agents/agent.hpp"
#include "agents/linear.hpp"
#include "agents/registry.hpp"

namespace mrta {

namespace {

class LinearAgent final : public Agent {
 public:
  LinearAgent(const AgentDims& dims, const AgentOptions& options, std::uint64_t seed)
      : Agent("linear", dims, options), layer_(dims.features, dims.robots) {
    Pcg64 rng(seed);
    layer_.init_xavier(rng);
    add_parameters(layer_.parameters("linear"));
  }

 private:
  // Waypoints are the rows of obs.data, so the whole batch is one matrix product.
  void forward_impl(const Batch& obs, Batch& logits) override { layer_.forward(obs.data, logits.data); }
  void backward_impl(const Batch& obs, const Batch& dlogits) override { layer_.gradient(obs.data, dlogits.data); }

  Linear layer_;
};

}  // namespace

extern const AgentSpec linear_agent{"linear", "one linear layer per waypoint, F -> K (the worked example)", {},
                                    &construct_agent<LinearAgent>};

}  // namespace mrta
