#include "distributed/mpi/mpi_communicator.hpp"

#include <mpi.h>

#include <climits>
#include <string>

namespace mrta::distributed {

MpiCommunicator::MpiCommunicator(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiCommunicator::~MpiCommunicator() { MPI_Finalize(); }

void MpiCommunicator::exchange_headers(const Header& mine, std::vector<Header>& all) {
  all.resize(static_cast<std::size_t>(size_));
  const long long header[2] = {mine.failed, mine.bytes};
  static_assert(sizeof(Header) == 2 * sizeof(long long));
  MPI_Allgather(header, 2, MPI_LONG_LONG, all.data(), 2, MPI_LONG_LONG, MPI_COMM_WORLD);
}

void MpiCommunicator::exchange_bytes(std::span<const char> mine, const std::vector<Header>& all, char* out) {
  // Every rank sees the same headers, so a too-large exchange is refused by all alike.
  counts_.resize(static_cast<std::size_t>(size_));
  offsets_.resize(static_cast<std::size_t>(size_));
  long long total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets_[r] = static_cast<int>(total);
    total += all[r].bytes;
    if (total > INT_MAX)
      throw Error("distributed: one exchange of " + std::to_string(total) + "+ bytes is more than MPI_Allgatherv's 2 GiB");
    counts_[r] = static_cast<int>(all[r].bytes);
  }
  MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_BYTE, out, counts_.data(), offsets_.data(), MPI_BYTE,
                 MPI_COMM_WORLD);
}

}  // namespace mrta::distributed
