#include "newton_linear_solver.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunlinsol/sunlinsol_spgmr.h>

namespace dela::integ {

using sundials::check;
using sundials::check_ptr;

namespace {

#ifdef DELA_MPI
// A SUNLinearSolver around a rank's own direct solver (KLU or dense LU) of its block: the same
// calls, their flags agreed over the ranks.
struct RankBlockSolver {
  SUNLinearSolver klu = nullptr;  // KLU or dense
  MPI_Comm comm = MPI_COMM_NULL;
  int last = 0;
};

RankBlockSolver& content(SUNLinearSolver S) { return *static_cast<RankBlockSolver*>(S->content); }

// The worst flag of all ranks: any unrecoverable (< 0) wins, then any recoverable (> 0).
int agreed(SUNLinearSolver S, int flag) {
  int mine[2] = {flag, -flag}, all[2];
  MPI_Allreduce(mine, all, 2, MPI_INT, MPI_MIN, content(S).comm);
  content(S).last = all[0] < 0 ? all[0] : -all[1];
  return content(S).last;
}

SUNLinearSolver_Type block_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID block_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int block_initialize(SUNLinearSolver S) { return agreed(S, SUNLinSolInitialize(content(S).klu)); }
int block_setup(SUNLinearSolver S, SUNMatrix A) { return agreed(S, SUNLinSolSetup(content(S).klu, A)); }
int block_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
  // KLU solves in place on x's data: the local part of the parallel vector.
  return agreed(S, SUNLinSolSolve(content(S).klu, A, x, b, tol));
}
sunindextype block_lastflag(SUNLinearSolver S) { return content(S).last; }
int block_free(SUNLinearSolver S) {
  if (!S) return 0;
  if (S->content) {
    SUNLinSolFree(content(S).klu);
    delete static_cast<RankBlockSolver*>(S->content);
    S->content = nullptr;
  }
  SUNLinSolFreeEmpty(S);
  return 0;
}

// KLU (sparse A) or dense LU (dense A) on this rank's block (n_local square). SUNLinSol_KLU and
// SUNLinSol_Dense accept only serial vectors, which they check once at construction; their
// setup and solve read the matrix and the vector's data array (and copy b to x with N_VScale,
// local on a parallel vector).
SUNLinearSolver rank_block_solver(const StateDistribution& d, SUNMatrix A, sunindextype n_local, SUNContext ctx) {
  N_Vector local = check_ptr(N_VNew_Serial(n_local, ctx), "N_VNew_Serial");
  const bool sparse = SUNMatGetID(A) == SUNMATRIX_SPARSE;
  SUNLinearSolver klu = sparse ? SUNLinSol_KLU(local, A, ctx) : SUNLinSol_Dense(local, A, ctx);
  N_VDestroy(local);
  check_ptr(klu, sparse ? "SUNLinSol_KLU" : "SUNLinSol_Dense");
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) {
    SUNLinSolFree(klu);
    check_ptr(S, "SUNLinSolNewEmpty");
  }
  S->content = new RankBlockSolver{klu, *static_cast<const MPI_Comm*>(d.comm), 0};
  S->ops->gettype = block_type;
  S->ops->getid = block_id;
  S->ops->initialize = block_initialize;
  S->ops->setup = block_setup;
  S->ops->solve = block_solve;
  S->ops->lastflag = block_lastflag;
  S->ops->free = block_free;
  return S;
}
#endif

// KLU on the coupled rows of a serial sparse A = I - gamma J (newton_linear_system.hpp, "klu").
// From A's pattern (fixed for the model's life): the active rows are those with an entry off
// the diagonal, together with every column they reference; the other rows hold their diagonal
// only and no active row references them, so A is, up to a permutation, diag(d) + A_B and
//   x_i = b_i / d_i (inactive rows),   A_B x_B = b_B (KLU, m x m).
// The coupled model's structure block is a thousand of its 2.3e5 rows: the factorization and
// the solves no longer run over the fluid's identity rows. With every row active (a plate or a
// modal model alone), A_B is A entry for entry and the solves are SUNDIALS' KLU on it.
struct ReducedKlu {
  std::vector<sunindextype> active;  // A's row of block row k
  std::vector<sunindextype> src;     // A's value index of each block value
  std::vector<double> d;             // A_ii of every row (used for the inactive ones)
  sunindextype pattern_nnz = -1;     // A's nnz when the block was built
  SUNMatrix B = nullptr;
  SUNLinearSolver klu = nullptr;
  N_Vector xb = nullptr, bb = nullptr;
  SUNContext ctx = nullptr;
  int last = 0;
  void release() {
    if (klu) SUNLinSolFree(klu), klu = nullptr;
    if (B) SUNMatDestroy(B), B = nullptr;
    if (xb) N_VDestroy(xb), xb = nullptr;
    if (bb) N_VDestroy(bb), bb = nullptr;
  }
};

