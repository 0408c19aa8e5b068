// Cost of the Euler model's explicit residual (fluxes, dissipation, boundary conditions, mass
// solve) per node and per rhs evaluation, fixed and deforming mesh, 1 and 2 threads, the time
// per named phase, and the resident memory per node (mesh, model, geometry and work arrays,
// measured as the growth of VmRSS).
//   build/bin/bench_euler_residual [evaluations=20] [box N ...]           3-D jittered box(es) of N^3 x 6 tets
//   build/bin/bench_euler_residual [evaluations=20] geo FILE.geo H ...    gmsh meshes (cached in $DELA_MESH_CACHE)
// e.g. the ONERA M6 sequence: bench_euler_residual 20 geo input/onera_m6.geo 1.37 0.98 0.88
// Also checks that 1 and 2 threads give the same bits.
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "euler/euler_model.hpp"
#include "euler_m6_flow.hpp"
#include "fem/p1_geometry.hpp"
#include "fem/gmsh_simplex.hpp"
#include "fem/mesh_ordering.hpp"
#include "fem/simplex_box.hpp"

using namespace dela;
using namespace dela::euler;

namespace {

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double rss_bytes() {
  std::ifstream in("/proc/self/statm");
  double pages = 0, resident = 0;
  in >> pages >> resident;
  return resident * 4096.0;
}

EulerSetup setup_for(fem::SimplexMesh mesh, bool box) {
  EulerSetup s;
  s.mesh = std::move(mesh);
  s.gamma = 1.4;
  // Mach 0.84 at 3 deg (the M6 case) for gmsh meshes; a skewed flow in the box.
  if (box) {
    s.w_inf = {1.0, 0.8, 0.0, 0.1, 1.0 / 1.4 / 0.4 + 0.5 * 0.65};
    for (const char* g : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}) s.boundary[g] = "farfield";
    s.boundary["zmin"] = "wall";
    s.initial = [](double, const double* x, double* W) {
      const double rho = 1.0 + 0.1 * x[0] * x[1];
      W[0] = rho, W[1] = 0.8 * rho, W[2] = 0.05 * rho * x[2], W[3] = 0.1 * rho;
      W[4] = 1.0 / 1.4 / 0.4 + 0.5 * rho * (0.64 + 0.01 + 0.0025 * x[2] * x[2]);
    };
  } else {
    m6_flow(s);
  }
  s.motion.amplitude = 0.02;
  s.motion.direction = {1.0, 0.5, 0.2};
  return s;
}

// The deforming-mesh geometry of one rhs by the two paths of fem/p1_geometry.hpp, interleaved
// in one process on 1 thread (so that a loaded machine slows both alike): shape-function
// gradients then edge coefficients (cell_geometry + edge_geometry + lumped_mass_rate), against
// moving_geometry (per-slot coefficients from the Jacobian cofactors) + lumped_mass_rate.
void compare_geometry_paths(EulerSetup& s, int evals) {
  s.threads = 1;
  EulerModel m(s);
  std::vector<double> y(m.size()), f(m.size());
  m.initial_state(y);
  m.rhs(0.1, y, f);  // sets the OpenMP thread count of the library's loops to s.threads
  const auto& mesh = m.mesh();
  const auto& g = m.graph();
  std::vector<double> x(mesh.x), v(mesh.x.size());
  for (std::size_t k = 0; k < x.size(); ++k) x[k] += 1e-3 * std::sin(double(k)), v[k] = std::cos(double(k));
  fem::CellGeometry ca, cb;
  fem::EdgeGeometry ea, eb;
  std::vector<double> ra, rb;
  double ta = 0.0, tb = 0.0;
  for (int k = 0; k <= evals; ++k) {
    const double c0 = cpu_seconds();
    fem::cell_geometry(mesh, x, v, ca);
    fem::edge_geometry(mesh, g, ca, ea, false);
    fem::lumped_mass_rate(mesh, g, ca, ra);
    const double c1 = cpu_seconds();
    fem::moving_geometry(mesh, g, x, v, cb, eb, false);
    fem::lumped_mass_rate(mesh, g, cb, rb);
    const double c2 = cpu_seconds();
    if (k > 0) ta += c1 - c0, tb += c2 - c1;  // the first pair warms the caches and allocates
  }
  const double n = double(mesh.num_nodes()) * evals;
  std::printf("  deforming geometry, 1 thread, cpu: gradients + edge pass %.3f us/node, moving_geometry %.3f (ratio %.2f); "
              "%.1f %% of the edges straddle two blocks of %d cells\n",
              1e6 * ta / n, 1e6 * tb / n, tb / ta, 100.0 * double(g.straddle_edge.size()) / double(g.num_edges()),
              g.cell_block);
}

