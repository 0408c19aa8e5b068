#include "parallel/world.hpp"

#include <cstdio>
#include <cstdlib>
#include <memory>

namespace dela::parallel {

namespace {

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

void finalize() {
  int done = 0;
  MPI_Finalized(&done);
  if (!done) MPI_Finalize();
}

}  // namespace

const Communicator* launched_world() {
  static const std::unique_ptr<Communicator> world = []() -> std::unique_ptr<Communicator> {
    if (!launched_by_mpi()) return nullptr;
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) {
      MPI_Init(nullptr, nullptr);
      std::atexit(finalize);
    }
    auto w = std::make_unique<Communicator>(MPI_COMM_WORLD);
    if (w->size() < 2) return nullptr;
    if (w->rank() != 0) {
      (void)std::freopen("/dev/null", "w", stdout);
      (void)std::freopen("/dev/null", "w", stderr);
    }
    return w;
  }();
  return world.get();
}

}  // namespace dela::parallel
