// Plate dynamics as a first-order ODE for the integrators (DESIGN.md, "The ODE contract"):
//   q' = v,
//   v' = M^-1 [ s(t) F(q) - f(q) ] - c v,        (c: mass-proportional damping)
//   W_e' = s(t) F(q) . v                          (work of the external forces),
// with f(q) = dU/dq the internal force of the chosen model (linear, corotational,
// von-karman-global), F the external load at load factor 1 (follower pressure depends on q)
// and s(t) the load history (1 for a suddenly applied load, t/t_r ramp). M is constant
// (factorised once: sparse LDL^T for the consistent mass, a division for the lumped one).
// Diagnostics: T = v^T M v / 2, U(q), E_tot = T + U, W_e and E_tot - W_e, which stays
// constant without damping (Seber & Bendiksen 2008, Sec. III.B). The probe records u_z of one
// node. Probe extrema and the energy drift are statistics of the history rows
// (summarize_history), not of the model, so a restart reproduces them.
//
// Jacobian (implicit path, ARKStep DIRK + KLU): available with the lumped mass, where
//   d v'/dq = -M^-1 (K_T(q) - s dF/dq) is as sparse as K_T; the W_e row carries s F^T in its
// v columns (its q columns, v^T s dF/dq, are dropped: W_e does not feed back, so this only
// affects the Newton convergence rate of that one component). With the consistent mass
// M^-1 K_T is dense and no Jacobian is offered.
//
// IMEX split (ARKStep ARK tables, issue 20): the structure is the stiff, implicit part,
//   f_I = [v; M^-1 (s F(q) - f(q)) - c v; 0],
// the state-dependent load of a provider (piston theory; none for a plain plate) and the
// work W_e the explicit part,
//   f_E = [0; M^-1 F_ext(t, q, v); (s F(q) + F_ext) . v],
// so f_I + f_E = f. The Jacobian of f_I (RhsPart::implicit_part, lumped mass) is the full
// one without the provider's matrices and with a zero W_e row (the diagonal kept in the
// pattern).
//
// Without in-plane inertia (PlateSetup::inplane_inertia = false, issue 18): the in-plane
// free dofs I = {ux, uy, rz} carry no mass and follow the bending dofs O = {uz, rx, ry}
// quasi-statically, f_I(q) = F_I. For linear and von Karman strains in the fixed frame f_I is
// affine in q_I with the constant tangent K0_II (the membrane strain is linear in u, quadratic
// in the slopes), so one step q_I* = q_I + K0_II^-1 (F_I - f_I(q)) is exact. The state keeps
// its layout; its I entries stay at their initial zero (derivative 0) and every evaluation
// (rhs, U, diagnostics) uses q* instead of q. This is the modal von Karman model's in-plane
// treatment (the Airy stress function is in equilibrium at every instant), so switching it
// off isolates the in-plane inertia in an FE-vs-modal comparison. No Jacobian, no IMEX split.
//
// Sub-model interface (issue 9, item 3): a coupled rhs sees the structure state y_s = [q, v]
// (layout `structure_layout()`: blocks q and v over the free dofs) and calls
//   rhs(t, y_s, loads, ydot_s)
// with the external generalized nodal forces `loads` over the free dofs (surface.hpp maps a
// pressure at Gauss points to them and places surface points); T(v), U(q) and the power of the
// external loads P = (s(t) F(q) + loads) . v give the energy balance dE/dt = P, E = T + U,
// without damping. A StructureLoad (piston theory, models/piston_theory) is such a provider
// inside the stand-alone model: rhs(t, y, ydot) = the structure rhs with its loads and W_e.
#pragma once

#include <Eigen/SparseCholesky>
#include <memory>

#include "core/model.hpp"
#include "plate_fe/plate_structure.hpp"

