// Cost of one coupled rhs (models/coupled) split into its parts, measured inside the same
// evaluations (CoupledModel::time_parts):
//   wall      wall positions/velocities from the structure through the surface map,
//   mesh      the spring-analogy sweeps (mesh velocities),
//   fluid     the Euler ALE residual and mass solve,
//   loads     wall pressure at the 13 Gauss points to follower loads,
//   structure the plate rhs (internal forces, M^-1) and the power of the loads.
// The coupling (wall + loads) is to cost <= 25 % of the fluid (issue 14). Second part: how far
// the spring mesh lets the wall move before the first cell inverts ("tip deflection before
// inversion"): the plate is pushed quasi-statically in its first mode, the mesh block marched
// by RK2 with the spring velocities, until SpringMesh::check_cells throws.
//   build/bin/bench_coupled_split [CASE=input/coupled_panel_euler.cfg] [evaluations=50] [section.key=value ...]
// Use euler.threads = 1 on a shared machine (the case file's default).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/case_runner.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "coupled/coupled_config.hpp"
#include "plate_fe/modes.hpp"

using namespace dela;

int main(int argc, char** argv) {
  std::string file = argc > 1 ? argv[1] : "input/coupled_panel_euler.cfg";
  const int evals = argc > 2 ? std::atoi(argv[2]) : 50;
  std::vector<std::string> ov;
  for (int i = 3; i < argc; ++i) ov.push_back(argv[i]);
  RawConfig raw = RawConfig::from_file(file);
  raw.apply_overrides(ov);
  const Config c = load_case(raw);
  auto m = coupled::make_coupled_model(c);
  std::vector<double> y(m->size()), ydot(m->size());
  m->initial_state(y);
  // A moving, deflected state: march 20 RK-Euler steps of the case's initial motion.
  const double dt = 0.5 * m->stable_step(0, y);
  for (int k = 0; k < 20; ++k) {
    m->rhs(0, y, ydot);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] += dt * ydot[i];
  }
  std::printf("case %s: %zu fluid nodes, %zu structural free dofs, %zu mesh nodes, state %zu\n", file.c_str(),
              m->fluid().mesh().num_nodes(), m->structure().structure().num_free(), m->springs().free_nodes().size(),
              y.size());
  coupled::CoupledModel::CostSplit cs;
  m->time_parts(&cs);
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < evals; ++k) m->rhs(0, y, ydot);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / evals;
  m->time_parts(nullptr);
  const double n = double(cs.evals);
  std::printf("per rhs: total %.3f ms | fluid %.3f | structure %.3f | mesh %.3f | wall (map) %.3f | loads %.3f ms\n",
              1e3 * total, 1e3 * cs.fluid / n, 1e3 * cs.structure / n, 1e3 * cs.mesh / n, 1e3 * cs.wall / n,
              1e3 * cs.loads / n);
  const double coupling = (cs.wall + cs.loads) / cs.fluid;
  std::printf("coupling (wall + loads) / fluid = %.1f %% (target <= 25 %%); mesh / fluid = %.1f %%; structure / fluid = "
              "%.1f %%\n",
              100 * coupling, 100 * cs.mesh / cs.fluid, 100 * cs.structure / cs.fluid);

  // Deflection before inversion: q = A phi_1 (phi_1 scaled to max |u_z| = 1), A' = rate, the
  // mesh block marched with its own rhs (RK2), the fluid block ignored.
  const auto& s = m->structure().structure();
  const plate::Modes md = plate::natural_modes(s, 1);
  Eigen::VectorXd phi = md.shapes[0];
  double pmax = 0;
  for (std::size_t i = 0; i < s.mesh().num_nodes(); ++i)
    if (s.free_index(int(i), 2) >= 0) pmax = std::max(pmax, std::abs(phi(s.free_index(int(i), 2))));
  phi /= pmax;
  const double chord = c.real("plate_fe.root_chord"), rate = 1.0;  // [m/s] of the largest u_z
  m->initial_state(y);
  const std::size_t nf = s.num_free();
  const auto sr = m->structure_range();
  const auto mb = m->mesh_block();
  const double h = 2e-3 * chord / rate;  // 500 steps per chord of deflection
  std::vector<double> y1, x, v;
  double A = 0;
  for (int sign : {1, -1}) {
    m->initial_state(y);
    A = 0;
    try {
      for (int k = 0; k < 100000; ++k) {
        auto set = [&](std::vector<double>& yy, double a) {
          for (std::size_t i = 0; i < nf; ++i) yy[sr.offset + i] = a * phi(Eigen::Index(i)), yy[sr.offset + nf + i] = sign * rate * phi(Eigen::Index(i));
        };
        set(y, A);
        m->mesh_state(y, x, v);
        m->springs().check_cells(x, A);
        y1 = y;
        for (std::size_t i = 0; i < mb.size; ++i) y1[mb.offset + i] = y[mb.offset + i] + 0.5 * h * v[3 * std::size_t(m->springs().free_nodes()[i / 3]) + i % 3];
        set(y1, A + 0.5 * h * sign * rate);
        m->mesh_state(y1, x, v);
        for (std::size_t i = 0; i < mb.size; ++i) y[mb.offset + i] += h * v[3 * std::size_t(m->springs().free_nodes()[i / 3]) + i % 3];
        A += h * sign * rate;
      }
    } catch (const RecoverableStateError& e) {
      std::printf("first inverted cell at max |u_z| = %.4f chords (%s side): %s\n", std::abs(A) / chord,
                  sign > 0 ? "into the fluid" : "away from the fluid", e.what());
    }
  }
  return 0;
}
