#include "arkode_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>

#include "core/errors.hpp"
#include "newton_linear_solver.hpp"

namespace dela::integ {

using sundials::check;
using sundials::check_ptr;

namespace {

constexpr auto rhs_full = sundials::rhs_callback<&Model::rhs>;
constexpr auto rhs_exp = sundials::rhs_callback<&Model::rhs_explicit>;
constexpr auto rhs_imp = sundials::rhs_callback<&Model::rhs_implicit>;
constexpr auto jac_fn = sundials::jac_callback;

ARKodeButcherTable to_arkode(const butcher::Table& t) {
  return ARKodeButcherTable_Create(t.stages, t.order, t.embedded_order,
                                   const_cast<double*>(t.c.data()),
                                   const_cast<double*>(t.A.data()),
                                   const_cast<double*>(t.b.data()),
                                   t.d.empty() ? nullptr : const_cast<double*>(t.d.data()));
}

// ARKODE's explicit stability function: the model's stable-step hint of the explicitly
// integrated part, scaled so that ARKODE's cap (its CFL fraction times this value) is
// opt.cfl times the hint. SUNDIALS 6.4 refuses a fraction >= 1, so the fraction stays at
// kCflFraction and the scale goes into the value. The hint is taken on the first call and then
// on every cfl_every-th (ARKODE calls once per step): a model's hint can cost a good part of a
// right-hand side (the coupled wing's: the spring sweeps and the moving geometry, 15 % of an
// IMEX step when taken every step) and changes little from one step to the next (1.3 % over
// the wing's four flutter cycles). A state whose hint cannot be computed (a
// non-physical one) sets no cap: the next right-hand side reports it; any other error stops
// the solver and is re-thrown after it (CallbackGuard).
constexpr double kCflFraction = 0.5;

}  // namespace

struct StabilityCap {
  const Model* model = nullptr;
  sundials::CallbackGuard* guard = nullptr;
  bool explicit_part = false;  // imex: rhs_explicit's hint; erk: the whole rhs's
  double cfl = 0.0;
  long every = 1;     // integrator.cfl_every: the hint is taken on every every-th call
  long calls = 0;
  double last = -1.0;  // the value returned at the last evaluation
};

namespace {

int stability_fn(N_Vector y, double t, double* hstab, void* data) {
  auto* cap = static_cast<StabilityCap*>(data);
  if (cap->calls++ % cap->every != 0) {
    *hstab = cap->last;
    return 0;
  }
  *hstab = -1.0;  // ARKODE: no cap on this step
  const int r = (*cap->guard)([&] {
    const auto ys = sundials::view(y);
    const double h = cap->explicit_part ? cap->model->explicit_stable_step(t, ys) : cap->model->stable_step(t, ys);
    if (std::isfinite(h) && h > 0) *hstab = cap->cfl / kCflFraction * h;
  });
  cap->last = *hstab;
  return r > 0 ? 0 : r;
}

}  // namespace

ArkodeIntegrator::ArkodeIntegrator(Options opt) : opt_(std::move(opt)) {}

ArkodeIntegrator::~ArkodeIntegrator() { release(); }

void ArkodeIntegrator::release() {
  if (mem_) {
    if (use_erkstep()) ERKStepFree(&mem_);
    else ARKStepFree(&mem_);
  }
  if (ls_) SUNLinSolFree(ls_), ls_ = nullptr;
  prec_.reset(), cb_.prec = nullptr;
  cap_.reset();
  if (A_) SUNMatDestroy(A_), A_ = nullptr;
  if (y_) N_VDestroy(y_), y_ = nullptr;
  mem_ = nullptr;
}

void ArkodeIntegrator::init(Model& m, double t0, std::span<const double> y0, double h0) {
  release();
  cb_.model = &m;
  cb_.guard = {};
  linear_ = false;
  t_ = t0;
  wall_ = 0.0;
  const auto n = static_cast<sunindextype>(y0.size());
  y_ = sundials::new_state_vector(m, n, ctx_, opt_.vector == "threaded");
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(y_));

