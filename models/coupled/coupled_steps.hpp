// Steps 1 and 4 of the coupled rhs (coupled_model.hpp) and the history and summary values,
// written once for the serial model and the distributed one (distributed_model.hpp), which
// differ only in where the values live.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/SparseCholesky>

#include "core/errors.hpp"
#include "core/model.hpp"
#include "core/sparse.hpp"
#include "coupled/surface_map.hpp"
#include "plate_fe/surface.hpp"

namespace dela::coupled {

// Step 1: for every prescribed node p with wall_of_prescribed[p] >= 0, its point on the
// structure's surface at (q, qd): set(p, plate::SurfacePoint).
template <class Vec, class Set>
void wall_points(const plate::PlateStructure& s, const SurfaceMap& map, const std::vector<int>& wall_of_prescribed,
                 const Vec& q, const Vec& qd, Set&& set) {
  for (std::size_t p = 0; p < wall_of_prescribed.size(); ++p) {
    const int w = wall_of_prescribed[p];
    if (w < 0) continue;
    const WallNodeMap& wm = map.wall_nodes()[std::size_t(w)];
    set(p, plate::surface_point(s, std::size_t(wm.element), wm.A, wm.z, q, qd));
  }
}

// Step 4: F = the follower loads of dp = p_lower - p_upper per Gauss point, the P1 pressure of
// a side with fluid being face_pressure(e, g, side, map.gauss(e, g, side)) and side_pressure
// otherwise.
template <class Vec, class FacePressure>
void follower_loads(const plate::PlateStructure& s, const SurfaceMap& map, const std::array<double, 2>& side_pressure,
                    const Vec& q, FacePressure&& face_pressure, Eigen::VectorXd& F) {
  F.setZero(Eigen::Index(s.num_free()));
  const std::size_t ng = map.gauss_per_element();
  std::vector<double> dp(ng);
  for (std::size_t e = 0; e < s.mesh().num_elements(); ++e) {
    for (std::size_t g = 0; g < ng; ++g) {
      double ps[2];
      for (int side = 0; side < 2; ++side) {
        const GaussFaceMap& gm = map.gauss(e, g, side);
        ps[side] = gm.face < 0 ? side_pressure[std::size_t(side)] : face_pressure(e, g, side, gm);
      }
      dp[g] = ps[1] - ps[0];  // lower - upper, along the current normal
    }
    plate::add_pressure_loads(s, e, q, dp, F);
  }
}

// The pseudo-time march of the steady aeroelastic start (steady_state.cpp), shared by the
// serial and the distributed model: classical RK4 on the relaxed system y' = f(y) from y,
// with per step
//   step_sizes(t, y) -> {dt_f, dt}   the fluid's CFL-1 step and the pseudo-time step,
//   fluid_change(k1, y) -> |dU/dt|_2 / |U|_2 of the fluid block,
//   structure_residual(y) -> r_s   (after f(y, k1), so a model may reuse that evaluation),
// the record {step, t, r_f / max r_f, r_s} appended to `history` (r_f itself while max r_f is
// below kSteadyRoundoff: a fluid steady from the start has nothing to fall from). Returns at
// the first step where both residuals are below `tolerance` (the fluid's alone with
// `fluid_only`; y then holds that state); throws SolverError after max_steps + 1 steps, and
// for a non-physical state (RecoverableStateError: the fixed-step march cannot retry it).
// A progress line on stderr every kSteadyProgressS seconds of wall time (the march runs while
// the model is built, before the run's own progress lines).
// 16 eps: the freestream over the flat wall of the coupled box changes by 1.7e-16 of |U| per
// CFL-1 step.
inline constexpr double kSteadyRoundoff = 16 * std::numeric_limits<double>::epsilon();
inline constexpr double kSteadyProgressS = 10.0;
template <class Record, class Rhs, class StepSizes, class FluidChange, class StructureResidual>
void pseudo_time_rk4(std::vector<double>& y, long max_steps, double tolerance, std::vector<Record>& history,
                     Rhs&& f, StepSizes&& step_sizes, FluidChange&& fluid_change,
                     StructureResidual&& structure_residual, bool fluid_only = false) {
  const std::size_t N = y.size();
  std::vector<double> k1(N), k2(N), k3(N), k4(N), yt(N);
  double rf_max = 0.0, t = 0.0;
  long step = 0;
  using Clock = std::chrono::steady_clock;
  const auto t_start = Clock::now();
  auto next_report = t_start + std::chrono::duration<double>(kSteadyProgressS);
  try {
    for (; step <= max_steps; ++step) {
      const auto [dtf, dt] = step_sizes(t, y);
      f(y, k1);
      const double rf = dtf * fluid_change(k1, y);
      rf_max = std::max(rf_max, rf);
      const double rs = structure_residual(y);
      history.push_back({step, t, rf_max < kSteadyRoundoff ? rf : rf / rf_max, rs});
      if (history.back().fluid_residual < tolerance && (rs < tolerance || fluid_only)) return;
      if (Clock::now() >= next_report) {
        next_report += std::chrono::duration<double>(kSteadyProgressS);
        std::clog << "[dela] steady start: pseudo-step " << step << ", pseudo-time " << t << " s, fluid residual "
                  << history.back().fluid_residual << ", structure residual " << rs << " (tolerance " << tolerance
                  << (fluid_only ? ", fluid only" : "") << ", "
                  << std::chrono::duration<double>(Clock::now() - t_start).count() << " s)" << std::endl;
      }
      for (std::size_t i = 0; i < N; ++i) yt[i] = y[i] + 0.5 * dt * k1[i];
      f(yt, k2);
      for (std::size_t i = 0; i < N; ++i) yt[i] = y[i] + 0.5 * dt * k2[i];
      f(yt, k3);
      for (std::size_t i = 0; i < N; ++i) yt[i] = y[i] + dt * k3[i];
      f(yt, k4);
      for (std::size_t i = 0; i < N; ++i) y[i] += dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
      t += dt;
    }
  } catch (const RecoverableStateError& e) {
    // exit 2 at the physical time 0, not an internal error
    throw SolverError("coupled steady start failed at pseudo-step " + std::to_string(step) + " (pseudo-time " +
                          std::to_string(t) + " s): " + e.what() + "; try a smaller coupled.steady_cfl",
                      0.0);
  }
  const auto& last = history.back();
  throw SolverError("coupled steady state not converged after " + std::to_string(max_steps) +
                        " steps: fluid residual " + std::to_string(last.fluid_residual) + ", structure residual " +
                        std::to_string(last.structure_residual) + " (tolerance " + std::to_string(tolerance) + ")",
                    t);
}

// What the structure does in the steady march (coupled.steady_structure):
//   relax         its own dynamics with extra mass-proportional damping c_r = 2 zeta omega_1:
//                 v' -= c_r v;
//   rigid         held flat and at rest: q' = v' = 0;
//   quasi_static  its inertia replaced by an overdamped relaxation preconditioned by the linear
//                 stiffness K0 (factored once), with tau = static_steps pseudo-steps:
//                   q' = v,   eps v' = K0^-1 (F - f(q)) / tau - v,   eps = tau / 8,
//                 i.e. eps tau q'' + tau q' = K0^-1 (F - f(q)): every mode the same overdamped
//                 oscillator in pseudo-time (damping ratio sqrt(tau / eps) / 2 = 1.41, roots
//                 -1.17 / tau and -6.8 / tau), whatever the structure's frequencies, so the
//                 march takes the fluid's step (no 1 / omega_max bound) and there is no
//                 flutter to outgrow. The fixed points are those of the coupled system:
//                 v = 0, f(q) = F, the fluid steady. q' = v keeps the wall's position and its
//                 velocity (which the mesh and the fluid see) consistent, as in the other
//                 modes. Below static divergence (K0^-1 dF/dq < 1) it converges; the
//                 aerodynamic damping the moving wall feels only slows it.
enum class SteadyStructure { relax, rigid, quasi_static };
class SteadyStructureRates {
 public:
  // For `s` (the structure's free dofs); rigid and quasi_static factor K0.
  SteadyStructureRates(const plate::PlateStructure& s, SteadyStructure mode, double c_r) : s_(&s), mode_(mode), cr_(c_r) {
    if (mode != SteadyStructure::relax) K0_.compute(s.linear_stiffness());
  }
  // The static deflection of the steady start, from the state ys the march returned and its
  // loads F: rigid, K0^-1 F (where the held plate would go: how far it is from equilibrium);
  // otherwise the marched q itself.
  Eigen::VectorXd static_deflection(std::span<const double> ys, const Eigen::VectorXd& F) const {
    if (mode_ == SteadyStructure::rigid) return K0_.solve(F);
    return Eigen::Map<const Eigen::VectorXd>(ys.data(), Eigen::Index(s_->num_free()));
  }
  // The pseudo-time constant of this step (quasi_static), from its step size.
  void set_tau(double tau) { tau_ = tau; }
  // ys = (q, v) of the state, F its loads, k = (q', v') of the coupled rhs at it, changed in
  // place.
  void apply(std::span<const double> ys, const Eigen::VectorXd& F, std::span<double> k) const {
    const std::size_t n = s_->num_free();
    switch (mode_) {
      case SteadyStructure::relax:
        for (std::size_t i = 0; i < n; ++i) k[n + i] -= cr_ * ys[n + i];
        break;
      case SteadyStructure::rigid:
        std::fill_n(k.begin(), 2 * n, 0.0);
        break;
      case SteadyStructure::quasi_static: {
        const Eigen::Map<const Eigen::VectorXd> q(ys.data(), Eigen::Index(n));
        s_->internal_force(q, f_);
        const Eigen::VectorXd r = K0_.solve(F - f_);
        const double eps = tau_ / 8.0;
        for (std::size_t i = 0; i < n; ++i) k[n + i] = (r(Eigen::Index(i)) / tau_ - ys[n + i]) / eps;
        break;
      }
    }
  }

