// The spring-analogy mesh (fem/spring_mesh.hpp) on the ONERA M6 fluid mesh, without the flow:
//   1. cost: CPU time of the Shepard stencil (once) and of one evaluation (guess + spring
//      weights + sweeps), on 1 and 2 threads, and whether the two give the same bits;
//   2. how far the wing can deflect before the first cell inverts (issue 14, item 5), for a
//      static deflection prescribed on the wall nodes:
//        bending  X = X0 + d (y/b)^2 e_z                                  (d: tip deflection),
//        torsion  X = Q + R_y(theta (y/b)^2) (X0 - Q),  Q = (x_qc(y), y, 0),
//                 x_qc(y) = y tan(30 deg) + c(y)/4,  c(y) = c_r (1 - (1 - taper) y / b)
//                 (rotation about the quarter-chord line, positive nose up),
//      with b, c_r, taper and the sweep of input/onera_m6.geo (AGARD AR-138). The far field and
//      the symmetry plane are fixed (prescribed class 1), as in the coupled model. The interior
//      moves as in the coupled model: the deflection parameter s (d or theta) is the time, the
//      wall has the velocity dX/ds, and the free nodes are marched with dx_f/ds = J^n(g) (RK2
//      midpoint); after each step SpringMesh::check_cells throws at the first inverted or
//      degenerate cell. A failed step is retried from the last good state with a tenth of the
//      step, down to the resolution. Rows: the wall alone (interior fixed), the Shepard guess
//      alone (0 sweeps), plain springs, and the corrected (linear-precision) springs, 3 sweeps.
//   build/bin/bench_coupled_spring_m6 [CASE=validation/euler_onera_m6/onera_m6_2308.cfg] [section.key=value ...]
// The case only supplies the mesh ([euler_mesh]; euler_mesh.h = 1.37 is the coarse 30k mesh).
#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/case_runner.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "euler/euler_config.hpp"
#include "fem/spring_mesh.hpp"

using namespace dela;

namespace {

constexpr double kPi = 3.14159265358979323846;
// Planform of input/onera_m6.geo (Schmitt & Charpin, AGARD AR-138, 1979).
constexpr double kRootChord = 0.8059, kSpan = 1.1963, kTaper = 0.562, kSweepDeg = 30.0;

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

enum class Shape { bending, torsion };

// Position and velocity d/ds of a wall node at reference x0 for the parameter s.
void wall_motion(Shape shape, const double* x0, double s, double* x, double* v) {
  const double eta2 = (x0[1] / kSpan) * (x0[1] / kSpan);
  if (shape == Shape::bending) {
    x[0] = x0[0], x[1] = x0[1], x[2] = x0[2] + s * eta2;
    v[0] = 0, v[1] = 0, v[2] = eta2;
    return;
  }
  const double chord = kRootChord * (1.0 - (1.0 - kTaper) * x0[1] / kSpan);
  const double xq = x0[1] * std::tan(kSweepDeg * kPi / 180.0) + 0.25 * chord;
  const double a = s * eta2, c = std::cos(a), sn = std::sin(a), dx = x0[0] - xq, dz = x0[2];
  x[0] = xq + c * dx + sn * dz, x[1] = x0[1], x[2] = -sn * dx + c * dz;  // nose (dx < 0) up for a > 0
  v[0] = eta2 * (-sn * dx + c * dz), v[1] = 0, v[2] = eta2 * (-c * dx - sn * dz);
}

struct Marcher {
  const fem::SimplexMesh& m;
  const fem::SpringMesh& springs;
  const std::vector<int>& cls;
  bool move_interior;
  Shape shape;
  std::vector<double> vp, v, vh, xh;
  double where[3] = {0, 0, 0};  // centroid (reference positions) of the first inverted cell

