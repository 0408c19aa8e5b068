// The coupled system's IMEX split, the Jacobian of its implicit part and the structure's
// stable-step hint (coupled_model.hpp, "Time marching").
//
// IMEX (ARKStep ARK tables): the structure's own dynamics is the stiff, implicit part,
//   f_I = [0 (fluid); v; M^-1 (s F(q) - f(q)) - c v; 0 (mesh); 0 (W_e)],
// and everything the fluid touches is explicit,
//   f_E = [fluid residual; 0; M^-1 F_aero(y); mesh velocities; dW_e/dt],
// so f_I + f_E = f (rhs_staged). The aerodynamic load F_aero depends on the fluid state and
// the wall geometry and stays explicit, like the piston-theory provider in the plate model
// (plate_dynamics.hpp). Offered with the lumped mass only (M^-1 F_aero is then a division and
// the implicit part has a sparse Jacobian); the Jacobian of f_I over the whole state is the
// plate's implicit-part Jacobian in the structure rows and columns and a zero diagonal in every
// other row (the pattern must contain the diagonal).
//
// Stable-step hint: the structure's explicit limit comes from its highest natural frequency,
//   omega_max^2 = lambda_max(M^-1 K0)   (power iteration on the linear stiffness K0 at q = 0),
// which with rotary inertia is of order sqrt(kappa G h / (rho h^3/12)) / h ~ 1/h^2 for thin
// plates; the hint is dt_s = 1/omega_max (omega dt = 1, about a third of RK4's imaginary-axis
// limit 2.83, the same "CFL 1" convention as the fluid's V_i / sum lambda) and
// stable_step = min(fluid, structure); explicit_stable_step, the hint of f_E, is the fluid's.
#include <algorithm>
#include <cmath>

#include "coupled/coupled_model.hpp"
#include "coupled/coupled_steps.hpp"

namespace dela::coupled {

bool CoupledModel::has_split() const {
  return setup_.structure->setup().lumped_mass && dyn_->has_split() && dyn_->has_jacobian(RhsPart::implicit_part);
}

void CoupledModel::rhs_implicit(double t, std::span<const double> y, std::span<double> ydot) {
  std::fill(ydot.begin(), ydot.end(), 0.0);
  dyn_->rhs(t, structure_range_.view(y), {}, structure_range_.view(ydot));
}

void CoupledModel::rhs_explicit(double t, std::span<const double> y, std::span<double> ydot) {
  rhs_staged(t, y, ydot, FreezeMode::evaluate);  // fluid, mesh, F_ (aerodynamic loads), W_e
  const std::size_t n = setup_.structure->num_free();
  auto ys = structure_range_.view(ydot);
  const Eigen::VectorXd& ml = setup_.structure->lumped_mass();
  for (std::size_t i = 0; i < n; ++i) {
    ys[i] = 0.0;
    ys[n + i] = F_(Eigen::Index(i)) / ml(Eigen::Index(i));
  }
}

bool CoupledModel::has_jacobian(RhsPart part) const {
  return part == RhsPart::implicit_part && has_split();
}

CsrMatrix CoupledModel::jacobian_pattern(RhsPart part) const {
  return structure_jacobian_pattern(dyn_->jacobian_pattern(part), std::int64_t(layout_.size()),
                                    std::int64_t(structure_range_.offset), std::int64_t(structure_range_.size));
}

void CoupledModel::jacobian(RhsPart part, double t, std::span<const double> y, CsrMatrix& J) {
  if (J.nnz() == 0) J = jacobian_pattern(part);
  const auto ys = structure_range_.view(y);
  ys_.assign(ys.begin(), ys.end());
  ys_.push_back(0.0);  // the plate model's own W_e (its row is dropped)
  dyn_->jacobian(RhsPart::implicit_part, t, ys_, Jp_);
  structure_jacobian_values(Jp_, std::int64_t(structure_range_.offset), std::int64_t(structure_range_.size), J);
}

double CoupledModel::highest_structural_frequency() const { return highest_frequency(*setup_.structure); }

double highest_frequency(const plate::PlateStructure& s) {
  const plate::SpMat& K = s.linear_stiffness();
  const plate::SpMat& M = s.mass();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Mf;
  const bool lumped = s.setup().lumped_mass;
  if (!lumped) Mf.compute(M);
  const Eigen::Index n = K.rows();
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0), Kx;  // not orthogonal to the top mode
  double lambda = 0.0;
  for (int it = 0; it < 300; ++it) {
    Kx = K * x;
    Eigen::VectorXd z = lumped ? Eigen::VectorXd(Kx.cwiseQuotient(s.lumped_mass())) : Eigen::VectorXd(Mf.solve(Kx));
    const double xMx = lumped ? x.dot(s.lumped_mass().cwiseProduct(x)) : x.dot(M * x);
    const double next = x.dot(Kx) / xMx;  // Rayleigh quotient, a lower bound rising to lambda_max
    x = z / z.norm();
    if (it > 20 && std::abs(next - lambda) < 1e-6 * next) {
      lambda = next;
      break;
    }
    lambda = next;
  }
  return std::sqrt(std::max(lambda, 0.0));
}

double CoupledModel::structure_stable_step() const { return omega_max_ > 0 ? 1.0 / omega_max_ : INFINITY; }

void CoupledModel::fluid_local_steps(double t, std::span<const double> y, std::vector<double>& dt) const {
  mesh_state(y, x_, v_);
  motion_->set(&x_, &v_);
  fluid_->local_time_steps(t, fluid_range_.view(y), dt);
}

double CoupledModel::fluid_stable_step(double t, std::span<const double> y) const {
  std::vector<double> dt;
  fluid_local_steps(t, y, dt);
  return *std::min_element(dt.begin(), dt.end());
}

double CoupledModel::stable_step(double t, std::span<const double> y) const {
  return std::min(fluid_stable_step(t, y), structure_stable_step());
}

}  // namespace dela::coupled
