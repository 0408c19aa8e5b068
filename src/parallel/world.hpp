// The ranks of `mpirun -np N build-mpi/bin/dela run CASE.cfg` (issue 15). MPI is started on
// first use, and only when the process was launched by an MPI starter (OpenMPI's
// OMPI_COMM_WORLD_SIZE, or PMI_SIZE / PMIX_RANK), so a plain `dela run` never touches MPI;
// MPI_Finalize runs at exit. On ranks other than 0, stdout and stderr go to /dev/null from
// then on: every error of a distributed run is agreed by all ranks (collective.hpp), so rank 0
// prints the one line for all of them.
#pragma once

#include "parallel/communicator.hpp"

namespace dela::parallel {

// MPI_COMM_WORLD of a launch on more than one rank; nullptr for a serial process (not launched
// by mpirun, or -np 1).
const Communicator* launched_world();

}  // namespace dela::parallel
