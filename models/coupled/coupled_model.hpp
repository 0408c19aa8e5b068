// The direct Eulerian-Lagrangian aeroelastic system (Seber & Bendiksen 2008, Secs. II.A-C and
// III.B; DESIGN.md "The coupled right-hand side"): the Euler fluid on a moving tetrahedral
// mesh (models/euler), the plate FE structure (models/plate_fe, linear / corotational /
// von-karman-global) and a spring-analogy mesh (fem/spring_mesh.hpp) as ONE ODE
//   y = [ fluid (Ū, V: the Euler model's own blocks), structure (q, v), mesh (x_f), W_e ],
// every quantity in SI units (the Euler equations are unit-free; the fluid's freestream and
// mesh are given in kg, m, s, like the plate's).
//
// Right-hand side at (t, y), in order:
//  1. wall positions and velocities from the structure's own shape functions: for each fluid
//     wall node (e, A, z) of the surface map,
//       X = sum_i A_i (X_i + u_i) + z sum_i A_i d_i,   V = dX/dt   (plate::surface_point),
//     the exact wall condition on the deformed surface (the fluid's slip wall uses V);
//     the other boundary nodes (far field, symmetry, rigid walls) are fixed at x0;
//  2. mesh: free positions x_f from the mesh block, velocities v_f = J^3(g) (spring sweeps,
//     fem/spring_mesh.hpp); dx_f/dt = v_f. The fluid gets x and v with v = dx/dt exactly, and
//     integrates its nodal volumes with v: the discrete GCL holds (a uniform flow stays
//     uniform), whatever the structure does;
//  3. fluid ALE residual and mass solve (EulerModel::rhs_staged, positions through its
//     ExternalMeshMotion; dissipation freezing passed through);
//  4. wall pressure: per structural element and Gauss point g of plate::pressure_rule(), the
//     P1 fluid pressure of the upper and the lower side (surface map; a side with no fluid has
//     the constant `side_pressure`), and the follower load of dp = p_lower - p_upper along the
//     current element normal on the current area (plate::add_pressure_loads):
//       F_i = sum_g w_g A_i(g) dp_g (a x b)/2;
//  5. structure: ydot_s = PlateDynamics::rhs(t, y_s, F) (internal forces in the element frames
//     of the chosen kinematics, M_s^-1 factorized once);
//  6. dW_e/dt = (s(t) F_case(q) + F) . v, the power of the loads (PlateDynamics::load_power).
// Energy: E_tot = T + U of the structure; dE_tot/dt = dW_e/dt without damping, so E_tot - W_e
// is constant up to the time-integration error. The power F . v equals the power of the wall
// pressure on the moving fluid wall, sum over wall faces of int p n_out . V dA, to the
// discretization error of the two surface meshes (tests/coupled).
//
// Time marching (coupled_split.cpp): every explicit table and the native multistage scheme
// (the fluid's dissipation frozen through FreezeMode); the IMEX split with the structure
// implicit (Jacobian of f_I for KLU) and fluid + mesh + loads explicit; the stable-step hint
// min(fluid CFL step, 1/omega_max of the structure).
// Initial state (steady_state.cpp): the freestream with the structure at rest, or the steady
// aeroelastic state (relax_to_steady), plus the case's initial structural velocity (a
// natural mode: plate_fe.initial = mode_velocity).
// Thick sections (the fairing around the plate, Sec. II.A): the wall nodes carry their offset
// z and move along the deformed director; a closed wall (one group on both sides) is sorted
// into the plate's upper and lower side by the surface map. See README.md.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "coupled/coupled_steps.hpp"
#include "coupled/surface_map.hpp"
#include "euler/euler_model.hpp"
#include "fem/spring_mesh.hpp"
#include "plate_fe/plate_dynamics.hpp"

namespace dela::coupled {

struct CoupledSetup {
  euler::EulerSetup fluid;                              // motion ignored (the mesh is ours)
  std::shared_ptr<const plate::PlateStructure> structure;
  plate::DynamicsOptions dynamics;                      // damping, q0, v0; `load` must be null
  SurfaceMapSpec map;
  std::array<double, 2> side_pressure{0.0, 0.0};        // [Pa] upper, lower side without fluid
  fem::SpringMeshOptions spring;
  bool strong_symmetry = false;                         // euler/symmetry.hpp, at the fluid's rates
};

// omega_max [rad/s] of the linear structure (power iteration on M^-1 K0; coupled_split.cpp).
double highest_frequency(const plate::PlateStructure& s);
// omega_1 [rad/s] of the linear structure (inverse iteration; steady_state.cpp).
double lowest_frequency(const plate::PlateStructure& s);

// The free dofs of u_z at the case's probe and point nodes (-1: not given or not free).
inline UzProbes uz_probes(const CoupledSetup& c) {
  UzProbes p;
  if (c.dynamics.probe_node >= 0) p.probe_dof = c.structure->free_index(c.dynamics.probe_node, 2);
  if (c.dynamics.point_node >= 0) p.point_dof = c.structure->free_index(c.dynamics.point_node, 2);
  return p;
}

class CoupledModel : public Model {
 public:
  // Throws std::invalid_argument (one line) for a bad surface map or fluid setup.
  explicit CoupledModel(CoupledSetup setup);