  const bool fixed = opt_.dt > 0.0;
  if (use_erkstep()) {
    mem_ = check_ptr(ERKStepCreate(rhs_full, t0, y_, ctx_), "ERKStepCreate");
    check(ERKStepSetUserData(mem_, &cb_), "ERKStepSetUserData");
    check(ERKStepSetErrHandlerFn(mem_, sundials::error_handler, &cb_.guard), "ERKStepSetErrHandlerFn");
    ARKodeButcherTable B = to_arkode(opt_.explicit_table);
    check(ERKStepSetTable(mem_, B), "ERKStepSetTable");
    ARKodeButcherTable_Free(B);
    check(ERKStepSStolerances(mem_, opt_.rtol, opt_.atol), "ERKStepSStolerances");
    check(ERKStepSetMaxNumSteps(mem_, opt_.max_steps), "ERKStepSetMaxNumSteps");
    if (opt_.dense_output_degree > 0)
      check(ERKStepSetInterpolantDegree(mem_, opt_.dense_output_degree), "ERKStepSetInterpolantDegree");
    if (fixed) {
      check(ERKStepSetFixedStep(mem_, opt_.dt), "ERKStepSetFixedStep");
      return;
    }
    check(ERKStepSetFixedStepBounds(mem_, 1.0, opt_.step_hold), "ERKStepSetFixedStepBounds");
    if (capped()) {
      cap_ = std::make_unique<StabilityCap>(StabilityCap{&m, &cb_.guard, false, opt_.cfl, opt_.cfl_every});
      check(ERKStepSetStabilityFn(mem_, stability_fn, cap_.get()), "ERKStepSetStabilityFn");
      check(ERKStepSetCFLFraction(mem_, kCflFraction), "ERKStepSetCFLFraction");
    }
    if (const double h = first_step(t0, h0); h > 0) check(ERKStepSetInitStep(mem_, h), "ERKStepSetInitStep");
    return;
  }

