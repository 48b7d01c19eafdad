// `mlp`: the paper's per-waypoint MLP (section IV-C-2, eq. 3): F -> [hidden,
// ReLU] × layers -> K, the same network on every waypoint. obs (M, N, F) ->
// logits (M, N, K) for any N. The paper's agent is hidden=128, layers=1; its
// ablation's "dynamic scaling MLP" is layers=3.
#include "agents/agent.hpp"
#include "agents/mlp.hpp"
#include "agents/registry.hpp"

namespace mrta {

namespace {

constexpr OptionSpec mlp_options[] = {
    features_option,
    {"hidden", "128", "units per hidden layer, 1..4096 (paper: 128)"},
    {"layers", "1", "hidden layers, 1..16 (paper: 1; ablation: 3)"},
};

Mlp build_mlp(const AgentDims& dims, const AgentOptions& options, std::uint64_t seed) {
  Pcg64 rng(seed);
  return Mlp(dims.features, int_option("mlp", options, "hidden", 1, 4096), int_option("mlp", options, "layers", 1, 16),
             dims.robots, rng);
}

class MlpAgent final : public Agent {
 public:
  MlpAgent(const AgentDims& dims, const AgentOptions& options, std::uint64_t seed)
      : Agent("mlp", dims, options), mlp_(build_mlp(dims, options, seed)) {
    add_parameters(mlp_.parameters("mlp"));
  }

 private:
  void forward_impl(const Batch& obs, Batch& logits) override { mlp_.forward(obs.data, logits.data, workers()); }
  void backward_impl(const Batch& obs, const Batch& dlogits) override { mlp_.backward(obs.data, dlogits.data, workers()); }

  Mlp mlp_;
};

}  // namespace

extern const AgentSpec mlp_agent{"mlp", "the paper's per-waypoint MLP with ReLU (eq. 3)", mlp_options,
                                 &construct_agent<MlpAgent>};

}  // namespace mrta
