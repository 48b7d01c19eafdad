#include "learners/chunked_pass.hpp"

#include <algorithm>
#include <string>

#include "agents/registry.hpp"
#include "env/error.hpp"

namespace mrta {

void slice_instances(const Batch& batch, int first, int count, Batch& out) {
  if (out.m != count || out.n != batch.n || out.c != batch.c) out = Batch(count, batch.n, batch.c);
  out.data = batch.data.middleRows(static_cast<Eigen::Index>(first) * batch.n, static_cast<Eigen::Index>(count) * batch.n);
}

ChunkedPass::ChunkedPass(Agent& agent, int chunk, distributed::Communicator& comm, WorkerPool* workers,
                         std::size_t replica_budget)
    : agent_(agent), chunk_(chunk), comm_(comm), workers_(workers), replica_budget_(replica_budget) {
  if (chunk < 1) throw Error("gradient chunks must hold at least 1 instance (got " + std::to_string(chunk) + ")");
}

int ChunkedPass::chunks(int instances) const { return (instances + chunk_ - 1) / chunk_; }

distributed::Share ChunkedPass::owned_instances(int instances) const {
  const distributed::Share mine = distributed::share_of(chunks(instances), comm_.rank(), comm_.size());
  const int first = std::min(mine.begin * chunk_, instances), last = std::min(mine.end() * chunk_, instances);
  return {first, last - first};
}

const Batch& ChunkedPass::forward_chunk(Agent& agent, int c, ChunkInputs& inputs) {
  const int first = c * chunk_, count = std::min(chunk_, features_.m - first);
  slice_instances(features_, first, count, inputs.features);
  slice_instances(robots_, first, count, inputs.robots);
  if (&agent == &agent_) live_chunk_ = c;
  return agent.forward(inputs.features, inputs.robots);
}

template <class Fn>
void ChunkedPass::for_each_chunk(distributed::Share mine, Fn&& fn) {
  if (!chunks_in_parallel_) {
    for (int c = mine.begin; c < mine.end(); ++c) fn(c);
    return;
  }
  workers_->run(mine.count, [&](int i, int) { fn(mine.begin + i); });
}

bool ChunkedPass::use_replicas(int chunks) {
  // Parameters and gradients of each replica (their activations are what the one agent would hold anyway).
  if (static_cast<std::size_t>(chunks) * agent_.parameter_count() * 2 * sizeof(double) > replica_budget_) return false;
  while (static_cast<int>(replicas_.size()) < chunks)
    replicas_.push_back(make_agent(agent_.name(), agent_.dims(), agent_.options()));
  if (static_cast<int>(replica_inputs_.size()) < chunks) replica_inputs_.resize(static_cast<std::size_t>(chunks));
  // Enough chunks for every thread: the chunks run side by side, each on one
  // thread; else each chunk's layers spread over the threads. The same bits
  // either way, as an agent's tasks are cut by shape alone.
  chunks_in_parallel_ = workers_ != nullptr && workers_->workers() > 1 && chunks >= workers_->workers();
  const auto from = agent_.parameters();
  for (int i = 0; i < chunks; ++i) {
    Agent& replica = *replicas_[static_cast<std::size_t>(i)];
    replica.set_workers(chunks_in_parallel_ ? nullptr : workers_);
    const auto to = replica.parameters();
    for (std::size_t p = 0; p < from.size(); ++p) *to[p].value = *from[p].value;
  }
  return true;
}

const Batch& ChunkedPass::forward(const Batch& features, const Batch& robots, bool for_backward) {
  features_ = features;
  robots_ = robots;
  live_chunk_ = -1;
  // K is the robot tokens' (an agent of fixed K checks that they agree with it).
  if (logits_.m != features.m || logits_.n != features.n || logits_.c != robots.n)
    logits_ = Batch(features.m, features.n, robots.n);
  logits_.data.setZero();
  const distributed::Share mine = distributed::share_of(chunks(features.m), comm_.rank(), comm_.size());
  chunks_in_parallel_ = false;
  replicated_ = for_backward && use_replicas(mine.count);
  for_each_chunk(mine, [&](int c) {
    const std::size_t i = static_cast<std::size_t>(c - mine.begin);
    const Batch& out = replicated_ ? forward_chunk(*replicas_[i], c, replica_inputs_[i]) : forward_chunk(agent_, c, inputs_);
    logits_.data.middleRows(static_cast<Eigen::Index>(c) * chunk_ * features.n, out.data.rows()) = out.data;
  });
  return logits_;
}

void ChunkedPass::backward(const Batch& dlogits) {
  if (dlogits.m != logits_.m || dlogits.n != logits_.n || dlogits.c != logits_.c)
    throw Error("chunked backward: dlogits do not have the last forward's shape");
  const int all_chunks = chunks(features_.m);
  const distributed::Share mine = distributed::share_of(all_chunks, comm_.rank(), comm_.size());
  const auto params = agent_.parameters();
  const auto size = static_cast<Eigen::Index>(agent_.parameter_count());
  gradients_.resize(static_cast<std::size_t>(mine.count * size));
  auto backward_chunk = [&](int c) {
    const std::size_t i = static_cast<std::size_t>(c - mine.begin);
    Agent& runner = replicated_ ? *replicas_[i] : agent_;
    ChunkInputs& inputs = replicated_ ? replica_inputs_[i] : inputs_;
    if (!replicated_ && c != live_chunk_) forward_chunk(agent_, c, inputs);
    const int first = c * chunk_, count = std::min(chunk_, features_.m - first);
    slice_instances(dlogits, first, count, inputs.dlogits);
    runner.zero_grad();
    runner.backward(inputs.dlogits);
    Eigen::Index at = static_cast<Eigen::Index>(i) * size;
    for (const ParamRef& p : runner.parameters()) {
      std::copy_n(p.grad->data(), p.grad->size(), gradients_.data() + at);
      at += p.grad->size();
    }
  };
  if (replicated_) {
    for_each_chunk(mine, backward_chunk);
  } else {
    // The live chunk first: the agent still holds its activations, so one forward is saved.
    for (int c = mine.end() - 1; c >= mine.begin; --c) backward_chunk(c);
  }
  std::vector<double>& all = all_gradients_;
  comm_.allgather(gradients_, all);
  if (static_cast<Eigen::Index>(all.size()) != all_chunks * size)
    throw Error("chunked backward: the ranks' gradients do not add up to " + std::to_string(all_chunks) + " chunks");
  // The sum in chunk order, whichever rank computed which chunk.
  agent_.zero_grad();
  for (int c = 0; c < all_chunks; ++c) {
    Eigen::Index at = c * size;
    for (const ParamRef& p : params) {
      Eigen::Map<Eigen::VectorXd>(p.grad->data(), p.grad->size()) +=
          Eigen::Map<const Eigen::VectorXd>(all.data() + at, p.grad->size());
      at += p.grad->size();
    }
  }
}

}  // namespace mrta
