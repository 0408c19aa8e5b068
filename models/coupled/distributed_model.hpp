// The coupled aeroelastic model (coupled_model.hpp) on MPI ranks (issue 15, item 3; built with
// -DDELA_MPI=ON). The right-hand side is the serial one, steps 1-6 of coupled_model.hpp, with
// the fluid and the mesh partitioned and the (small) structure kept on rank 0:
//   state of rank r = [ fluid (U, V) of its owned dofs (euler/distributed_model.hpp),
//                       structure (q, v): rank 0 only, mesh x_f of the free nodes of its
//                       owned dofs (every periodic image),
//                       W_e: rank 0 only ]
// Per evaluation of f:
//  0. rank 0 broadcasts (q, v) (2 x free dofs); the owned free positions go into the local
//     positions and one node-level halo exchange fills the ghosts' (3 per mesh node, below);
//  1. every rank evaluates the wall positions and velocities of EVERY mapped wall node from
//     (q, v), replicated (the Shepard guess of a free node reads its K nearest prescribed
//     nodes, which may lie on another rank), with the serial arithmetic: bit-identical;
//  2. spring sweeps on the rank's spring mesh = its local fluid mesh plus every global
//     prescribed node as an isolated node (in the Shepard set, in no edge), all in ascending
//     global order, so fem::SpringMesh is unchanged and its Shepard stencils and sweep sums
//     are the serial ones term by term. A sweep is right on the owned and ring-1 nodes when its
//     input is right on rings 0-2, so with the fluid's two ghost rings one exchange of the
//     velocities after every second sweep (and after the last) keeps every local node right:
//     sweeps = 3 costs 2 exchanges;
//  3. the fluid: the DistributedEulerModel's local EulerModel on this external motion;
//  4. wall pressures: each node that a structural Gauss point reads (the P1 pressure of its
//     fluid face) is filled by the rank owning its dof, zero elsewhere, and one MPI_Reduce
//     (sum) of that wall-sized vector brings them to rank 0: x + 0 + ... + 0 = x exactly, so
//     rank 0's follower loads are the serial ones bit for bit (no Gauss-point sum in rank
//     order);
//  5.-6. rank 0: the plate rhs and dW_e/dt under those loads.
// strong_symmetry (euler/symmetry.hpp) removes the normal momentum rate at the owned dofs after
// step 3: an owned dof has all its faces on its rank, so its normal is the serial one.
// Why rank 0 and not a replicated structure rhs: only rank 0 holds ydot of the structure,
// every rank needs (q, v) for the wall anyway (the broadcast), and a reduce to one rank is
// cheaper than an allreduce; the structure costs the others nothing.
// Results agree with the serial model to round-off of the fluid's own sums (the fixed-step
// native scheme: 1e-12, tests/parallel/test_mpi_coupled.cpp).
// The IMEX split and start = steady (relax_to_steady, distributed_steady.cpp) run on ranks
// too, IMEX with klu or dense (each rank's block), and dirk / cvode-bdf with linear_solver =
// gmres (matrix-free, integrators/newton_linear_solver.hpp). Not distributed (refused by
// distributed_config.cpp and the constructor): dirk and cvode-bdf with a direct solver (no
// Jacobian of the whole rhs, serially dense difference quotients).
// Periodic meshes. A periodic pair (or corner set) is one fluid dof but two (or more) mesh
// nodes: no cell, so no spring, crosses the periodic boundary, and the serial spring sweeps
// move the images independently (each its own Shepard guess and star), so the serial mesh
// block holds every free image. Here the mesh block of a rank is every free image of its owned
// dofs (all local: the part keeps every cell at an owned dof), ascending global node, and the
// positions and spring velocities go through a node-level exchange: the fluid's halo plan
// (whose unit is the dof) with a slot of 3 x (global images) values per dof, the images in
// ascending global node order (Communicator::exchange with offsets); the owner fills every
// slot, a receiver reads the images its part holds. The sweep argument of step 2 holds node by
// node: a node of an inner dof has its whole star local (every cell at it touches that dof),
// so "right on the nodes of rings 0-2 in, right on the nodes of rings 0-1 out". A mesh without
// periodic nodes has one image per dof: the exchange is the dof exchange of width 3.
// Every public member is collective but distribution().
#pragma once

#include <memory>
#include <vector>

#include "core/model.hpp"
#include "coupled/coupled_model.hpp"
#include "euler/distributed_model.hpp"
#include "fem/spring_mesh.hpp"
#include "parallel/communicator.hpp"

namespace dela::coupled {

class DistributedCoupledModel final : public Model {
 public:
  // `global`: the same setup on every rank. Throws std::invalid_argument (on every rank alike)
  // for what the serial model or the distributed fluid refuses. `writer` (rank 0; null
  // elsewhere): the serial model of the same case, which writes the field files.
  DistributedCoupledModel(CoupledSetup global, const parallel::Communicator& comm,
                          std::unique_ptr<const CoupledModel> writer = nullptr);

