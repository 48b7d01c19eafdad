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
#pragma once

#include <vector>

#include "agents/agent.hpp"
#include "distributed/communicator.hpp"
#include "distributed/share.hpp"
#include "env/batch.hpp"

namespace mrta {

class ChunkedPass {
 public:
  // chunk >= 1 instances per chunk. The agent and communicator must outlive the pass.
  ChunkedPass(Agent& agent, int chunk, distributed::Communicator& comm);

  // Chunks of a batch of `instances`, and the instances this rank takes: its chunks' instances.
  int chunks(int instances) const;
  distributed::Share owned_instances(int instances) const;

  // features (M, N, F), robots (M, K, G) -> logits (M, N, K) of this rank's
  // instances; the other instances' rows are zero. Valid until the next call.
  const Batch& forward(const Batch& features, const Batch& robots);
  // dlogits (M, N, K) for the last forward (only this rank's rows are read):
  // collective. Leaves in the agent's gradients the sum over all chunks of all
  // ranks, in chunk order (any gradient there before is replaced).
  void backward(const Batch& dlogits);

  int chunk() const { return chunk_; }

 private:
  const Batch& forward_chunk(int c);  // the agent's forward of chunk c of the last batch

  Agent& agent_;
  int chunk_;
  distributed::Communicator& comm_;
  Batch features_, robots_;  // the last forward's inputs (the whole batch)
  Batch logits_;
  Batch chunk_features_, chunk_robots_, chunk_dlogits_;
  int live_chunk_ = -1;  // the chunk whose activations the agent holds
  std::vector<double> gradients_;  // this rank's chunks' gradients, chunk after chunk
};

// Instances [first, first + count) of a batch, as a batch of their own.
void slice_instances(const Batch& batch, int first, int count, Batch& out);

}  // namespace mrta
