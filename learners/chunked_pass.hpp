// An agent's forward and backward over a batch in fixed chunks of instances,
// spread over a job's ranks, with results that do not depend on how many.
//
// The batch's M instances are cut into chunks of `chunk` instances by shape
// alone; rank r of R takes a contiguous block of chunks (distributed/share.hpp).
// Each chunk is one forward and one backward of the agent, and its parameter
// gradient is kept apart; the chunks' gradients are then exchanged and summed
// in chunk order on every rank. So the summed gradient, and every weight after
// the optimiser's step, are the same bits on 1, 2 or 4 ranks (and on any number
// of threads, agents/row_tasks.hpp). Per step each rank receives every chunk's
// gradient: chunks × parameters × 8 bytes.
//
// An agent holds the activations of its last forward only, so a training
// forward runs each of the rank's chunks on a replica of the agent (the same
// weights, copied in before each forward) that keeps them for its backward.
// With at least as many chunks as worker threads, the chunks run side by
// side, one per task, each replica on its own thread; with fewer, one after
// another, each spreading its layers over the threads. An agent's tasks are
// cut by shape alone (agents/row_tasks.hpp), so both give the same bits.
// Where replicas would take more than a budget (512 MiB), one agent runs
// every chunk and the backward runs each chunk's forward again: the same bits,
// about one forward more per step.
#pragma once

#include <memory>
#include <vector>

#include "agents/agent.hpp"
#include "distributed/communicator.hpp"
#include "distributed/share.hpp"
#include "env/batch.hpp"

namespace mrta {

class ChunkedPass {
 public:
  static constexpr std::size_t default_replica_budget = std::size_t{512} << 20;  // bytes of replicas' weights and gradients

  // chunk >= 1 instances per chunk. The agent, communicator and workers (the
  // replicas' threads; may be null) must outlive the pass.
  ChunkedPass(Agent& agent, int chunk, distributed::Communicator& comm, WorkerPool* workers = nullptr,
              std::size_t replica_budget = default_replica_budget);

  // Chunks of a batch of `instances`, and the instances this rank takes: its chunks' instances.
  int chunks(int instances) const;
  distributed::Share owned_instances(int instances) const;

  // features (M, N, F), robots (M, K, G) -> logits (M, N, K) of this rank's
  // instances; the other instances' rows are zero. Valid until the next call.
  // for_backward: a backward follows (training); else the chunks run on the agent alone (validation).
  const Batch& forward(const Batch& features, const Batch& robots, bool for_backward = true);
  // dlogits (M, N, K) for the last forward (only this rank's rows are read):
  // collective. Leaves in the agent's gradients the sum over all chunks of all
  // ranks, in chunk order (any gradient there before is replaced).
  void backward(const Batch& dlogits);

  int chunk() const { return chunk_; }

 private:
  struct ChunkInputs {  // a chunk's slices of the batch
    Batch features, robots, dlogits;
  };
  const Batch& forward_chunk(Agent& agent, int c, ChunkInputs& inputs);  // agent's forward of chunk c of the last batch
  bool use_replicas(int chunks);  // makes them, with the agent's weights, and chooses chunks_in_parallel_
  // fn(c) for the rank's chunks: on the workers, a chunk per task, when chunks_in_parallel_; else in order.
  template <class Fn>
  void for_each_chunk(distributed::Share mine, Fn&& fn);

  Agent& agent_;
  int chunk_;
  distributed::Communicator& comm_;
  WorkerPool* workers_;
  std::size_t replica_budget_;
  std::vector<std::unique_ptr<Agent>> replicas_;  // replicas_[i] runs the rank's i-th chunk
  bool replicated_ = false;                       // the last forward ran on the replicas
  bool chunks_in_parallel_ = false;               // ... each on one thread, side by side
  Batch features_, robots_;  // the last forward's inputs (the whole batch)
  Batch logits_;
  ChunkInputs inputs_;                      // the agent's own chunk (no replicas)
  std::vector<ChunkInputs> replica_inputs_;  // replica i's chunk
  int live_chunk_ = -1;  // the chunk whose activations the agent holds
  std::vector<double> gradients_;      // this rank's chunks' gradients, chunk after chunk
  std::vector<double> all_gradients_;  // every chunk's, gathered (kept: megabytes each step)
};

// Instances [first, first + count) of a batch, as a batch of their own.
void slice_instances(const Batch& batch, int first, int count, Batch& out);

}  // namespace mrta