namespace dela::plate {

// A load that depends on the structure's state: writes F_ext(t, q, v) over the free dofs.
// A load linear in the state, F_ext = -(K_a q + C_a v), also gives K_a (in the structure's
// pattern) and C_a (diagonal) for the Jacobian; a nonlinear one returns null (no Jacobian).
class StructureLoad {
 public:
  virtual ~StructureLoad() = default;
  virtual void loads(double t, const Vec& q, const Vec& v, Eigen::VectorXd& F) const = 0;
  virtual const SpMat* stiffness() const { return nullptr; }
  virtual const SpMat* damping() const { return nullptr; }
};

struct DynamicsOptions {
  double damping = 0.0;
  bool ramp = false;
  double ramp_time = 0.0;
  Eigen::VectorXd q0, v0;  // empty: zero
  int probe_node = -1;
  double stats_from = 0.0;  // probe max/min are taken over outputs with t >= stats_from
  // Optional extra history columns (piston_theory.lco_compare): u_z of one more node
  // ("point_uz [m]", -1: none) and the largest |u_z| over the nodes ("max_abs_uz [m]"),
  // appended after probe_uz.
  int point_node = -1;
  bool max_abs_uz = false;
  // Optional state-dependent load (e.g. piston-theory aerodynamics); its work is in W_e.
  std::shared_ptr<const StructureLoad> load;
};

class PlateDynamics : public Model {
 public:
  PlateDynamics(std::shared_ptr<const PlateStructure> s, DynamicsOptions o);

  const PlateStructure& structure() const { return *s_; }
  std::shared_ptr<const PlateStructure> structure_ptr() const { return s_; }
  const StateLayout& layout() const override { return layout_; }
  void initial_state(std::span<double> y0) const override;
  void rhs(double t, std::span<const double> y, std::span<double> ydot) override;

  bool has_split() const override { return s_->setup().inplane_inertia; }
  void rhs_explicit(double t, std::span<const double> y, std::span<double> ydot) override;
  void rhs_implicit(double t, std::span<const double> y, std::span<double> ydot) override;

  bool has_jacobian(RhsPart part) const override;
  CsrMatrix jacobian_pattern(RhsPart part) const override;
  void jacobian(RhsPart part, double t, std::span<const double> y, CsrMatrix& J) override;
  // Linear kinematics with dead loads: f_I = [v; M^-1 (s(t) F - K0 q) - c v] (the load
  // provider is explicit).
  bool implicit_part_is_linear() const override {
    return has_split() && s_->kinematics() == Kinematics::linear && !s_->has_follower_load();
  }

  std::vector<std::string> diagnostic_names() const override;
  void diagnostics(double t, std::span<const double> y, std::span<double> out) const override;
  void summarize(double t, std::span<const double> y, Summary& s) const override;
  void summarize_history(const Table& history, Summary& s) const override;

  double load_factor(double t) const;
  double kinetic_energy(const Eigen::VectorXd& v) const;
  const DynamicsOptions& options() const { return o_; }

  // --- Structure sub-model (see header comment) --------------------------------------
  const StateLayout& structure_layout() const { return structure_layout_; }
  std::size_t structure_size() const { return 2 * n_; }
  // ydot_s = [v; M^-1 (s(t) F(q) + loads - f(q)) - c v]; `loads` over the free dofs (empty:
  // none). The options' StructureLoad is not applied here (the caller provides the loads).
  void rhs(double t, std::span<const double> y_s, std::span<const double> loads,
           std::span<double> ydot_s);
  double structure_kinetic_energy(std::span<const double> y_s) const;
  double structure_strain_energy(std::span<const double> y_s) const;
  // P = (s(t) F(q) + loads) . v: the power of every external load (case loads included).
  double load_power(double t, std::span<const double> y_s, std::span<const double> loads) const;

 private:
  std::shared_ptr<const PlateStructure> s_;
  DynamicsOptions o_;
  StateLayout layout_, structure_layout_;
  std::size_t n_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Mfac_;
  // In-plane inertia off: the in-plane free dofs and the factorised K0_II.
  bool quasi_static_inplane() const { return !inplane_.empty(); }
  // q with its in-plane part in equilibrium with F (see header comment); F over the free dofs.
  void equilibrate_inplane(const Vec& q, const Eigen::VectorXd& F, Eigen::VectorXd& qs) const;
  std::vector<int> inplane_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Kii_fac_;
  mutable Eigen::VectorXd qs_, rI_;
  // Work arrays (no allocation in rhs).
  Eigen::VectorXd f_, F_, r_, a_, ext_;
  SpMat K_, dF_;
  std::vector<std::int64_t> jac_pos_;  // pattern position of K entry k in J
};

}  // namespace dela::plate
