#pragma once
// The sweep over MPI (`mpirun -np K swarmform bench ...`, docs/bench.md): the only code that sees
// MPI. Built when CMake finds MPI (option SWARMFORM_WITH_MPI); otherwise startMpi() says so.
#include <memory>

#include "benchmark/sweep_transport.h"

namespace swarmform::benchmark {

// True when this binary was built with MPI.
bool mpiBuilt();
// True when the process was started by an MPI launcher (mpirun / mpiexec / srun with PMI): the
// environment has OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK.
bool mpiLaunched();

// Initialises MPI (threads: only the calling thread talks) and returns the world communicator as a
// transport; destroying it finalises MPI. Throws core::InputError when the build has no MPI.
std::unique_ptr<SweepTransport> startMpi();

}  // namespace swarmform::benchmark
