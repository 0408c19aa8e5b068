// The steady aeroelastic start (coupled.start = steady) on MPI ranks: the serial pseudo-time
// march of steady_state.cpp step for step (classical RK4 on the whole system, the structure's
// rates as SteadyStructureRates sets them on rank 0, dt = cfl * min(fluid CFL step, 1/omega_max),
// the fluid's alone for the quasi-static structure), with
//   - the fluid residual's norms |dU/dt|_2 and |U|_2 summed over the ranks' owned values (the
//     serial sums in another order: round-off, so the ranks stop where the serial run stops
//     unless a residual lands within ~1e-16 of the tolerance);
//   - the structure's static residual |F - f(q)| / max(|F|, |f(q)|) on rank 0, from the loads F
//     of the evaluation at y (as the serial march: the same pressures and Gauss sums),
//     broadcast; the stable step is a global min (exact).
// Every rank takes the same decisions from these global values.
// A case needs a steady problem for the residuals to mean anything: at rest in a uniform flow
// along the wall (no load) the start is the steady state and both residuals are ratios of
// round-off, which two partitions sum differently (tests/parallel/test_mpi_coupled.cpp loads
// its box for that reason).
#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "coupled/distributed_model.hpp"
#include "parallel/collective.hpp"

namespace dela::coupled {

double DistributedCoupledModel::structure_static_residual(std::span<const double> y) const {
  double r = 0.0;
  parallel::all_or_none(comm_, [&] {
    if (comm_.rank() != 0) return;
    const auto ys = structure_range_.view(y);
    const Eigen::Map<const Eigen::VectorXd> q(ys.data(), Eigen::Index(n_free_));
    Eigen::VectorXd f;
    setup_.structure->internal_force(q, f);
    const double scale = std::max(F_.norm(), f.norm());
    r = scale > 0 ? (F_ - f).norm() / scale : 0.0;
  });
  MPI_Bcast(&r, 1, MPI_DOUBLE, 0, comm_.comm());
  return r;
}

void DistributedCoupledModel::relax_to_steady(const CoupledModel::SteadyOptions& o) {
  y_steady_.clear();
  steady_history_.clear();
  const std::size_t N = layout_.size(), nf = fluid_->size();
  std::vector<double> y(N);
  freestream_state(y, false);  // from rest: the case's initial motion comes after
  const std::size_t nv = structure_range_.size > 0 ? n_free_ : 0;  // rank 0's structure
  const bool rigid = o.structure == SteadyStructure::rigid, quasi_static = o.structure == SteadyStructure::quasi_static;
  // K0 factored on rank 0 only, where the structure's rates are
  SteadyStructureRates structure_rates(*setup_.structure, nv > 0 ? o.structure : SteadyStructure::relax,
                                       2.0 * o.zeta * lowest_frequency(*setup_.structure));
  // the owned dofs' mass-weighted unknowns and volumes
  const BlockHandle fb = fluid_->layout().handle("fluid"), vb = fluid_->layout().handle("volume");
  std::vector<double> dt_local, ratio;
  auto f = [&](const std::vector<double>& yy, std::vector<double>& k) {
    rhs(0.0, yy, k);  // F_ on rank 0: the loads at yy
    if (nv > 0)
      structure_rates.apply(structure_range_.view(std::span<const double>(yy)), F_,
                            structure_range_.view(std::span<double>(k)));
    if (o.local_steps) {
      const std::span<const double> cy(yy), ck(k);
      scale_fluid_rates(ratio, fb.components, cy.subspan(fb.offset, fb.size), cy.subspan(vb.offset, vb.size),
                        ck.subspan(vb.offset, vb.size), std::span<double>(k).subspan(fb.offset, fb.size));
    }
  };
  auto norm2 = [&](const std::vector<double>& x) {
    double s = 0;
    for (std::size_t i = 0; i < nf; ++i) s += x[i] * x[i];
    return std::sqrt(comm_.sum(s));
  };
  const double dts = omega_max_ > 0 ? 1.0 / omega_max_ : INFINITY;
  pseudo_time_rk4(
      y, o.max_steps, o.tolerance, steady_history_, f,
      [&](double t, const std::vector<double>& yy) {
        // The serial march's interrupt check, agreed over the ranks at each pseudo-step.
        if (const int sig = int(comm_.max(double(interrupt_signal())))) throw Interrupted(sig, 0.0);
        mesh_state(yy, true);
        fluid_->local_time_steps(t, std::span<const double>(yy).subspan(0, fluid_->size()), dt_local);
        const double dtf = comm_.min(*std::min_element(dt_local.begin(), dt_local.end()));
        if (o.local_steps) local_step_ratios(dt_local, dtf, ratio);
        const double dt = o.cfl * (rigid || quasi_static ? dtf : std::min(dtf, dts));
        structure_rates.set_tau(o.static_steps * dt);
        return std::pair{dtf, dt};
      },
      [&](const std::vector<double>& k1, const std::vector<double>& yy) { return norm2(k1) / norm2(yy); },
      [&](const std::vector<double>& yy) { return structure_static_residual(yy); },  // F_ of f(y, k1)
      rigid);
  // the serial start's static deflection at the probe, from rank 0's structure and loads
  double probe_uz = 0.0;
  if (nv > 0 && probes_.probe_dof >= 0)
    probe_uz = structure_rates.static_deflection(structure_range_.view(std::span<const double>(y)), F_)(probes_.probe_dof);
  steady_static_probe_uz_ = comm_.sum(probe_uz);
  auto ys = structure_range_.view(std::span<double>(y));
  std::fill(ys.begin() + std::ptrdiff_t(nv), ys.end(), 0.0);  // at rest
  if (work_.size > 0) work_.view(std::span<double>(y))[0] = 0.0;
  y_steady_ = y;
}

}  // namespace dela::coupled
