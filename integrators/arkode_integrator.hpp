// ARKODE adapters: explicit tables through ARKStep (no implicit part) or ERKStep, DIRK
// (implicit only) and IMEX (ARK pairs) through ARKStep with Newton and a KLU (sparse, on the
// model's CSR Jacobian) or dense linear solver, or matrix-free GMRES (newton_linear_solver.hpp).
#pragma once

#include <memory>

#include "core/integrator.hpp"
#include "integrator_options.hpp"
#include "newton_linear_solver.hpp"
#include "sundials_util.hpp"

namespace dela::integ {

struct StabilityCap;

class ArkodeIntegrator final : public Integrator {
 public:
  explicit ArkodeIntegrator(Options opt);
  ~ArkodeIntegrator() override;

  void init(Model& model, double t0, std::span<const double> y0, double h0) override;
  void set_stop_time(double t) override;
  void advance(double tout, std::span<double> y) override;
  IntegratorStats stats() const override;
  double last_step() const override;
  std::string describe() const override;

 private:
  void release();
  bool use_erkstep() const { return opt_.method == "erk" && opt_.backend == "erkstep"; }
  bool linearly_implicit(const Model& m) const;
  // Adaptive erk / imex with cfl > 0: each step at most cfl x the model's stable-step hint.
  bool capped() const { return opt_.dt <= 0.0 && opt_.cfl > 0.0 && opt_.method != "dirk"; }
  double first_step(double t0, double h0);

  Options opt_;
  sundials::CallbackState cb_;  // user data of the C callbacks
  sundials::Context ctx_;
  void* mem_ = nullptr;
  bool linear_ = false;  // ARKStepSetLinear was set (linearly_implicit)
  N_Vector y_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  std::unique_ptr<KluPreconditioner> prec_;  // gmres with preconditioner = model
  std::unique_ptr<StabilityCap> cap_;        // data of ARKODE's stability function (capped())
  double t_ = 0.0;
  double wall_ = 0.0;
};

}  // namespace dela::integ
