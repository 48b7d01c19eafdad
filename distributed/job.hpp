// The job this process belongs to: MPI's world when mrta was built with MPI
// (MRTA_MPI) and started by an MPI launcher (mpirun, mpiexec, Slurm's srun),
// else a job of one rank. A plain start never initialises MPI, so the CLI's
// single-process commands start as fast with MPI built in as without.
#pragma once

#include <memory>

#include "distributed/communicator.hpp"

namespace mrta::distributed {

bool built_with_mpi();
// Started by an MPI launcher for more than one rank (its environment variables say so).
bool launched_with_ranks();

// Threads for each rank when the user leaves it to mrta (--threads 0): all
// cores alone, else this node's cores over its ranks (OMPI_COMM_WORLD_LOCAL_SIZE,
// MPI_LOCALNRANKS), at least 1. 0 means all cores.
int threads_per_rank();

// Started by a launcher with more than one rank but built without MPI: mrta::Error
// (each rank would otherwise run the whole job alone and overwrite the others' files).
std::unique_ptr<Communicator> join_job(int& argc, char**& argv);

}  // namespace mrta::distributed
