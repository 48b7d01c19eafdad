// The agent contract: observations (M, N, F) [+ robot tokens (M, K, G)] ->
// allocation logits (M, N, K).
//
// Shapes travel with the data (Batch), so a per-waypoint network (any N) and a
// network that looks at the whole instance fit the same interface. Logit
// (m, n, k) scores giving waypoint n of instance m to robot k; softmax over k
// is the policy.
//
// What an agent reads (its declaration, recorded in its checkpoints):
//   - waypoint features (M, N, F) in one of the layouts of env/features.hpp,
//     chosen by the agent's `features` option: "xy" (F = 2, unit-square x, y:
//     the paper's, and every agent's default) or "relative" (F = 8: also the
//     offset, distance and direction from the depot or dock, and a depot flag);
//   - robot tokens (M, K, G = robot_feature_count()) if its spec says
//     robot_tokens (a robot's dock; all zero where robots are interchangeable);
//   - K: fixed at construction (dims.robots), or, for an agent whose spec says
//     any_robots, the robot tokens' K at each call (dims.robots = 0).
//
// Use: logits = forward(obs); backward(dL/dlogits) adds dL/dθ to every
// parameter's gradient; an optimiser reads parameters() and zero_grad()s.
// Not thread-safe: an agent keeps its activations between forward and backward.
// An agent may spread one forward or backward over a WorkerPool (set_workers);
// its results are the same bits with or without one (agents/row_tasks.hpp).
// Agents are made by name (agents/registry.hpp); writing one: docs/adding-an-agent.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "agents/options.hpp"
#include "agents/parameter.hpp"
#include "agents/trained_for.hpp"
#include "env/batch.hpp"
#include "env/features.hpp"
#include "env/parallel.hpp"

namespace mrta {

struct AgentDims {
  int features = 2;        // F, channels per waypoint in the observation (set from the `features` option)
  int robots = 3;          // K, logits per waypoint; 0: any K, given by each call's robot tokens
  int robot_features = 0;  // G the agent reads per robot token; 0: it reads none
};

class Agent {
 public:
  Agent(std::string name, AgentDims dims, AgentOptions options);
  virtual ~Agent() = default;
  Agent(const Agent&) = delete;  // parameters() points into the agent's own layers
  Agent& operator=(const Agent&) = delete;

  const std::string& name() const { return name_; }
  const AgentDims& dims() const { return dims_; }
  const AgentOptions& options() const { return options_; }  // every option, defaults filled in
  bool any_robots() const { return dims_.robots == 0; }
  // The waypoint layout it reads: its `features` option, or xy for an agent without one.
  WaypointLayout waypoint_layout() const;

  // obs: Batch(M, N, F) with any M, N >= 0 -> logits Batch(M, N, K), valid until
  // the next forward (M = 0 or N = 0: empty logits, and forward_impl and
  // backward_impl are not called). Keeps a copy of obs for backward. Buffers are reused: once
  // warmed up for a shape, a call allocates nothing (but `fleet` with seeds, whose
  // per-instance clustering allocates its scratch: agents/robot_seeds.hpp). obs.c != F: mrta::Error.
  // This form is for agents of a fixed K without robot tokens (K = dims.robots).
  const Batch& forward(const Batch& obs);
  // robots: Batch(M, K, G), one token per robot: K is this call's number of
  // robots (it must equal dims.robots unless any_robots()), G must equal
  // dims.robot_features when the agent reads robot tokens (else it is ignored).
  const Batch& forward(const Batch& obs, const Batch& robots);
  // dlogits: Batch(M, N, K), dL/dlogits for the last forward. Adds dL/dθ to the
  // gradients (call zero_grad() between steps). Shape mismatch, or no forward yet: mrta::Error.
  void backward(const Batch& dlogits);

  // Threads for forward and backward; null (the default) runs on the caller's
  // thread only. The pool must outlive the agent's use of it.
  void set_workers(WorkerPool* pool) { workers_ = pool; }

  std::span<const ParamRef> parameters() { return params_; }
  std::size_t parameter_count() const;  // scalars over all parameters
  void zero_grad();

  // Checkpoints (format: agents/checkpoint.hpp). save writes atomically. load
  // replaces every parameter, or none: a file that is unreadable, not a
  // checkpoint, for another agent, for other dims or with other shapes is an
  // mrta::Error naming the file, and the agent is left unchanged.
  void save(const std::filesystem::path& path) const;
  void load(const std::filesystem::path& path);

  // What the weights were trained on (saved with them; none for an untrained agent
  // or a checkpoint from before the record). load() leaves it as it is.
  const std::optional<TrainedFor>& trained_for() const { return trained_for_; }
  void set_trained_for(std::optional<TrainedFor> record) { trained_for_ = std::move(record); }

 protected:
  // Called by forward/backward after the shapes are checked. logits is already
  // Batch(obs.m, obs.n, K); obs is the agent's cached copy of the last input.
  virtual void forward_impl(const Batch& obs, Batch& logits) = 0;
  virtual void backward_impl(const Batch& obs, const Batch& dlogits) = 0;

  WorkerPool* workers() const { return workers_; }
  // The robot tokens (M, K, G) of the current forward; G = 0 when the caller gave none.
  const Batch& robot_tokens() const { return robots_; }
  const Batch& last_logits() const { return logits_; }  // the current forward's output, for a backward that needs it

  // Constructors list their parameters once; names must be unique.
  void add_parameters(std::vector<ParamRef> refs);

 private:
  const Batch& forward_checked(const Batch& obs);  // robots_ already set

  std::string name_;
  AgentDims dims_;
  AgentOptions options_;
  std::vector<ParamRef> params_;
  std::optional<TrainedFor> trained_for_;
  Batch input_;   // last observation
  Batch robots_;  // last robot tokens
  Batch logits_;  // last output
  bool has_forward_ = false;
  WorkerPool* workers_ = nullptr;
};

}  // namespace mrta
