// The steady aeroelastic initial state of the coupled system (Seber & Bendiksen 2008,
// Sec. III.B: "a steady aeroelastic solution first, then an initial velocity in a mode").
//
// Choice: pseudo-time on the WHOLE coupled ODE, with the structure relaxed. The system
//   y' = f(y) - [0; 0; c_r v; 0; 0],   c_r = 2 zeta omega_1   (extra mass-proportional damping)
// is marched by classical RK4 at dt = cfl * min(fluid CFL step, 1/omega_max) from the
// freestream with the structure at rest (the fluid's step alone for a rigid or quasi-static
// structure, below). The fixed points of this system are exactly those of
// the coupled system with v = 0: the fluid steady on the deformed mesh (dU/dt = 0) and the
// structure in static equilibrium under the wall loads (f(q) = F(q, fluid)), with the mesh at
// rest. Marching the one system (not alternating fluid solves and static structure solves)
// keeps the mesh, the nodal volumes (GCL) and the fluid state consistent with each other at
// every step, and needs no transplant of the fluid state onto a re-meshed domain. zeta = 1
// damps the first structural mode critically; the higher modes are barely excited by a
// smooth steady load.
//
// With `local_steps` the rate of each fluid dof's W = U / V is multiplied by dt_i / min dt (the
// fluid CFL-1 steps of the state at the pseudo-step's start, kept through its four stages;
// scale_fluid_rates): the Euler steady solver's local time stepping, a diagonal positive
// preconditioner with the same fixed points. The volumes and the mesh keep the one pseudo-time,
// so the GCL still holds (a uniform flow on the moving mesh stays uniform).
// With `structure = rigid` the structure's rates are zeroed (flat, at rest) and only the fluid
// residual has to fall (at cfl times the fluid's step: the held plate has no step of its own):
// the steady flow around the undeformed wing, the steady aeroelastic
// state of a wing that carries no steady load (symmetric at alpha = 0). The summary then has
// the probe's u_z of the linear static response K0^-1 F to the converged loads: how far the
// held plate is from its equilibrium, in metres.
// With `structure = quasi_static` the structure has no inertia in pseudo-time: it relaxes to its
// static equilibrium under the current loads through K0^-1 (F - f(q)), overdamped, with the time
// constant tau = static_steps pseudo-steps (SteadyStructureRates, coupled_steps.hpp), and the step
// is cfl times the fluid's CFL-1 step alone. For a wing past its flutter boundary, where the
// relaxed structure's pseudo-time flutter can outgrow the extra damping, and for a structure
// whose highest frequency would bound the step. tau must be long against the impulsive start's
// pressure transient, or the wall is driven at a good part of the sound speed: 20 steps
// failed on the coarse M6 at pseudo-step 2 (negative pressure); 200 (the default) converged
// (validation/coupled_onera_m6/README.md, session 16).
// Residuals (both relative, recorded every step):
//   fluid      r_f = dt_f |dU/dt|_2 / |U|_2  (change per CFL-1 step; U the fluid block) over
//              its largest recorded value,
//   structure  r_s = |F - f(q)|_2 / max(|F|_2, |f(q)|_2)  (static residual under the loads).
// Converged when both are below `tolerance`.
// SIGINT/SIGTERM (as the Euler steady solver): checked at every pseudo-step; the march stops
// with Interrupted, and the command exits 128 + signal. The march runs while the model is
// built, before the output folder exists, so there is nothing to write yet.
#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "coupled/coupled_model.hpp"
#include "coupled/coupled_steps.hpp"

namespace dela::coupled {

namespace {

double norm2(std::span<const double> x) {
  double s = 0;
  for (double v : x) s += v * v;
  return std::sqrt(s);
}

}  // namespace

double CoupledModel::lowest_structural_frequency() const { return lowest_frequency(*setup_.structure); }

double lowest_frequency(const plate::PlateStructure& s) {
  const plate::SpMat& K = s.linear_stiffness();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Kf(K);
  const bool lumped = s.setup().lumped_mass;
  auto Mx = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return lumped ? Eigen::VectorXd(s.lumped_mass().cwiseProduct(x)) : Eigen::VectorXd(s.mass() * x);
  };
  Eigen::VectorXd x = Eigen::VectorXd::Ones(K.rows());
  double lambda = 0.0;
  for (int it = 0; it < 500; ++it) {
    const double next = x.dot(K * x) / x.dot(Mx(x));  // Rayleigh quotient, falling to lambda_1
    x = Kf.solve(Mx(x));
    x /= x.norm();
    if (it > 5 && std::abs(next - lambda) < 1e-15 * next) {
      lambda = next;
      break;
    }
    lambda = next;
  }
  return std::sqrt(lambda);
}

