// Strong scaling of the distributed Euler rhs (issue 15; built with -DDELA_MPI=ON), all in ONE
// invocation so that a loaded machine slows every configuration alike:
//   mpirun -np 2 build-mpi/bin/bench_euler_mpi_scaling [evals=10] [FILE.geo H]   (default: box 30)
// measures, on the same mesh (fixed and deforming), as threads x ranks:
//   1x1   rank 0 alone, 1 thread (MPI_COMM_SELF; the other ranks sleep, not spin)
//   2x1   rank 0 alone, 2 OpenMP threads
//   1xN   the METIS partition over every rank, 1 thread each (1x2 under mpirun -np 2)
// and prints wall µs per (global) node per rhs, the speed-ups over 1x1, and per rank the owned
// and ghost dofs, neighbour count, messages and halo bytes per rhs evaluation and per step: a
// step of the native 4-stage scheme (transient or euler.steady) is 4 rhs evaluations.
// The 100k-node M6 mesh of the README's scaling note:
//   mpirun -np 2 build-mpi/bin/bench_euler_mpi_scaling 10 input/onera_m6.geo 0.88
#include <mpi.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "euler/distributed_model.hpp"
#include "euler_m6_flow.hpp"
#include "fem/gmsh_simplex.hpp"
#include "fem/mesh_ordering.hpp"
#include "fem/simplex_box.hpp"
#include "parallel/communicator.hpp"

using namespace dela;
using namespace dela::euler;

namespace {

EulerSetup setup_for(fem::SimplexMesh mesh) {
  EulerSetup s;
  s.mesh = std::move(mesh);
  m6_flow(s);
  for (const auto& g : s.mesh.groups)
    if (!s.boundary.count(g)) s.boundary[g] = "farfield";  // the box's faces
  s.motion.amplitude = 0.02;
  s.motion.direction = {1.0, 0.5, 0.2};
  return s;
}

// Wall seconds per rhs evaluation (the slowest rank's), after one warm-up.
double time_rhs(const EulerSetup& s, const parallel::Communicator& comm, int evals, long* halo_bytes) {
  DistributedEulerModel m(s, comm);
  std::vector<double> y(m.size()), f(m.size());
  m.initial_state(y);
  m.rhs(0.1, y, f);
  MPI_Barrier(comm.comm());
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < evals; ++k) m.rhs(0.1, y, f);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / evals;
  if (halo_bytes) {
    *halo_bytes = m.halo_bytes_per_rhs();
    const auto& p = m.part().plan;
    for (int r = 0; r < comm.size(); ++r) {
      if (r == comm.rank())
        std::printf("    rank %d: %d owned, %d ghost dofs (ring 1+2), %zu neighbours, %zu messages and %ld halo "
                    "bytes per rhs, %ld per native 4-stage step\n",
                    r, p.n_owned, p.n_ghost(), p.neighbours.size(), p.neighbours.size(), *halo_bytes,
                    4 * *halo_bytes);
      std::fflush(stdout);
      MPI_Barrier(comm.comm());
    }
  }
  return comm.max(sec);
}

// Ranks other than 0 wait for rank 0's solo measurement without spinning on a core (a
// non-blocking barrier polled with sleeps; rank 0 enters it when it is done).
void sleep_until_rank0_done(const parallel::Communicator& world) {
  MPI_Request req;
  MPI_Ibarrier(world.comm(), &req);
  int done = 0;
  while (!done) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

int main(int argc, char** argv) {
  parallel::MpiSession mpi(argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const parallel::Communicator world, self(MPI_COMM_SELF);
  const int evals = argc > 1 ? std::atoi(argv[1]) : 10;
  fem::SimplexMesh mesh;
  std::string label;
  if (argc > 3) {
    const char* env = std::getenv("DELA_MESH_CACHE");
    const std::filesystem::path cache = env ? env : std::filesystem::temp_directory_path() / "dela_mesh_cache";
    const double h = std::atof(argv[3]);
    // Rank 0 meshes (or finds the cached mesh) first; the others then read the cache.
    if (world.rank() == 0) (void)fem::cached_gmsh(argv[2], {{"h", h}}, cache);
    MPI_Barrier(world.comm());
    mesh = fem::read_simplex_msh(fem::cached_gmsh(argv[2], {{"h", h}}, cache)).mesh;
    fem::reorder_for_locality(mesh);  // as make_euler_model does
    label = std::string(argv[2]) + " h = " + argv[3];
  } else {
    fem::BoxSpec b;
    b.dim = 3;
    b.n = {30, 30, 30};
    b.jitter = 0.2;
    mesh = fem::box_mesh(b);
    label = "3-D box 30^3 x 6 tets";
  }
  EulerSetup s = setup_for(std::move(mesh));
  const double nodes = double(s.mesh.num_dofs);
  if (world.rank() == 0)
    std::printf("%s: %.0f dofs, %d ranks, %d evaluations\n", label.c_str(), nodes, world.size(), evals);
  for (const char* motion : {"none", "deformation"}) {
    s.motion.kind = motion;
    double solo1 = 0, solo2 = 0;
    if (world.rank() == 0) {
      s.threads = 1;
      solo1 = time_rhs(s, self, evals, nullptr);
      s.threads = 2;
      solo2 = time_rhs(s, self, evals, nullptr);
    }
    sleep_until_rank0_done(world);  // rank 0 passes at once
    s.threads = 1;
    if (world.rank() == 0) std::printf("  motion %s, %d ranks x 1 thread:\n", motion, world.size());
    long bytes = 0;
    const double par = time_rhs(s, world, evals, &bytes);
    const long total_bytes = world.sum(bytes);
    if (world.rank() == 0) {
      std::printf("  motion %-11s threads x ranks: 1x1 %.3f us/node/rhs, 2x1 %.3f (speed-up %.2f), 1x%d %.3f "
                  "(speed-up %.2f)\n",
                  motion, 1e6 * solo1 / nodes, 1e6 * solo2 / nodes, solo1 / solo2, world.size(), 1e6 * par / nodes,
                  solo1 / par);
      std::printf("    halo: %ld bytes per rhs over all ranks (%.2f bytes per node), %ld per native 4-stage step\n",
                  total_bytes, double(total_bytes) / nodes, 4 * total_bytes);
    }
  }
  return 0;
}