  std::optional<StateDistribution> distribution() const override;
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
  // The serial IMEX split (coupled_split.cpp): f_I, the structure's own dynamics, on rank 0
  // (zero elsewhere); f_E the rest. The Jacobian of f_I is this rank's diagonal block (local
  // indices; integrators/newton_linear_solver.hpp): the serial structure rows on rank 0, a zero
  // diagonal on the other ranks; nothing couples two ranks.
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
  // The serial model's files (flow, plate) of the whole state, gathered on rank 0 (the
  // fluid, and the mesh block by global node), written by the writer; collective, and empty
  // off rank 0 (and without a writer).
  std::vector<FieldFile> field_files(double t, std::span<const double> y) const override;

  // The serial relax_to_steady (steady_state.cpp) on ranks, collective: the same pseudo-time
  // march of the whole system, with the residual norms summed over the ranks and the
  // structure's static residual from rank 0's loads (distributed_steady.cpp). initial_state then
  // starts from it. Throws SolverError on every rank if not converged.
  void relax_to_steady(const CoupledModel::SteadyOptions& o);
  const std::vector<CoupledModel::SteadyRecord>& steady_history() const { return steady_history_; }

  // --- for tests -----------------------------------------------------------------------
  const euler::DistributedEulerModel& fluid() const { return *fluid_; }
  BlockHandle structure_range() const { return structure_range_; }  // empty off rank 0
  BlockHandle mesh_block() const { return mesh_; }
  BlockHandle work_block() const { return work_; }
  // Global node of each entry of mesh_block() (the free nodes of owned dofs, every periodic
  // image, ascending).
  const std::vector<int>& mesh_block_nodes() const { return mesh_global_; }
  // Bytes this rank sends per rhs evaluation: the fluid's exchanges, the positions and the
  // velocities (3 doubles per mesh node of each ghost dof sent, each), the broadcast of (q, v) (rank 0) and its part of
  // the reduction of the wall pressures (one value per load node).
  long halo_bytes_per_rhs() const;

 private:
  // (q, v) of rank 0 on every rank (ys_), then steps 0-2: x_, v_ on the local fluid nodes.
  void mesh_state(std::span<const double> y, bool broadcast) const;
  // Step 4: the follower loads on rank 0 (F_), from the fluid state of the last evaluation.
  void loads_on_rank0() const;
  // The node-level exchange's slots (header: "Periodic meshes"), from the global mesh.
  void node_slots(const fem::SimplexMesh& gm);
  // Exchanges 3 values per local mesh node of the spring mesh's array a: every image of a
  // ghost dof that the part holds gets the owner's value of that image.
  void exchange_nodes(std::vector<double>& a) const;
  double fluid_stable_step(double t, std::span<const double> y) const;
  // The freestream on the reference mesh; with_motion: with the case's q0 and v0 (rank 0).
  void freestream_state(std::span<double> y0, bool with_motion) const;
  // |F - f(q)| / max(|F|, |f(q)|) on every rank, F the loads of the last evaluation (rank 0).
  double structure_static_residual(std::span<const double> y) const;

  const parallel::Communicator& comm_;
  CoupledSetup setup_;  // fluid mesh dropped after set-up
  std::unique_ptr<euler::DistributedEulerModel> fluid_;
  euler::ExternalMeshMotion* motion_ = nullptr;
  std::unique_ptr<plate::PlateDynamics> dyn_;
  std::unique_ptr<SurfaceMap> map_;  // on the global mesh (global node and face ids)
  fem::SimplexMesh spring_mesh_;     // local nodes + every global prescribed node
  std::unique_ptr<fem::SpringMesh> springs_;
  std::vector<int> fluid_of_spring_;  // spring node -> local fluid node, -1 (isolated)
  std::vector<int> spring_of_fluid_;  // local fluid node -> spring node
  std::vector<int> wall_of_prescribed_;  // per spring prescribed node: wall node index, -1 fixed
  std::vector<int> mesh_spring_;         // per mesh-block entry: its spring node
  std::vector<int> mesh_global_;
  // The node-level exchange: per local dof 3 values per global image (slot_offset_, n_local + 1
  // entries), per local fluid node the start of its image's 3 values (node_slot_).
  std::vector<int> slot_offset_, node_slot_;
  // Step 4: per (element, Gauss point, side) the 3 entries of the load-node vector (-1: the
  // side has no fluid); per load node its local fluid dof if this rank owns it, else -1.
  std::vector<int> gauss_load_node_;
  std::vector<int> load_node_dof_;
  UzProbes probes_;
  double omega_max_ = 0.0;
  StateLayout layout_;
  BlockHandle structure_range_, mesh_, work_;
  std::size_t n_free_ = 0;  // structural free dofs
  long global_size_ = 0;    // of the state over all ranks
  std::vector<double> y_steady_;  // empty: start from the freestream
  std::vector<CoupledModel::SteadyRecord> steady_history_;
  double steady_static_probe_uz_ = NAN;  // the serial model's (the same on every rank) [m]
  std::unique_ptr<const CoupledModel> writer_;  // rank 0: the serial model, for field_files
  std::vector<double> symmetry_normal_;  // strong_symmetry: unit normal per local dof (else empty)
  std::vector<double> ysj_;  // rank 0: (q, v, W_e = 0) for the plate's Jacobian
  CsrMatrix Jp_;
  mutable std::vector<double> ys_, xs_, vs_, vp_, x_, v_, pw_, pw_sum_, halo_;
  mutable Eigen::VectorXd F_;
  MPI_Comm comm_handle_;
};

}  // namespace dela::coupled
