// The Euler model on MPI ranks (issue 15; built with -DDELA_MPI=ON). Every rank reads the same
// global mesh, METIS partitions its dof graph (the same partition on every rank, no
// communication), and each rank builds the serial EulerModel on its part (distributed_mesh.hpp:
// owned dofs + two ghost rings). Per evaluation of f:
//   1. the owned state (U, V) goes into the local state, one halo exchange fills the ghosts;
//   2. the serial rhs runs on the local arrays (consistent mass: one exchange of W per Jacobi
//      sweep, EulerSetup::exchange);
//   3. the owned rows of the local rhs are f.
// The integrators see only the owned values (Model::distribution: SUNDIALS' parallel vector),
// so their norms and step control are global. A non-physical state on any rank is a
// RecoverableStateError on every rank (parallel/collective.hpp). Reductions are global: the
// stable step (min), the totals and wall forces (sums: each face counted on one rank), and the
// summary values. Sums over ranks add in another order than the serial sums: results agree
// with a serial run to round-off, not bit for bit.
//
// Every public member is collective: all ranks call it with their own parts of y.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/model.hpp"
#include "euler/distributed_mesh.hpp"
#include "euler/euler_model.hpp"
#include "parallel/communicator.hpp"

namespace dela::euler {

class DistributedEulerModel final : public Model {
 public:
  // `global`: the same setup on every rank. Throws (on every rank alike) std::invalid_argument
  // for more ranks than dofs and for what the serial model refuses.
  DistributedEulerModel(EulerSetup global, const parallel::Communicator& comm);
  DistributedEulerModel(const DistributedEulerModel&) = delete;  // the local model's exchange hook points here
  DistributedEulerModel& operator=(const DistributedEulerModel&) = delete;

  std::optional<StateDistribution> distribution() const override;
  const StateLayout& layout() const override { return layout_; }
  void initial_state(std::span<double> y0) const override;
  void rhs(double t, std::span<const double> y, std::span<double> ydot) override {
    rhs_staged(t, y, ydot, FreezeMode::evaluate);
  }
  bool has_freezable_part() const override { return local_->has_freezable_part(); }
  void rhs_staged(double t, std::span<const double> y, std::span<double> ydot, FreezeMode mode) override;
  double stable_step(double t, std::span<const double> y) const override;
  std::string time_label() const override { return local_->time_label(); }
  std::vector<std::string> diagnostic_names() const override;
  void diagnostics(double t, std::span<const double> y, std::span<double> out) const override;
  void summarize(double t, std::span<const double> y, Summary& s) const override;

  // --- for analyses, tests and benchmarks ------------------------------------------------
  const parallel::Communicator& comm() const { return comm_; }
  const DistributedMesh& part() const { return part_; }
  EulerModel& local() { return *local_; }
  const EulerModel& local() const { return *local_; }
  long global_dofs() const { return global_dofs_; }
  int nvar() const { return local_->nvar(); }
  BlockHandle fluid_block() const { return fluid_; }
  BlockHandle volume_block() const { return volume_; }
  bool has_walls() const { return has_walls_; }
  // The local state (owned values of y, ghosts exchanged): what the local model works on.
  std::span<const double> local_state(std::span<const double> y) const;
  // Local time step of every owned dof (CFL 1).
  void local_time_steps(double t, std::span<const double> y, std::vector<double>& dt) const;
  // The same at the y of the last rhs evaluation, without another halo exchange (euler.steady
  // scales each rhs by these: one exchange per stage instead of two).
  void local_time_steps_after_rhs(double t, std::vector<double>& dt) const;
  Forces forces(double t, std::span<const double> y) const;
  // On rank 0: the whole state in the serial model's layout (global dof order), gathered from
  // the ranks' owned values; empty on the other ranks. For output, not for the time loop.
  std::vector<double> gather_on_rank0(std::span<const double> y) const;
  // Bytes this rank sends per rhs evaluation (state exchange, plus the consistent-mass sweeps).
  long halo_bytes_per_rhs() const;

 private:
  const parallel::Communicator& comm_;
  DistributedMesh part_;
  std::unique_ptr<EulerModel> local_;
  StateLayout layout_;
  BlockHandle fluid_, volume_;
  long global_dofs_ = 0;
  bool has_walls_ = false;
  MPI_Comm comm_handle_;
  mutable std::vector<double> y_local_, f_local_, halo_;
};

}  // namespace dela::euler