ReducedKlu& reduced(SUNLinearSolver S) { return *static_cast<ReducedKlu*>(S->content); }

// The active set and the block's pattern from A's (CSR) pattern.
void build_block(ReducedKlu& r, SUNMatrix A) {
  r.release();
  const sunindextype n = SUNSparseMatrix_Rows(A);
  const sunindextype* rp = SUNSparseMatrix_IndexPointers(A);
  const sunindextype* ci = SUNSparseMatrix_IndexValues(A);
  std::vector<char> on(std::size_t(n), 0);
  for (sunindextype i = 0; i < n; ++i)
    for (sunindextype k = rp[i]; k < rp[i + 1]; ++k)
      if (ci[k] != i) on[std::size_t(i)] = on[std::size_t(ci[k])] = 1;
  std::vector<sunindextype> block_of(std::size_t(n), -1);
  r.active.clear();
  for (sunindextype i = 0; i < n; ++i)
    if (on[std::size_t(i)]) block_of[std::size_t(i)] = sunindextype(r.active.size()), r.active.push_back(i);
  const auto m = sunindextype(r.active.size());
  r.src.clear();
  std::vector<sunindextype> brp{0}, bci;
  for (sunindextype i : r.active) {
    for (sunindextype k = rp[i]; k < rp[i + 1]; ++k) bci.push_back(block_of[std::size_t(ci[k])]), r.src.push_back(k);
    brp.push_back(sunindextype(bci.size()));
  }
  r.pattern_nnz = rp[n];
  r.d.assign(std::size_t(n), 1.0);
  if (m == 0) return;
  r.B = check_ptr(SUNSparseMatrix(m, m, std::max<sunindextype>(sunindextype(bci.size()), 1), CSR_MAT, r.ctx), "SUNSparseMatrix");
  std::copy(brp.begin(), brp.end(), SUNSparseMatrix_IndexPointers(r.B));
  std::copy(bci.begin(), bci.end(), SUNSparseMatrix_IndexValues(r.B));
  r.xb = check_ptr(N_VNew_Serial(m, r.ctx), "N_VNew_Serial");
  r.bb = check_ptr(N_VNew_Serial(m, r.ctx), "N_VNew_Serial");
  r.klu = check_ptr(SUNLinSol_KLU(r.xb, r.B, r.ctx), "SUNLinSol_KLU");
  check(SUNLinSolInitialize(r.klu), "SUNLinSolInitialize");
}

SUNLinearSolver_Type reduced_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID reduced_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int reduced_initialize(SUNLinearSolver) { return 0; }

int reduced_setup(SUNLinearSolver S, SUNMatrix A) {
  ReducedKlu& r = reduced(S);
  const sunindextype n = SUNSparseMatrix_Rows(A);
  const sunindextype* rp = SUNSparseMatrix_IndexPointers(A);
  if (rp[n] != r.pattern_nnz) build_block(r, A);  // first setup (SUNMatScaleAddI keeps the pattern)
  const sunindextype* ci = SUNSparseMatrix_IndexValues(A);
  const double* v = SUNSparseMatrix_Data(A);
  for (sunindextype i = 0; i < n; ++i)
    if (rp[i + 1] - rp[i] == 1 && ci[rp[i]] == i) {
      if (v[rp[i]] == 0.0) return r.last = int(i + 1);  // singular: recoverable (a smaller step)
      r.d[std::size_t(i)] = v[rp[i]];
    }
  if (!r.B) return r.last = 0;
  double* bv = SUNSparseMatrix_Data(r.B);
  for (std::size_t k = 0; k < r.src.size(); ++k) bv[k] = v[r.src[k]];
  return r.last = SUNLinSolSetup(r.klu, r.B);
}

