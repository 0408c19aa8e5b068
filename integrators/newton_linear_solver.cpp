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

// A direct (matrix-based) SUNLinearSolver of ours around a C++ object of type Content, which has
// initialize(), setup(A), solve(A, x, b, tol) and the last flag `last`; freeing the solver
// deletes the object.
template <class Content>
Content& of(SUNLinearSolver S) {
  return *static_cast<Content*>(S->content);
}
template <class Content>
SUNLinearSolver custom_direct_solver(SUNContext ctx, std::unique_ptr<Content> c) {
  SUNLinearSolver S = check_ptr(SUNLinSolNewEmpty(ctx), "SUNLinSolNewEmpty");
  S->content = c.release();
  SUNLinearSolver_Ops o = S->ops;
  o->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
  o->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
  o->initialize = [](SUNLinearSolver s) { return of<Content>(s).initialize(); };
  o->setup = [](SUNLinearSolver s, SUNMatrix A) { return of<Content>(s).setup(A); };
  o->solve = [](SUNLinearSolver s, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
    return of<Content>(s).solve(A, x, b, tol);
  };
  o->lastflag = [](SUNLinearSolver s) -> sunindextype { return of<Content>(s).last; };
  o->free = [](SUNLinearSolver s) {
    if (!s) return 0;
    delete static_cast<Content*>(s->content);
    s->content = nullptr;
    SUNLinSolFreeEmpty(s);
    return 0;
  };
  return S;
}

#ifdef DELA_MPI
// A SUNLinearSolver around a rank's own direct solver (KLU or dense LU) of its block: the same
// calls, their flags agreed over the ranks.
struct RankBlockSolver {
  SUNLinearSolver klu = nullptr;  // KLU or dense
  MPI_Comm comm = MPI_COMM_NULL;
  int last = 0;
  RankBlockSolver(SUNLinearSolver k, MPI_Comm c) : klu(k), comm(c) {}
  RankBlockSolver(const RankBlockSolver&) = delete;
  RankBlockSolver& operator=(const RankBlockSolver&) = delete;
  ~RankBlockSolver() { SUNLinSolFree(klu); }
  // The worst flag of all ranks: any unrecoverable (< 0) wins, then any recoverable (> 0).
  int agreed(int flag) {
    int mine[2] = {flag, -flag}, all[2];
    MPI_Allreduce(mine, all, 2, MPI_INT, MPI_MIN, comm);
    return last = all[0] < 0 ? all[0] : -all[1];
  }
  int initialize() { return agreed(SUNLinSolInitialize(klu)); }
  int setup(SUNMatrix A) { return agreed(SUNLinSolSetup(klu, A)); }
  // KLU solves in place on x's data: the local part of the parallel vector.
  int solve(SUNMatrix A, N_Vector x, N_Vector b, realtype tol) { return agreed(SUNLinSolSolve(klu, A, x, b, tol)); }
};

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
  return custom_direct_solver(ctx, std::make_unique<RankBlockSolver>(klu, *static_cast<const MPI_Comm*>(d.comm)));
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
class ReducedKlu {
 public:
  int last = 0;
  explicit ReducedKlu(SUNContext ctx) : ctx_(ctx) {}
  ReducedKlu(const ReducedKlu&) = delete;
  ReducedKlu& operator=(const ReducedKlu&) = delete;
  ~ReducedKlu() { release(); }
  int initialize() { return 0; }
  int setup(SUNMatrix A);
  int solve(SUNMatrix A, N_Vector x, N_Vector b, realtype tol);

 private:
  void release() {
    if (klu_) SUNLinSolFree(klu_), klu_ = nullptr;
    if (B_) SUNMatDestroy(B_), B_ = nullptr;
    if (xb_) N_VDestroy(xb_), xb_ = nullptr;
    if (bb_) N_VDestroy(bb_), bb_ = nullptr;
  }
  void build_block(SUNMatrix A);
  SUNContext ctx_;
  std::vector<sunindextype> active_;  // A's row of block row k
  std::vector<sunindextype> src_;     // A's value index of each block value
  std::vector<double> d_;             // A_ii of every row (used for the inactive ones)
  std::vector<sunindextype> diag_;    // the rows that hold their diagonal only
  sunindextype pattern_nnz_ = -1;     // A's nnz when the block was built
  SUNMatrix B_ = nullptr;
  SUNLinearSolver klu_ = nullptr;
  N_Vector xb_ = nullptr, bb_ = nullptr;
};

