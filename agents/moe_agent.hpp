// `moe`: the paper's mixture of experts (section IV-C-3, eq. 4-6), per waypoint v:
//   g(v)  = softmax(v·V + c)                 gating network, F -> n_h   (eq. 5)
//   f(v)  = Σ_i g_i(v) · expert_i(v)         mixed logits, K per waypoint (eq. 6)
// Each expert is an Mlp F -> [hidden, ReLU] × expert_layers -> K (section V-A:
// 3 experts, each a 3-layer MLP of 128 with ReLU: three weight layers, so two
// hidden layers by default). The gate looks at the input,
// so which expert speaks depends on where the waypoint is; the authors' code
// mixes its heads with learned constants instead, which is one MLP in disguise.
// obs (M, N, F) -> logits (M, N, K) for any N. Make it with make_agent("moe", …).
// With a pool, the experts' row chunks and gradient blocks form one parallel
// loop each for forward and backward (3 experts balance on 2 cores).
#pragma once

#include <cstdint>
#include <vector>

#include "agents/agent.hpp"
#include "agents/linear.hpp"
#include "agents/mlp.hpp"

namespace mrta {

class MoeAgent final : public Agent {
 public:
  MoeAgent(const AgentDims& dims, const AgentOptions& options, std::uint64_t seed);

  int experts() const { return static_cast<int>(experts_.size()); }
  // Of the last forward, row m·N+n for waypoint n of instance m:
  const RowMatrix& gate() const { return gate_; }  // (M·N)×n_h, g_i(v); each row sums to 1
  const RowMatrix& expert_logits(int i) const { return expert_out_[static_cast<std::size_t>(i)]; }  // (M·N)×K

 private:
  void forward_impl(const Batch& obs, Batch& logits) override;
  void backward_impl(const Batch& obs, const Batch& dlogits) override;

  Linear gate_layer_;                 // F×n_h
  std::vector<Mlp> experts_;
  RowMatrix gate_scores_, gate_;      // (M·N)×n_h, before and after the softmax
  std::vector<RowMatrix> expert_out_;  // n_h × (M·N)×K
  RowMatrix grad_gate_;               // (M·N)×n_h: dL/dg, then dL/d(gate scores)
  std::vector<RowMatrix> grad_expert_;  // n_h × (M·N)×K: dL/d expert_i(v) = g_i(v) · dL/df(v)
};

}  // namespace mrta