  const StateLayout& layout() const override { return layout_; }
  void initial_state(std::span<double> y0) const override;
  void rhs(double t, std::span<const double> y, std::span<double> ydot) override {
    rhs_staged(t, y, ydot, FreezeMode::evaluate);
  }
  bool has_freezable_part() const override { return fluid_->has_freezable_part(); }
  void rhs_staged(double t, std::span<const double> y, std::span<double> ydot, FreezeMode mode) override;
  double stable_step(double t, std::span<const double> y) const override;
  // IMEX: the fluid's CFL hint (the structure is implicit).
  double explicit_stable_step(double t, std::span<const double> y) const override { return fluid_stable_step(t, y); }
  bool has_split() const override;
  void rhs_explicit(double t, std::span<const double> y, std::span<double> ydot) override;
  void rhs_implicit(double t, std::span<const double> y, std::span<double> ydot) override;
  bool has_jacobian(RhsPart part) const override;
  CsrMatrix jacobian_pattern(RhsPart part) const override;
  void jacobian(RhsPart part, double t, std::span<const double> y, CsrMatrix& J) override;
  // The linear plate (dead loads): f_I is linear with a fixed Jacobian.
  bool implicit_part_is_linear() const override { return has_split() && dyn_->implicit_part_is_linear(); }
  std::string time_label() const override { return "t [s]"; }
  std::vector<std::string> diagnostic_names() const override;
  void diagnostics(double t, std::span<const double> y, std::span<double> out) const override;
  void summarize(double t, std::span<const double> y, Summary& s) const override;
  // "flow": the fluid on its moving mesh (node positions of y; rho, velocity, p, Mach, Cp,
  // entropy, mesh_velocity); "plate": the plate's triangles at their deformed positions
  // (displacement, rotation, velocity).
  std::vector<FieldFile> field_files(double t, std::span<const double> y) const override;

  // --- for analyses and tests --------------------------------------------------------
  const euler::EulerModel& fluid() const { return *fluid_; }
  const plate::PlateDynamics& structure() const { return *dyn_; }
  const SurfaceMap& surface_map() const { return *map_; }
  const fem::SpringMesh& springs() const { return *springs_; }
  const CoupledSetup& setup() const { return setup_; }
  BlockHandle fluid_range() const { return fluid_range_; }
  BlockHandle structure_range() const { return structure_range_; }
  BlockHandle mesh_block() const { return mesh_; }
  BlockHandle work_block() const { return work_; }

  // Positions and velocities of every fluid node (3 per node) at y (steps 1-2).
  void mesh_state(std::span<const double> y, std::vector<double>& x, std::vector<double>& v) const;
  // Process-CPU split of rhs_staged [s], accumulated while set (benchmarks; nullptr: off):
  // wall = wall positions/velocities from the structure (surface map), mesh = spring sweeps,
  // fluid = the Euler rhs, loads = wall pressure to follower loads, structure = plate rhs + W_e.
  struct CostSplit {
    double wall = 0, mesh = 0, fluid = 0, loads = 0, structure = 0;
    long evals = 0;
  };
  void time_parts(CostSplit* c) { cost_ = c; }
  // Follower loads over the structure's free dofs at (t, y) (step 4).
  void wall_loads(double t, std::span<const double> y, Eigen::VectorXd& F) const;
  // sum over the mapped fluid wall faces of int p n_out . V dA (P1 p and V, exact): the power
  // of the fluid's pressure on the moving wall.
  double fluid_wall_power(double t, std::span<const double> y) const;
  // Stable-step hints [s]: the fluid's CFL-1 step at y and the structure's 1/omega_max.
  double fluid_stable_step(double t, std::span<const double> y) const;  // min of fluid_local_steps
  // The fluid's CFL-1 step of every dof at y (the mesh motion of y set first).
  void fluid_local_steps(double t, std::span<const double> y, std::vector<double>& dt) const;
  double structure_stable_step() const;
  double highest_structural_frequency() const;  // omega_max [rad/s] of the linear structure
  double lowest_structural_frequency() const;   // omega_1 [rad/s]

