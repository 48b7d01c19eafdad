#include "agents/moe_agent.hpp"

#include "agents/registry.hpp"
#include "agents/softmax.hpp"

namespace mrta {

namespace {

constexpr OptionSpec moe_options[] = {
    features_option,
    {"experts", "3", "number of experts n_h, 1..64 (paper: 3)"},
    {"hidden", "128", "units per hidden layer of each expert, 1..4096 (paper: 128)"},
    {"expert_layers", "2", "hidden layers per expert, 1..16 (paper: a 3-layer MLP = 2 hidden layers + output)"},
};

}  // namespace

MoeAgent::MoeAgent(const AgentDims& dims, const AgentOptions& options, std::uint64_t seed)
    : Agent("moe", dims, options), gate_layer_(dims.features, int_option("moe", options, "experts", 1, 64)) {
  const int hidden = int_option("moe", options, "hidden", 1, 4096);
  const int depth = int_option("moe", options, "expert_layers", 1, 16);
  Pcg64 rng(seed);
  gate_layer_.init_xavier(rng);
  const int n_h = gate_layer_.outputs();
  experts_.reserve(static_cast<std::size_t>(n_h));
  for (int i = 0; i < n_h; ++i) experts_.emplace_back(dims.features, hidden, depth, dims.robots, rng);
  expert_out_.resize(static_cast<std::size_t>(n_h));
  add_parameters(gate_layer_.parameters("gate"));
  for (int i = 0; i < n_h; ++i) add_parameters(experts_[static_cast<std::size_t>(i)].parameters("expert" + std::to_string(i)));
}

void MoeAgent::forward_impl(const Batch& obs, Batch& logits) {
  const Eigen::Index rows = obs.data.rows();
  const int chunks = range_count(rows, row_chunk);
  gate_layer_.forward(obs.data, gate_scores_);
  Softmax::forward(gate_scores_, gate_);
  for (std::size_t i = 0; i < experts_.size(); ++i) experts_[i].resize(rows, expert_out_[i]);
  run_tasks(workers(), experts() * chunks, [&](int task) {
    const auto i = static_cast<std::size_t>(task / chunks);
    experts_[i].forward_rows(obs.data, expert_out_[i], range_at(task % chunks, rows, row_chunk));
  });
  logits.data.setZero();
  for (std::size_t i = 0; i < experts_.size(); ++i)
    logits.data += gate_.col(static_cast<Eigen::Index>(i)).asDiagonal() * expert_out_[i];
}

void MoeAgent::backward_impl(const Batch& obs, const Batch& dlogits) {
  const Eigen::Index rows = obs.data.rows();
  const int chunks = range_count(rows, row_chunk);
  grad_gate_.resize(gate_.rows(), gate_.cols());
  grad_expert_.resize(experts_.size());
  for (std::size_t i = 0; i < experts_.size(); ++i) {
    const auto col = static_cast<Eigen::Index>(i);
    // df/dg_i = expert_i(v), so dL/dg_i = <dL/df, expert_i(v)> per waypoint.
    grad_gate_.col(col) = (dlogits.data.array() * expert_out_[i].array()).rowwise().sum();
    grad_expert_[i].noalias() = gate_.col(col).asDiagonal() * dlogits.data;
  }
  run_tasks(workers(), experts() * chunks, [&](int task) {
    const auto i = static_cast<std::size_t>(task / chunks);
    experts_[i].backward_rows(grad_expert_[i], range_at(task % chunks, rows, row_chunk));
  });
  // Every expert has the same number of gradient blocks.
  const int blocks = experts_.front().gradient_tasks();
  run_tasks(workers(), experts() * blocks, [&](int task) {
    const auto i = static_cast<std::size_t>(task / blocks);
    experts_[i].gradient_task(obs.data, grad_expert_[i], task % blocks);
  });
  Softmax::backward(gate_, grad_gate_, grad_gate_);
  gate_layer_.gradient(obs.data, grad_gate_);
}

extern const AgentSpec moe_agent{"moe", "the paper's mixture of experts with an input-dependent softmax gate (eq. 4-6)",
                                 moe_options, &construct_agent<MoeAgent>};

}  // namespace mrta
