// Time integrator interface. Implementations live in integrators/ (SUNDIALS adapters and the
// native multistage scheme); the case runner only sees this interface.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>

#include "core/model.hpp"

namespace dela {

struct IntegratorStats {
  long steps = 0;              // accepted steps
  long attempts = 0;           // step attempts (accepted + rejected)
  long failed_steps = 0;       // error-test + convergence failures
  long rhs_evals = 0;          // evaluations of f (or f_E) by the integrator
  long rhs_evals_implicit = 0; // evaluations of f_I (IMEX/DIRK), excluding Jacobian FD
  long newton_iters = 0;
  long linear_iters = 0;
  long jac_evals = 0;
  long stability_limited_steps = 0;  // ARKODE with cfl > 0: steps sized by the stable-step cap
  double wall_s = 0.0;

  IntegratorStats& operator+=(const IntegratorStats& o);
};

// Every counter of IntegratorStats, in the checkpoint's order: a version-3 checkpoint holds the
// first kStatCountersV3, then wall_s; version 4 adds the rest after wall_s. A new counter goes
// at the end.
inline constexpr long IntegratorStats::* kStatCounters[] = {
    &IntegratorStats::steps,        &IntegratorStats::attempts,     &IntegratorStats::failed_steps,
    &IntegratorStats::rhs_evals,    &IntegratorStats::rhs_evals_implicit, &IntegratorStats::newton_iters,
    &IntegratorStats::linear_iters, &IntegratorStats::jac_evals,    &IntegratorStats::stability_limited_steps};
inline constexpr std::size_t kStatCountersV3 = 8;

class Integrator {
 public:
  virtual ~Integrator() = default;

  // Binds the model and the initial condition; h0 > 0 is a suggested first step
  // (0: the integrator chooses). May be called again to restart from a new state.
  virtual void init(Model& model, double t0, std::span<const double> y0, double h0) = 0;

  // The integrator never steps past `t` (checkpoint boundaries, t_end); set after init().
  virtual void set_stop_time(double t) = 0;

  // Integrates to exactly `tout` (never past it) and writes y(tout). Throws SolverError
  // with the time reached on failure; a model's fatal exception is re-thrown as is.
  virtual void advance(double tout, std::span<double> y) = 0;

  // Statistics since the last init().
  virtual IntegratorStats stats() const = 0;

  // Last step size taken (to resume with after a checkpoint).
  virtual double last_step() const = 0;

  // A one-line description, e.g. "ARKStep explicit ARKODE_DORMAND_PRINCE_7_4_5 adaptive".
  virtual std::string describe() const = 0;
};

}  // namespace dela