  // The steady aeroelastic state (steady_state.cpp): marches the whole coupled system from
  // the freestream, structure at rest, with the structure relaxed by extra mass-proportional
  // damping 2 zeta omega_1, until the fluid residual and the structure's static residual
  // |F - f(q)| / |F| have both fallen below `tolerance` (relative to the first fluid residual,
  // and to the load). initial_state then starts from it. Throws SolverError if not converged.
  // local_steps: the rate of each fluid dof's W is multiplied by dt_i / min_j dt_j, the fluid
  // CFL-1 steps at the pseudo-step's start (local time stepping: the far field's large cells
  // move at their own CFL instead of the wall's; the preconditioner is diagonal and positive, so
  // the fixed points do not change). structure = rigid: the structure's rates are zero (it stays
  // flat, at rest) and only the fluid residual must fall; the structure's static residual and
  // the probe's u_z of K0^-1 F under the converged loads are reported (a wing with no steady
  // load: they say how far from it the held plate is). quasi_static: the structure's inertia
  // is replaced by an overdamped preconditioned relaxation to its static equilibrium
  // (coupled_steps.hpp, SteadyStructureRates): no flutter in pseudo-time, and the step is the fluid's alone.
  struct SteadyOptions {
    double zeta = 1.0, cfl = 0.5, tolerance = 1e-6;
    long max_steps = 200000;
    bool local_steps = false;
    SteadyStructure structure = SteadyStructure::relax;
    double static_steps = 200.0;  // quasi_static: the relaxation time tau in pseudo-steps
  };
  struct SteadyRecord {
    long step;
    double t, fluid_residual, structure_residual;  // both relative
  };
  void relax_to_steady(const SteadyOptions& o);
  const std::vector<SteadyRecord>& steady_history() const { return steady_history_; }
  // |F - f(q)| / max(|F|, |f(q)|) of the structure at y under the loads F (its static residual;
  // wall_loads gives the wall loads at y).
  double structure_static_residual(std::span<const double> y, const Eigen::VectorXd& F) const;
  // T, U of the structure at y.
  double kinetic_energy(std::span<const double> y) const;
  double strain_energy(std::span<const double> y) const;

 private:
  // The freestream on the reference mesh, structure at rest (with_motion: with the case's
  // q0, v0).
  void freestream_state(std::span<double> y0, bool with_motion) const;
  // Sets the fluid's external motion to x, v (mesh_state) and returns node pressures.
  void fluid_pressure(double t, std::span<const double> y, std::vector<double>& p) const;
  // Step 1 only: x with the wall nodes on the structure's surface, their velocities in vp_.
  void wall_state(std::span<const double> y, std::vector<double>& x) const;
  // Node pressures p of the conservative W per dof.
  void node_pressures(const std::vector<double>& W, std::vector<double>& p) const;
  // Follower loads F of the node pressures p on the structure at y (step 4).
  void loads_from_pressure(std::span<const double> y, const std::vector<double>& p, Eigen::VectorXd& F) const;

  CoupledSetup setup_;
  std::unique_ptr<euler::EulerModel> fluid_;
  euler::ExternalMeshMotion* motion_ = nullptr;
  std::unique_ptr<plate::PlateDynamics> dyn_;
  std::unique_ptr<SurfaceMap> map_;
  std::unique_ptr<fem::SpringMesh> springs_;
  std::vector<int> wall_of_prescribed_;  // per prescribed node: index in wall_nodes(), -1 fixed
  std::vector<int> mapped_faces_;        // fluid faces of the mapped wall groups
  std::vector<double> symmetry_normal_;  // strong_symmetry: unit normal per fluid dof (else empty)
  UzProbes probes_;                      // free dofs of u_z at the plate's probe and point nodes
  StateLayout layout_;
  BlockHandle fluid_range_, structure_range_, mesh_, work_;
  mutable std::vector<double> x_, v_, vp_, p_, W_;
  mutable Eigen::VectorXd F_;
  double omega_max_ = 0.0;
  std::vector<double> ys_;  // structure state + W_e for the plate's Jacobian
  CsrMatrix Jp_;
  std::vector<double> y_steady_;  // empty: start from the freestream
  std::vector<SteadyRecord> steady_history_;
  double steady_static_probe_uz_ = NAN;  // steady start: the probe's static u_z (rigid: of K0^-1 F) [m]
  CostSplit* cost_ = nullptr;
};

}  // namespace dela::coupled