 private:
  const plate::PlateStructure* s_;
  SteadyStructure mode_;
  double cr_, tau_ = 1.0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> K0_;
  mutable Eigen::VectorXd f_;
};

// Local pseudo-time steps of the steady start: ratio[i] = dt[i] / min_j dt_j from the fluid's
// CFL-1 steps dt (one per dof; `dt_min` the smallest over every rank), and the rate of each
// dof's W = U / V multiplied by them. With U = V W (mass-weighted unknowns U, nv per dof,
// dof-major, and nodal volumes V) the rate U' = V' W + V W' is rewritten as
//   U' <- V' W + ratio (U' - V' W),   W = U / V,
// so that the volumes and the mesh keep the one pseudo-time (V' is the mesh's GCL rate) and
// only the residual is scaled: a uniform flow on a moving mesh stays uniform (scaling U' as a
// whole would not), and at a fixed point (V' = 0) nothing changes.
inline void local_step_ratios(const std::vector<double>& dt, double dt_min, std::vector<double>& ratio) {
  ratio.resize(dt.size());
  for (std::size_t i = 0; i < dt.size(); ++i) ratio[i] = dt[i] / dt_min;
}
inline void scale_fluid_rates(const std::vector<double>& ratio, std::size_t nv, std::span<const double> U,
                              std::span<const double> V, std::span<const double> Vdot, std::span<double> k) {
  for (std::size_t i = 0; i < ratio.size(); ++i)
    for (std::size_t c = 0; c < nv; ++c) {
      const double gcl = Vdot[i] * U[i * nv + c] / V[i];
      k[i * nv + c] = gcl + ratio[i] * (k[i * nv + c] - gcl);
    }
}

// The IMEX split's Jacobian of f_I over a state of N values (coupled_split.cpp): the plate's
// implicit-part pattern P ((2 ns' + 1) square, its last row W_e dropped) in the ns rows of the
// structure block at offset s0, and a zero diagonal in every other row. ns = 0 (a rank that
// does not own the structure): the zero diagonal only.
inline CsrMatrix structure_jacobian_pattern(const CsrMatrix& P, std::int64_t N, std::int64_t s0, std::int64_t ns) {
  CsrMatrix J;
  J.rows = J.cols = N;
  J.row_ptr.push_back(0);
  for (std::int64_t r = 0; r < N; ++r) {
    if (r >= s0 && r < s0 + ns)
      for (std::int64_t k = P.row_ptr[r - s0]; k < P.row_ptr[r - s0 + 1]; ++k) J.col_idx.push_back(P.col_idx[k] + s0);
    else
      J.col_idx.push_back(r);
    J.row_ptr.push_back(std::int64_t(J.col_idx.size()));
  }
  J.values.assign(J.col_idx.size(), 0.0);
  return J;
}
// The values of the plate's Jacobian Jp into J (structure_jacobian_pattern), zero elsewhere.
inline void structure_jacobian_values(const CsrMatrix& Jp, std::int64_t s0, std::int64_t ns, CsrMatrix& J) {
  std::fill(J.values.begin(), J.values.end(), 0.0);
  for (std::int64_t r = 0; r < ns; ++r) {
    const std::int64_t a = Jp.row_ptr[r], b = J.row_ptr[r + s0];
    for (std::int64_t k = 0; k < Jp.row_ptr[r + 1] - a; ++k) J.values[std::size_t(b + k)] = Jp.values[std::size_t(a + k)];
  }
}

// The plate's u_z probes of the history: the probe node and the second point (free dofs, -1:
// none).
struct UzProbes {
  int probe_dof = -1, point_dof = -1;
};

// The history columns: T, U, E_tot, W_e, E_tot - W_e [, u_z at the probe] [, u_z at the point].
inline std::vector<std::string> diagnostic_columns(const UzProbes& pr) {
  std::vector<std::string> n = {"T [J]", "U [J]", "E_tot [J]", "W_e [J]", "E_tot - W_e [J]"};
  if (pr.probe_dof >= 0) n.push_back("probe_uz [m]");
  if (pr.point_dof >= 0) n.push_back("point_uz [m]");
  return n;
}
// ys: the structure block (q, v).
inline void diagnostic_values(double T, double U, double We, const UzProbes& pr, std::span<const double> ys,
                              std::span<double> out) {
  out[0] = T, out[1] = U, out[2] = T + U, out[3] = We, out[4] = T + U - We;
  std::size_t k = 5;
  if (pr.probe_dof >= 0) out[k++] = ys[std::size_t(pr.probe_dof)];
  if (pr.point_dof >= 0) out[k] = ys[std::size_t(pr.point_dof)];
}
// The summary from the diagnostics d, the map and the stable-step hints.
inline void summarize_run(std::span<const double> d, const UzProbes& pr, const SurfaceMap& map, double dt_fluid,
                          double dt_structure, double omega_max, Summary& s) {
  s["E_tot"] = d[2];
  s["W_e"] = d[3];
  s["E_tot_minus_W_e"] = d[4];
  s["map_worst_node_distance"] = map.worst_node_distance();
  s["map_worst_gauss_distance"] = map.worst_gauss_distance();
  s["dt_hint_fluid"] = dt_fluid;
  s["dt_hint_structure"] = dt_structure;
  s["omega_max"] = omega_max;
  if (pr.probe_dof >= 0) s["probe_uz"] = d[5];
  if (pr.point_dof >= 0) s["point_uz"] = d[pr.probe_dof >= 0 ? 6 : 5];
  s.declare({"dt_hint_fluid", "dt_hint_structure", "omega_max"}, SummaryKind::diagnostic);
  s.declare("map_worst_node_distance", SummaryKind::diagnostic);
  s.declare("map_worst_gauss_distance", SummaryKind::diagnostic);
}

}  // namespace dela::coupled
