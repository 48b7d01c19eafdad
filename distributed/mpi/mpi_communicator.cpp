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

std::vector<Communicator::Contribution> MpiCommunicator::exchange_contributions(bool failed, std::string_view bytes) {
  const long long header[2] = {failed ? 1 : 0, static_cast<long long>(bytes.size())};
  std::vector<long long> headers(2 * static_cast<std::size_t>(size_));
  MPI_Allgather(header, 2, MPI_LONG_LONG, headers.data(), 2, MPI_LONG_LONG, MPI_COMM_WORLD);

  // Every rank sees the same headers, so a too-large exchange is refused by all alike.
  std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
  long long total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[r] = static_cast<int>(total);
    total += headers[2 * r + 1];
    if (total > INT_MAX)
      throw Error("distributed: one exchange of " + std::to_string(total) + "+ bytes is more than MPI_Allgatherv's 2 GiB");
    counts[r] = static_cast<int>(headers[2 * r + 1]);
  }
  std::string all(static_cast<std::size_t>(total), '\0');
  MPI_Allgatherv(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, all.data(), counts.data(), offsets.data(),
                 MPI_BYTE, MPI_COMM_WORLD);

  std::vector<Contribution> contributions(static_cast<std::size_t>(size_));
  for (int r = 0; r < size_; ++r) {
    contributions[r].failed = headers[2 * r] != 0;
    contributions[r].bytes = all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(counts[r]));
  }
  return contributions;
}

}  // namespace mrta::distributed