  // Prescribed positions at s into x, their velocities into vp.
  void place(double s, std::vector<double>& x) {
    const auto& pres = springs.prescribed_nodes();
    vp.assign(3 * pres.size(), 0.0);
    for (std::size_t p = 0; p < pres.size(); ++p) {
      const std::size_t n = std::size_t(pres[p]);
      if (cls[n] == 0) wall_motion(shape, &m.x[3 * n], s, &x[3 * n], &vp[3 * p]);
    }
  }
  void rate(double s, std::vector<double>& x, std::vector<double>& out) {
    place(s, x);
    if (move_interior)
      springs.velocities(x, vp, out);
    else
      out.assign(x.size(), 0.0);
  }
  // x at s to x at s + h (RK2 midpoint).
  void step(double s, double h, std::vector<double>& x) {
    rate(s, x, v);
    xh = x;
    for (int f : springs.free_nodes())
      for (std::size_t k = 0; k < 3; ++k) xh[3 * std::size_t(f) + k] += 0.5 * h * v[3 * std::size_t(f) + k];
    rate(s + 0.5 * h, xh, vh);
    for (int f : springs.free_nodes())
      for (std::size_t k = 0; k < 3; ++k) x[3 * std::size_t(f) + k] += h * vh[3 * std::size_t(f) + k];
    place(s + h, x);
  }
  // The largest |s| (in the direction of sign) reached with no inverted cell, to `resolution`.
  double first_inversion(int sign, double h0, double resolution, double s_max) {
    std::vector<double> x = m.x, good;
    double s = 0, h = h0;
    while (h >= resolution && s < s_max) {
      good = x;
      try {
        step(sign * s, sign * h, x);
        springs.check_cells(x, sign * (s + h));
        s += h;
      } catch (const RecoverableStateError&) {
        std::size_t worst = 0;
        for (std::size_t c = 1; c < m.num_cells(); ++c)
          if (fem::cell_measure(m, x, c) < fem::cell_measure(m, x, worst)) worst = c;
        for (std::size_t k = 0; k < 3; ++k) {
          where[k] = 0;
          for (int a = 0; a < 4; ++a) where[k] += 0.25 * m.x[3 * std::size_t(m.cell(worst)[a]) + k];
        }
        x = good;
        h /= 10;
      }
    }
    return s;
  }
};

}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : "validation/euler_onera_m6/onera_m6_2308.cfg";
  std::vector<std::string> ov;
  for (int i = 2; i < argc; ++i) ov.push_back(argv[i]);
  RawConfig raw = RawConfig::from_file(file);
  raw.apply_overrides(ov);
  const Config c = load_case(raw);
  const fem::SimplexMesh m = euler::make_euler_setup(c).mesh;
  if (m.dim != 3) throw std::runtime_error("bench_coupled_spring_m6: a 3-D mesh is needed");
  const int wall = m.group_index("wall");
  if (wall < 0) throw std::runtime_error("bench_coupled_spring_m6: the mesh has no group 'wall'");
  // Classes as in the coupled model: wall 0, every other boundary node 1 (fixed), interior free.
  std::vector<int> cls(m.num_nodes(), -1);
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) cls[std::size_t(m.face(f)[k])] = 1;
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    if (m.face_group[f] == wall)
      for (int k = 0; k < 3; ++k) cls[std::size_t(m.face(f)[k])] = 0;
  std::size_t nw = 0;
  for (int k : cls) nw += k == 0;

  // 1. Cost.
  std::printf("mesh %s: %zu nodes, %zu cells, %zu wall nodes\n", file.c_str(), m.num_nodes(), m.num_cells(), nw);
  std::vector<double> v1, v2;
  for (int threads : {1, 2}) {
    fem::SpringMeshOptions o;
    o.threads = threads;
    double t0 = cpu_seconds();
    const fem::SpringMesh s(m, cls, o);
    const double t_build = cpu_seconds() - t0;
    Marcher mr{m, s, cls, true, Shape::bending, {}, {}, {}, {}};
    std::vector<double> x = m.x;
    mr.place(1e-4 * kRootChord, x);  // a slightly deflected wall, reference interior
    const int evals = 20;
    t0 = cpu_seconds();
    for (int k = 0; k < evals; ++k) s.velocities(x, mr.vp, threads == 1 ? v1 : v2);
    const double t_eval = (cpu_seconds() - t0) / evals;
    t0 = cpu_seconds();
    for (int k = 0; k < evals; ++k) s.check_cells(x, 0.0);
    const double t_check = (cpu_seconds() - t0) / evals;
    std::printf("threads %d: CPU stencil (once) %.1f ms | velocities %.2f ms/evaluation (%.0f ns per free node) | "
                "check_cells %.2f ms\n",
                threads, 1e3 * t_build, 1e3 * t_eval, 1e9 * t_eval / double(s.free_nodes().size()), 1e3 * t_check);
  }
  std::printf("1 and 2 threads give the same bits: %s\n",
              v1.size() == v2.size() && std::memcmp(v1.data(), v2.data(), v1.size() * sizeof(double)) == 0 ? "yes"
                                                                                                          : "NO");

  // 2. Deflection before the first inverted cell.
  struct Row {
    const char* name;
    bool move;
    int sweeps;
    bool corrected;
  };
  const Row rows[] = {{"wall only (interior fixed)", false, 0, false},
                      {"Shepard guess only (0 sweeps)", true, 0, true},
                      {"plain springs, 3 sweeps", true, 3, false},
                      {"corrected springs, 3 sweeps", true, 3, true}};
  const double ct = kRootChord * kTaper;
  std::printf("\nfirst inverted cell (resolution 0.001 c_r in bending, 0.05 deg in torsion):\n");
  std::string places;
  std::printf("| motion of the interior | bending up: d/c_r | bending down: d/c_r | torsion nose up: deg (TE dz/c_r) "
              "| torsion nose down: deg (TE dz/c_r) |\n|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    fem::SpringMeshOptions o;
    o.sweeps = r.sweeps, o.linear_precision = r.corrected;
    const fem::SpringMesh s(m, cls, o);
    std::printf("| %s", r.name);
    for (Shape shape : {Shape::bending, Shape::torsion})
      for (int sign : {1, -1}) {
        Marcher mr{m, s, cls, r.move, shape, {}, {}, {}, {}};
        if (shape == Shape::bending) {
          const double d = mr.first_inversion(sign, 0.01 * kRootChord, 0.001 * kRootChord, 5 * kRootChord);
          std::printf(" | %.3f", d / kRootChord);
        } else {
          const double deg = kPi / 180.0;
          const double th = mr.first_inversion(sign, 0.5 * deg, 0.05 * deg, 80 * deg);
          std::printf(" | %.2f (%.3f)", th / deg, 0.75 * ct * std::sin(th) / kRootChord);
        }
        std::fflush(stdout);
        char buf[160];
        std::snprintf(buf, sizeof buf, "  %s, %s %s: cell centred at x = %.3f, y/b = %.3f, z = %.4f m\n", r.name,
                      shape == Shape::bending ? "bending" : "torsion", sign > 0 ? "+" : "-", mr.where[0],
                      mr.where[1] / kSpan, mr.where[2]);
        places += buf;
      }
    std::printf(" |\n");
  }
  std::printf("\nwhere (reference centroid of the smallest cell at the first failed step):\n%s", places.c_str());
  return 0;
}
