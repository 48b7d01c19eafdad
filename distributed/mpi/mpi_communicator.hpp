// The MPI engine behind Communicator (built with MRTA_MPI): MPI_COMM_WORLD,
// one MPI_Allgather of a (failed, length) header and one MPI_Allgatherv of the
// bytes per exchange. Only the thread that made it calls MPI (MPI_THREAD_FUNNELED).
#pragma once

#include <vector>

#include "distributed/communicator.hpp"

namespace mrta::distributed {

class MpiCommunicator final : public Communicator {
 public:
  // MPI_Init_thread; MPI_Finalize when destroyed. One per process.
  MpiCommunicator(int& argc, char**& argv);
  ~MpiCommunicator() override;
  MpiCommunicator(const MpiCommunicator&) = delete;
  MpiCommunicator& operator=(const MpiCommunicator&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }

 protected:
  void exchange_headers(const Header& mine, std::vector<Header>& all) override;
  void exchange_bytes(std::span<const char> mine, const std::vector<Header>& all, char* out) override;

 private:
  int rank_ = 0, size_ = 1;
  std::vector<int> counts_, offsets_;  // MPI_Allgatherv's, per rank
};

}  // namespace mrta::distributed