  if (opt_.method == "erk") {
    mem_ = check_ptr(ARKStepCreate(rhs_full, nullptr, t0, y_, ctx_), "ARKStepCreate");
    ARKodeButcherTable B = to_arkode(opt_.explicit_table);
    const int p = opt_.explicit_table.embedded_order;
    check(ARKStepSetTables(mem_, opt_.explicit_table.order, p, nullptr, B), "ARKStepSetTables");
    ARKodeButcherTable_Free(B);
  } else {
    const bool imex = opt_.method == "imex";
    if (imex && !m.has_split())
      throw InputError("[integrator]", "integrator.method",
                       "method imex needs a model with an explicit/implicit split; this model "
                       "has none (use dirk, erk or cvode-bdf)");
    mem_ = check_ptr(imex ? ARKStepCreate(rhs_exp, rhs_imp, t0, y_, ctx_)
                          : ARKStepCreate(nullptr, rhs_full, t0, y_, ctx_),
                     "ARKStepCreate");
    ARKodeButcherTable Bi = ARKodeButcherTable_LoadDIRKByName(opt_.table.c_str());
    ARKodeButcherTable Be =
        imex ? ARKodeButcherTable_LoadERKByName(butcher::imex_partner(opt_.table).c_str())
             : nullptr;
    check(ARKStepSetTables(mem_, Bi->q, Bi->d ? Bi->p : 0, Bi, Be), "ARKStepSetTables");
    ARKodeButcherTable_Free(Bi);
    if (Be) ARKodeButcherTable_Free(Be);
    // Linear solver on (I - gamma J).
    cb_.jac_part = imex ? RhsPart::implicit_part : RhsPart::full;
    NewtonLinearSystem sys = make_newton_linear_system(m, y_, opt_.linear_solver, opt_.jacobian, cb_, ctx_,
                                                         opt_.krylov_dim, opt_.preconditioner);
    A_ = sys.A, ls_ = sys.ls;
    prec_ = std::move(sys.prec);  // after the others: a throw above leaves nothing half-owned
    cb_.prec = prec_.get();
    check(ARKStepSetLinearSolver(mem_, ls_, A_), "ARKStepSetLinearSolver");
    if (opt_.dt > 0.0) {
      // A fixed step cannot be cut when Newton stalls: solve each stage with a fresh Jacobian
      // and allow more iterations than the adaptive default (3).
      check(ARKStepSetLSetupFrequency(mem_, 1), "ARKStepSetLSetupFrequency");
      check(ARKStepSetMaxNonlinIters(mem_, 10), "ARKStepSetMaxNonlinIters");
    }
    if (opt_.jacobian_every > 0)
      check(ARKStepSetJacEvalFrequency(mem_, opt_.jacobian_every), "ARKStepSetJacEvalFrequency");
    if (opt_.predictor > 0)
      check(ARKStepSetPredictorMethod(mem_, opt_.predictor), "ARKStepSetPredictorMethod");
    if (sys.model_jacobian) check(ARKStepSetJacFn(mem_, jac_fn), "ARKStepSetJacFn");
    // A linear implicit part: one Newton step per stage solves it; ARKODE then evaluates the
    // Jacobian once, forms I - gamma J anew whenever gamma changes and skips the convergence test.
    linear_ = linearly_implicit(m);
    if (linear_) check(ARKStepSetLinear(mem_, 0), "ARKStepSetLinear");
    if (prec_) check(ARKStepSetPreconditioner(mem_, prec_setup, prec_solve), "ARKStepSetPreconditioner");
  }
  check(ARKStepSetUserData(mem_, &cb_), "ARKStepSetUserData");
  check(ARKStepSetErrHandlerFn(mem_, sundials::error_handler, &cb_.guard), "ARKStepSetErrHandlerFn");
  check(ARKStepSStolerances(mem_, opt_.rtol, opt_.atol), "ARKStepSStolerances");
  check(ARKStepSetMaxNumSteps(mem_, opt_.max_steps), "ARKStepSetMaxNumSteps");
  if (opt_.dense_output_degree > 0)  // every ARKStep method (erk, dirk, imex)
    check(ARKStepSetInterpolantDegree(mem_, opt_.dense_output_degree), "ARKStepSetInterpolantDegree");
  if (fixed) {
    check(ARKStepSetFixedStep(mem_, opt_.dt), "ARKStepSetFixedStep");
    return;
  }
  check(ARKStepSetFixedStepBounds(mem_, 1.0, opt_.step_hold), "ARKStepSetFixedStepBounds");
  if (capped()) {
    cap_ = std::make_unique<StabilityCap>(StabilityCap{&m, &cb_.guard, opt_.method == "imex", opt_.cfl, opt_.cfl_every});
    check(ARKStepSetStabilityFn(mem_, stability_fn, cap_.get()), "ARKStepSetStabilityFn");
    check(ARKStepSetCFLFraction(mem_, kCflFraction), "ARKStepSetCFLFraction");
  }
  if (const double h = first_step(t0, h0); h > 0) check(ARKStepSetInitStep(mem_, h), "ARKStepSetInitStep");
}

// integrator.initial_dt, else the caller's h0 (a restart's last step), else 0: ARKODE's own
// estimate, which is left alone (from an impulsive start it is far below the cap, and the cap
// itself as a first step can be too large: the M6 wing's freestream start). A given step is
// bounded by the cap at (t0, y0); ARKODE applies its stability function from the second step on.
double ArkodeIntegrator::first_step(double t0, double h0) {
  const double h = opt_.initial_dt > 0 ? opt_.initial_dt : h0;
  if (!cap_ || h <= 0) return h;
  double h_cap = -1.0;
  if (stability_fn(y_, t0, &h_cap, cap_.get()) != 0) cb_.guard.fail("the stable-step hint", -1, t0);
  h_cap *= kCflFraction;
  return h_cap <= 0 ? h : std::min(h, h_cap);
}