int reduced_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype tol) {
  ReducedKlu& r = reduced(S);
  const auto n = sunindextype(r.d.size());
  const double* bd = N_VGetArrayPointer(b);
  double* xd = N_VGetArrayPointer(x);
  const double* dd = r.d.data();
  for (sunindextype i = 0; i < n; ++i) xd[i] = bd[i] / dd[i];  // d = 1 on the active rows: overwritten below
  if (!r.B) return r.last = 0;
  double* bbd = N_VGetArrayPointer(r.bb);
  for (std::size_t k = 0; k < r.active.size(); ++k) bbd[k] = bd[r.active[k]];
  r.last = SUNLinSolSolve(r.klu, r.B, r.xb, r.bb, tol);
  const double* xbd = N_VGetArrayPointer(r.xb);
  for (std::size_t k = 0; k < r.active.size(); ++k) xd[r.active[k]] = xbd[k];
  return r.last;
}

sunindextype reduced_lastflag(SUNLinearSolver S) { return reduced(S).last; }

int reduced_free(SUNLinearSolver S) {
  if (!S) return 0;
  if (S->content) {
    reduced(S).release();
    delete static_cast<ReducedKlu*>(S->content);
    S->content = nullptr;
  }
  SUNLinSolFreeEmpty(S);
  return 0;
}

SUNLinearSolver reduced_klu_solver(SUNContext ctx) {
  SUNLinearSolver S = check_ptr(SUNLinSolNewEmpty(ctx), "SUNLinSolNewEmpty");
  auto* r = new ReducedKlu;
  r->ctx = ctx;
  S->content = r;
  S->ops->gettype = reduced_type;
  S->ops->getid = reduced_id;
  S->ops->initialize = reduced_initialize;
  S->ops->setup = reduced_setup;
  S->ops->solve = reduced_solve;
  S->ops->lastflag = reduced_lastflag;
  S->ops->free = reduced_free;
  return S;
}

// A direct solver of A (sparse: KLU, dense: LU) for this process's vector `y`: serial, or this
// rank's block of a distributed state.
SUNLinearSolver direct_solver(const std::optional<StateDistribution>& d, N_Vector y, SUNMatrix A, SUNContext ctx) {
#ifdef DELA_MPI
  if (d) return rank_block_solver(*d, A, static_cast<sunindextype>(sundials::local_length(y)), ctx);
#else
  (void)d;
#endif
  if (SUNMatGetID(A) == SUNMATRIX_SPARSE) return check_ptr(SUNLinSol_KLU(y, A, ctx), "SUNLinSol_KLU");
  return check_ptr(SUNLinSol_Dense(y, A, ctx), "SUNLinSol_Dense");
}

// gmres: SPGMR (left-preconditioned with the model's KLU block, or not preconditioned).
NewtonLinearSystem gmres_system(const Model& m, N_Vector y, sundials::CallbackState& cb, SUNContext ctx,
                                int krylov_dim, const std::string& preconditioner) {
  NewtonLinearSystem s;
  const bool left = preconditioner == "model";
  s.ls = check_ptr(SUNLinSol_SPGMR(y, left ? SUN_PREC_LEFT : SUN_PREC_NONE, krylov_dim, ctx), "SUNLinSol_SPGMR");
  if (!left) return s;
  auto p = std::make_unique<KluPreconditioner>();
  if (m.has_jacobian(cb.jac_part)) p->part = cb.jac_part;
  else if (m.has_split() && m.has_jacobian(RhsPart::implicit_part)) p->part = RhsPart::implicit_part;
  else {
    SUNLinSolFree(s.ls);
    throw InputError("[integrator]", "integrator.preconditioner",
                     "preconditioner = model needs the model's sparse Jacobian (of the integrated part, or of "
                     "its implicit part), which this model does not provide; allowed here: none");
  }
  p->J = m.jacobian_pattern(p->part);
  const auto n = static_cast<sunindextype>(sundials::local_length(y));
  p->P = check_ptr(SUNSparseMatrix(n, n, std::max<sunindextype>(p->J.nnz() + n, n), CSR_MAT, ctx), "SUNSparseMatrix");
  p->ls = direct_solver(m.distribution(), y, p->P, ctx);
  check(SUNLinSolInitialize(p->ls), "SUNLinSolInitialize");
  s.prec = std::move(p);
  return s;
}

}  // namespace

