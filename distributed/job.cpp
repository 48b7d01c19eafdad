#include "distributed/job.hpp"

#include <algorithm>
#include <cstdlib>
#include <thread>
#include <string_view>

#ifdef MRTA_MPI
#include "distributed/mpi/mpi_communicator.hpp"
#endif

namespace mrta::distributed {

bool built_with_mpi() {
#ifdef MRTA_MPI
  return true;
#else
  return false;
#endif
}

bool launched_with_ranks() {
  // OpenMPI's mpirun says how many; PMIx (srun --mpi=pmix) and PMI (srun --mpi=pmi2,
  // MPICH's mpiexec) only that a launcher is there, and MPI then tells the size.
  if (const char* size = std::getenv("OMPI_COMM_WORLD_SIZE")) return std::string_view(size) != "1";
  return std::getenv("PMIX_RANK") != nullptr || std::getenv("PMI_RANK") != nullptr;
}

int threads_per_rank() {
  if (!launched_with_ranks()) return 0;
  int local = 1;
  for (const char* name : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS"})
    if (const char* value = std::getenv(name)) {
      local = std::max(1, std::atoi(value));
      break;
    }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / local);
}

std::unique_ptr<Communicator> join_job([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
  if (!launched_with_ranks()) return std::make_unique<SoloCommunicator>();
#ifdef MRTA_MPI
  return std::make_unique<MpiCommunicator>(argc, argv);
#else
  throw Error("started by an MPI launcher, but this mrta was built without MPI (configure with -DMRTA_MPI=ON and "
              "libopenmpi-dev installed): every rank would run the whole job alone");
#endif
}

}  // namespace mrta::distributed
