#include "cvode_integrator.hpp"

#include <algorithm>
#include <cstring>

#include <cvode/cvode.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "newton_linear_solver.hpp"

namespace dela::integ {

using sundials::check;
using sundials::check_ptr;

namespace {

constexpr auto rhs = sundials::rhs_callback<&Model::rhs>;
constexpr auto jac_fn = sundials::jac_callback;

}  // namespace

void CvodeIntegrator::release() {
  if (mem_) CVodeFree(&mem_);
  if (nls_) SUNNonlinSolFree(nls_), nls_ = nullptr;
  if (ls_) SUNLinSolFree(ls_), ls_ = nullptr;
  prec_.reset(), cb_.prec = nullptr;
  if (A_) SUNMatDestroy(A_), A_ = nullptr;
  if (y_) N_VDestroy(y_), y_ = nullptr;
  mem_ = nullptr;
}

void CvodeIntegrator::init(Model& m, double t0, std::span<const double> y0, double h0) {
  release();
  cb_.model = &m;
  cb_.guard = {};
  cb_.jac_part = RhsPart::full;
  wall_ = 0.0;
  const auto n = static_cast<sunindextype>(y0.size());
  const bool bdf = opt_.method == "cvode-bdf";
  y_ = sundials::new_state_vector(m, n, ctx_, opt_.vector == "threaded");
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(y_));
  mem_ = check_ptr(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx_), "CVodeCreate");
  check(CVodeInit(mem_, rhs, t0, y_), "CVodeInit");
  check(CVodeSetUserData(mem_, &cb_), "CVodeSetUserData");
  check(CVodeSetErrHandlerFn(mem_, sundials::error_handler, &cb_.guard), "CVodeSetErrHandlerFn");
  check(CVodeSStolerances(mem_, opt_.rtol, opt_.atol), "CVodeSStolerances");
  check(CVodeSetMaxNumSteps(mem_, opt_.max_steps), "CVodeSetMaxNumSteps");
  if (opt_.max_order > 0) check(CVodeSetMaxOrd(mem_, opt_.max_order), "CVodeSetMaxOrd");
  if (opt_.initial_dt > 0 || h0 > 0)
    check(CVodeSetInitStep(mem_, opt_.initial_dt > 0 ? opt_.initial_dt : h0), "CVodeSetInitStep");
  if (!bdf) {
    // Adams for non-stiff problems: functional (fixed-point) iteration, no Jacobian.
    nls_ = check_ptr(SUNNonlinSol_FixedPoint(y_, 0, ctx_), "SUNNonlinSol_FixedPoint");
    check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
    return;
  }
  NewtonLinearSystem sys = make_newton_linear_system(m, y_, opt_.linear_solver, opt_.jacobian, cb_, ctx_,
                                                         opt_.krylov_dim, opt_.preconditioner);
  A_ = sys.A, ls_ = sys.ls;
  prec_ = std::move(sys.prec);
  cb_.prec = prec_.get();
  check(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver");
  if (sys.model_jacobian) check(CVodeSetJacFn(mem_, jac_fn), "CVodeSetJacFn");
  if (prec_) check(CVodeSetPreconditioner(mem_, prec_setup, prec_solve), "CVodeSetPreconditioner");
}

void CvodeIntegrator::set_stop_time(double t) { check(CVodeSetStopTime(mem_, t), "CVodeSetStopTime"); }

void CvodeIntegrator::advance(double tout, std::span<double> y) {
  const auto w0 = sundials::Clock::now();
  double t_ret = tout;
  const int flag = CVode(mem_, tout, y_, &t_ret, CV_NORMAL);
  wall_ += sundials::seconds_since(w0);
  if (flag < 0) cb_.guard.fail("CVode", flag, t_ret);
  std::memcpy(y.data(), N_VGetArrayPointer(y_), y.size() * sizeof(double));
}

IntegratorStats CvodeIntegrator::stats() const {
  IntegratorStats s;
  if (!mem_) return s;
  long v = 0;
  CVodeGetNumSteps(mem_, &v), s.steps = v;
  CVodeGetNumRhsEvals(mem_, &v), s.rhs_evals = v;
  CVodeGetNumErrTestFails(mem_, &v), s.failed_steps = v;
  CVodeGetNumNonlinSolvConvFails(mem_, &v), s.failed_steps += v;
  s.attempts = s.steps + s.failed_steps;
  CVodeGetNumNonlinSolvIters(mem_, &v), s.newton_iters = v;
  if (opt_.method == "cvode-bdf") {
    CVodeGetNumLinIters(mem_, &v), s.linear_iters = v;
    CVodeGetNumJacEvals(mem_, &v), s.jac_evals = v;
  }
  s.wall_s = wall_;
  return s;
}

double CvodeIntegrator::last_step() const {
  double h = 0.0;
  if (mem_) CVodeGetLastStep(mem_, &h);
  return h;
}

std::string CvodeIntegrator::describe() const {
  return std::string(opt_.method == "cvode-bdf" ? "CVODE BDF (" + opt_.linear_solver +
                                                      (opt_.linear_solver == "gmres" ? ", preconditioner " + opt_.preconditioner : "") + ")"
                                                : "CVODE Adams (fixed-point)") +
         " rtol=" + format_real(opt_.rtol) + " atol=" + format_real(opt_.atol);
}

}  // namespace dela::integ