void bench(const std::string& label, fem::SimplexMesh mesh, bool box, int evals) {
  const double rss0 = rss_bytes();
  EulerSetup s = setup_for(std::move(mesh), box);
  const std::size_t nodes = s.mesh.num_nodes();
  std::printf("%s: %zu nodes, %zu cells, %zu boundary faces\n", label.c_str(), nodes, s.mesh.num_cells(),
              s.mesh.num_faces());
  double bytes = 0;
  for (const char* motion : {"none", "deformation"}) {
    s.motion.kind = motion;
    std::vector<double> f1;
    for (int threads : {1, 2}) {
      if (threads == 2 && std::getenv("DELA_BENCH_ONE_THREAD")) continue;  // for profiling
      s.threads = threads;
      EulerModel m(s);
      std::vector<double> y(m.size()), f(m.size());
      m.initial_state(y);
      m.rhs(0.1, y, f);  // warm-up
      if (std::strcmp(motion, "deformation") == 0 && threads == 1) bytes = rss_bytes() - rss0;
      m.reset_timers();
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = cpu_seconds();
      for (int k = 0; k < evals; ++k) m.rhs(0.1, y, f);
      const double cpu = cpu_seconds() - c0;
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      // CPU time summed over the threads: with 1 thread the compute time, whatever else runs on
      // the machine (wall time on a loaded machine also counts the time the thread waited).
      std::printf("  motion %-11s threads %d: %.3f us/node/rhs wall, %.3f cpu  (", motion, threads,
                  1e6 * sec / evals / double(nodes), 1e6 * cpu / evals / double(nodes));
      for (int p = 0; p < num_phases; ++p)
        std::printf("%s %.3f%s", phase_name(p), 1e6 * m.phase_seconds()[std::size_t(p)] / evals / double(nodes),
                    p + 1 < num_phases ? ", " : ")");
      if (threads == 1) f1 = f;
      else std::printf("  %s", f == f1 ? "bit-identical to 1 thread" : "DIFFERS FROM 1 THREAD");
      std::printf("\n");
    }
  }
  std::printf("  resident memory growth %.0f bytes per node (mesh, model, geometry, work arrays; deforming)\n",
              bytes / double(nodes));
  compare_geometry_paths(s, evals);
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // lines appear as they are measured
  const int evals = argc > 1 ? std::atoi(argv[1]) : 20;
  const std::string kind = argc > 2 ? argv[2] : "box";
  if (kind == "geo") {
    if (argc < 5) {
      std::fprintf(stderr, "usage: bench_euler_residual EVALS geo FILE.geo H [H ...]\n");
      return 1;
    }
    const char* env = std::getenv("DELA_MESH_CACHE");
    const std::filesystem::path cache = env ? env : std::filesystem::temp_directory_path() / "dela_mesh_cache";
    for (int a = 4; a < argc; ++a) {
      const double h = std::atof(argv[a]);
      const auto t0 = std::chrono::steady_clock::now();
      auto r = fem::read_simplex_msh(fem::cached_gmsh(argv[3], {{"h", h}}, cache));
      if (!std::getenv("DELA_BENCH_GMSH_ORDER")) fem::reorder_for_locality(r.mesh);  // as make_euler_model does
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      bench(std::string(argv[3]) + " h = " + argv[a] + " (mesh " + std::to_string(int(sec)) + " s)", std::move(r.mesh),
            false, evals);
    }
    return 0;
  }
  std::vector<int> sizes;
  for (int a = 3; a < argc; ++a) sizes.push_back(std::atoi(argv[a]));
  if (sizes.empty()) sizes = {30};
  for (int n : sizes) {
    fem::BoxSpec b;
    b.dim = 3;
    b.n = {n, n, n};
    b.jitter = 0.2;
    bench("3-D box " + std::to_string(n) + "^3 x 6 tets", fem::box_mesh(b), true, evals);
  }
  return 0;
}