KluPreconditioner::~KluPreconditioner() {
  if (ls) SUNLinSolFree(ls);
  if (P) SUNMatDestroy(P);
}

// P = I - gamma J_M: J_M re-evaluated unless the integrator says it may be reused (jok), then
// copied into P (KLU keeps P's pattern; SUNMatScaleAddI adds the diagonal where J_M has none).
int prec_setup(double t, N_Vector y, N_Vector, int jok, int* jcur, double gamma, void* user_data) {
  auto& s = *static_cast<sundials::CallbackState*>(user_data);
  auto& p = *static_cast<KluPreconditioner*>(s.prec);
  const int flag = s.guard([&] {
    if (!jok) s.model->jacobian(p.part, t, sundials::view(y), p.J);
    sundials::copy_csr(p.J, p.P);
  });
  *jcur = jok ? 0 : 1;
  if (flag != 0) return flag;
  if (SUNMatScaleAddI(-gamma, p.P) != 0) return -1;
  const int f = SUNLinSolSetup(p.ls, p.P);
  return f < 0 ? -1 : f;
}

int prec_solve(double, N_Vector, N_Vector, N_Vector r, N_Vector z, double, double delta, int, void* user_data) {
  auto& s = *static_cast<sundials::CallbackState*>(user_data);
  auto& p = *static_cast<KluPreconditioner*>(s.prec);
  const int f = SUNLinSolSolve(p.ls, p.P, z, r, delta);
  return f < 0 ? -1 : f;
}

NewtonLinearSystem make_newton_linear_system(const Model& m, N_Vector y, const std::string& linear_solver,
                                             const std::string& jacobian, sundials::CallbackState& cb,
                                             SUNContext ctx, int krylov_dim,
                                             const std::string& preconditioner) {
  if (linear_solver == "gmres") return gmres_system(m, y, cb, ctx, krylov_dim, preconditioner);
  const auto n = static_cast<sunindextype>(sundials::local_length(y));
  const bool have_jac = m.has_jacobian(cb.jac_part);
  const auto d = m.distribution();
  NewtonLinearSystem s;
  if (d) {
    const std::string part = cb.jac_part == RhsPart::full ? "whole right-hand side" : "implicit part";
    if (!have_jac)
      throw InputError("[integrator]", "integrator.method",
                       "an implicit method on MPI ranks needs the model's sparse Jacobian of its " + part +
                           " (each rank factors its own block), which this model does not provide on ranks; "
                           "a distributed run of it takes erk, multistage, cvode-adams or linear_solver = gmres");
    if (linear_solver == "dense" && jacobian != "model")
      throw InputError("[integrator]", "integrator.jacobian",
                       "on MPI ranks the dense solver factors each rank's block of the model's Jacobian; "
                       "difference quotients have no distributed form (allowed on ranks: model, or "
                       "linear_solver = gmres)");
  }
  if (linear_solver == "klu") {
    if (!have_jac)
      throw InputError("[integrator]", "integrator.linear_solver",
                       "klu needs the model's sparse Jacobian, which this model does not "
                       "provide; allowed here: dense");
    cb.jac = m.jacobian_pattern(cb.jac_part);
    s.A = check_ptr(SUNSparseMatrix(n, n, std::max<sunindextype>(cb.jac.nnz(), n), CSR_MAT, ctx), "SUNSparseMatrix");
  } else {
    s.A = check_ptr(SUNDenseMatrix(n, n, ctx), "SUNDenseMatrix");
  }
  s.ls = linear_solver == "klu" && !d ? reduced_klu_solver(ctx) : direct_solver(d, y, s.A, ctx);
  s.model_jacobian = linear_solver == "klu" || (have_jac && jacobian == "model");
  if (s.model_jacobian && cb.jac.rows == 0) cb.jac = m.jacobian_pattern(cb.jac_part);
  return s;
}

}  // namespace dela::integ