double CoupledModel::structure_static_residual(std::span<const double> y, const Eigen::VectorXd& F) const {
  Eigen::VectorXd f;
  const auto& s = *setup_.structure;
  const auto ys = structure_range_.view(y);
  const Eigen::Map<const Eigen::VectorXd> q(ys.data(), Eigen::Index(s.num_free()));
  s.internal_force(q, f);
  const double scale = std::max(F.norm(), f.norm());
  return scale > 0 ? (F - f).norm() / scale : 0.0;
}

void CoupledModel::relax_to_steady(const SteadyOptions& o) {
  y_steady_.clear();
  steady_history_.clear();
  const std::size_t N = layout_.size(), n = setup_.structure->num_free();
  std::vector<double> y(N);
  freestream_state(y, false);  // from rest: the case's initial motion comes after
  const bool rigid = o.structure == SteadyStructure::rigid, quasi_static = o.structure == SteadyStructure::quasi_static;
  SteadyStructureRates structure_rates(*setup_.structure, o.structure, 2.0 * o.zeta * lowest_structural_frequency());
  const BlockHandle fb = fluid_->layout().handle("fluid"), vb = fluid_->layout().handle("volume");
  const std::size_t u0 = fluid_range_.offset + fb.offset, V0 = fluid_range_.offset + vb.offset;
  std::vector<double> dt_local, ratio;
  auto f = [&](const std::vector<double>& yy, std::vector<double>& k) {
    rhs(0.0, yy, k);  // F_: the loads at yy
    structure_rates.apply(structure_range_.view(std::span<const double>(yy)), F_,
                          structure_range_.view(std::span<double>(k)));
    if (o.local_steps) {
      const std::span<const double> cy(yy), ck(k);
      scale_fluid_rates(ratio, fb.components, cy.subspan(u0, fb.size), cy.subspan(V0, vb.size), ck.subspan(V0, vb.size),
                        std::span<double>(k).subspan(u0, fb.size));
    }
  };
  pseudo_time_rk4(
      y, o.max_steps, o.tolerance, steady_history_, f,
      [&](double tt, const std::vector<double>& yy) {
        throw_if_interrupted(0.0);  // once per pseudo-step; the physical time is still t0
        fluid_local_steps(tt, yy, dt_local);
        const double dtf = *std::min_element(dt_local.begin(), dt_local.end());
        if (o.local_steps) local_step_ratios(dt_local, dtf, ratio);
        const double dt = o.cfl * (rigid || quasi_static ? dtf : std::min(dtf, structure_stable_step()));
        structure_rates.set_tau(o.static_steps * dt);
        return std::pair{dtf, dt};
      },
      [&](const std::vector<double>& k1, const std::vector<double>& yy) {
        return norm2(fluid_range_.view(std::span<const double>(k1))) /
               norm2(fluid_range_.view(std::span<const double>(yy)));
      },
      [&](const std::vector<double>& yy) { return structure_static_residual(yy, F_); }, rigid);  // F_ of f(y, k1)
  // F_: the loads of the march's last evaluation, f(y, k1) at the y it returned
  const Eigen::VectorXd qs = structure_rates.static_deflection(structure_range_.view(std::span<const double>(y)), F_);
  steady_static_probe_uz_ = probes_.probe_dof >= 0 ? qs(probes_.probe_dof) : 0.0;
  auto ys = structure_range_.view(std::span<double>(y));
  std::fill(ys.begin() + std::ptrdiff_t(n), ys.end(), 0.0);  // at rest
  work_.view(std::span<double>(y))[0] = 0.0;
  y_steady_ = y;
}

}  // namespace dela::coupled
