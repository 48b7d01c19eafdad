// The MPI engine behind Communicator (built with MRTA_MPI): MPI_COMM_WORLD,
// one MPI_Allgather of a (failed, length) header and one MPI_Allgatherv of the
// bytes per exchange. Only the thread that made it calls MPI (MPI_THREAD_FUNNELED).
#pragma once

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
  std::vector<Contribution> exchange_contributions(bool failed, std::string_view bytes) override;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace mrta::distributed