// The active set and the block's pattern from A's (CSR) pattern.
void ReducedKlu::build_block(SUNMatrix A) {
  release();
  const sunindextype n = SUNSparseMatrix_Rows(A);
  const sunindextype* rp = SUNSparseMatrix_IndexPointers(A);
  const sunindextype* ci = SUNSparseMatrix_IndexValues(A);
  std::vector<char> on(std::size_t(n), 0);
  for (sunindextype i = 0; i < n; ++i)
    for (sunindextype k = rp[i]; k < rp[i + 1]; ++k)
      if (ci[k] != i) on[std::size_t(i)] = on[std::size_t(ci[k])] = 1;
  std::vector<sunindextype> block_of(std::size_t(n), -1);
  active_.clear();
  for (sunindextype i = 0; i < n; ++i)
    if (on[std::size_t(i)]) block_of[std::size_t(i)] = sunindextype(active_.size()), active_.push_back(i);
  const auto m = sunindextype(active_.size());
  src_.clear();
  std::vector<sunindextype> brp{0}, bci;
  for (sunindextype i : active_) {
    for (sunindextype k = rp[i]; k < rp[i + 1]; ++k) bci.push_back(block_of[std::size_t(ci[k])]), src_.push_back(k);
    brp.push_back(sunindextype(bci.size()));
  }
  pattern_nnz_ = rp[n];
  d_.assign(std::size_t(n), 1.0);
  diag_.clear();
  for (sunindextype i = 0; i < n; ++i)
    if (rp[i + 1] - rp[i] == 1 && ci[rp[i]] == i) diag_.push_back(i);
  if (m == 0) return;
  B_ = check_ptr(SUNSparseMatrix(m, m, std::max<sunindextype>(sunindextype(bci.size()), 1), CSR_MAT, ctx_), "SUNSparseMatrix");
  std::copy(brp.begin(), brp.end(), SUNSparseMatrix_IndexPointers(B_));
  std::copy(bci.begin(), bci.end(), SUNSparseMatrix_IndexValues(B_));
  xb_ = check_ptr(N_VNew_Serial(m, ctx_), "N_VNew_Serial");
  bb_ = check_ptr(N_VNew_Serial(m, ctx_), "N_VNew_Serial");
  klu_ = check_ptr(SUNLinSol_KLU(xb_, B_, ctx_), "SUNLinSol_KLU");
  check(SUNLinSolInitialize(klu_), "SUNLinSolInitialize");
}

int ReducedKlu::setup(SUNMatrix A) {
  const sunindextype n = SUNSparseMatrix_Rows(A);
  const sunindextype* rp = SUNSparseMatrix_IndexPointers(A);
  if (rp[n] != pattern_nnz_) build_block(A);  // first setup (SUNMatScaleAddI keeps the pattern)
  const double* v = SUNSparseMatrix_Data(A);
  for (sunindextype i : diag_) {
    if (v[rp[i]] == 0.0) return last = int(i + 1);  // singular: recoverable (a smaller step)
    d_[std::size_t(i)] = v[rp[i]];
  }
  if (!B_) return last = 0;
  double* bv = SUNSparseMatrix_Data(B_);
  for (std::size_t k = 0; k < src_.size(); ++k) bv[k] = v[src_[k]];
  return last = SUNLinSolSetup(klu_, B_);
}

int ReducedKlu::solve(SUNMatrix, N_Vector x, N_Vector b, realtype tol) {
  const auto n = sunindextype(d_.size());
  const double* bd = N_VGetArrayPointer(b);
  double* xd = N_VGetArrayPointer(x);
  for (sunindextype i = 0; i < n; ++i) xd[i] = bd[i] / d_[std::size_t(i)];  // active rows: overwritten below
  if (!B_) return last = 0;
  double* bbd = N_VGetArrayPointer(bb_);
  for (std::size_t k = 0; k < active_.size(); ++k) bbd[k] = bd[active_[k]];
  last = SUNLinSolSolve(klu_, B_, xb_, bb_, tol);
  const double* xbd = N_VGetArrayPointer(xb_);
  for (std::size_t k = 0; k < active_.size(); ++k) xd[active_[k]] = xbd[k];
  return last;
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
  s.ls = linear_solver == "klu" && !d ? custom_direct_solver(ctx, std::make_unique<ReducedKlu>(ctx))
                                       : direct_solver(d, y, s.A, ctx);
  s.model_jacobian = linear_solver == "klu" || (have_jac && jacobian == "model");
  if (s.model_jacobian && cb.jac.rows == 0) cb.jac = m.jacobian_pattern(cb.jac_part);
  return s;
}

}  // namespace dela::integ