// Only with an exact Jacobian (the model's, through KLU or dense LU): one Newton step with a
// difference-quotient or Krylov solve would leave that solve's error in every stage.
bool ArkodeIntegrator::linearly_implicit(const Model& m) const {
  const bool exact = opt_.linear_solver == "klu" || (opt_.linear_solver == "dense" && opt_.jacobian == "model");
  return opt_.method == "imex" && opt_.linearly_implicit == "auto" && m.implicit_part_is_linear() && exact;
}

void ArkodeIntegrator::set_stop_time(double t) {
  if (use_erkstep()) check(ERKStepSetStopTime(mem_, t), "ERKStepSetStopTime");
  else check(ARKStepSetStopTime(mem_, t), "ARKStepSetStopTime");
}

void ArkodeIntegrator::advance(double tout, std::span<double> y) {
  const auto w0 = sundials::Clock::now();
  double t_ret = t_;
  const int flag = use_erkstep() ? ERKStepEvolve(mem_, tout, y_, &t_ret, ARK_NORMAL)
                                 : ARKStepEvolve(mem_, tout, y_, &t_ret, ARK_NORMAL);
  wall_ += sundials::seconds_since(w0);
  t_ = t_ret;
  if (flag < 0) cb_.guard.fail(use_erkstep() ? "ERKStepEvolve" : "ARKStepEvolve", flag, t_ret);
  std::memcpy(y.data(), N_VGetArrayPointer(y_), y.size() * sizeof(double));
}

IntegratorStats ArkodeIntegrator::stats() const {
  IntegratorStats s;
  if (!mem_) return s;
  long v = 0, w = 0;
  if (use_erkstep()) {
    ERKStepGetNumSteps(mem_, &v), s.steps = v;
    ERKStepGetNumStepAttempts(mem_, &v), s.attempts = v;
    ERKStepGetNumErrTestFails(mem_, &v), s.failed_steps = v;
    ERKStepGetNumRhsEvals(mem_, &v), s.rhs_evals = v;
    if (cap_) ERKStepGetNumExpSteps(mem_, &v), s.stability_limited_steps = v;
  } else {
    ARKStepGetNumSteps(mem_, &v), s.steps = v;
    ARKStepGetNumStepAttempts(mem_, &v), s.attempts = v;
    ARKStepGetNumErrTestFails(mem_, &v), s.failed_steps = v;
    ARKStepGetNumRhsEvals(mem_, &v, &w), s.rhs_evals = v, s.rhs_evals_implicit = w;
    if (cap_) ARKStepGetNumExpSteps(mem_, &v), s.stability_limited_steps = v;
    if (opt_.method != "erk") {
      ARKStepGetNumNonlinSolvIters(mem_, &v), s.newton_iters = v;
      ARKStepGetNumNonlinSolvConvFails(mem_, &v), s.failed_steps += v;
      ARKStepGetNumLinIters(mem_, &v), s.linear_iters = v;
      ARKStepGetNumJacEvals(mem_, &v), s.jac_evals = v;
    }
  }
  s.wall_s = wall_;
  return s;
}

double ArkodeIntegrator::last_step() const {
  double h = 0.0;
  if (mem_) {
    if (use_erkstep()) ERKStepGetLastStep(mem_, &h);
    else ARKStepGetLastStep(mem_, &h);
  }
  return h;
}

std::string ArkodeIntegrator::describe() const {
  std::string s = opt_.method == "erk" ? (use_erkstep() ? "ERKStep explicit " : "ARKStep explicit ")
                  : opt_.method == "dirk" ? "ARKStep DIRK "
                                          : "ARKStep IMEX ";
  s += opt_.table;
  if (linear_) s += " linearly implicit";
  if (opt_.method != "erk")
    s += " (" + opt_.linear_solver + (opt_.linear_solver == "gmres" ? ", preconditioner " + opt_.preconditioner : "") + ")";
  s += opt_.dt > 0 ? " fixed dt=" + format_real(opt_.dt)
                   : " adaptive rtol=" + format_real(opt_.rtol) + " atol=" + format_real(opt_.atol);
  if (capped()) s += " step <= " + format_real(opt_.cfl) + " x stable-step hint";
  return s;
}

}  // namespace dela::integ
