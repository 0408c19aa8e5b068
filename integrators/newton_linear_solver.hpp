// The matrix and linear solver of the Newton iteration of the implicit methods (ARKStep DIRK /
// IMEX, CVODE BDF), on A = I - gamma J with J = d f_part / d y:
//   klu    KLU on a CSR matrix with the model's Jacobian pattern; on a serial state only on the
//          rows that J couples (the others are diagonal: the coupled model's fluid and mesh rows
//          of its structure-only implicit part), on ranks SUNDIALS' KLU on the rank's block;
//   dense  SUNDIALS' dense LU (the model's Jacobian, or difference quotients);
//   gmres  matrix-free Newton-Krylov: SUNDIALS' SPGMR on A v = v - gamma J v, where J v is the
//          integrator's own difference quotient (f(y + s v) - f(y)) / s (ARKODE and CVODE
//          default J-times-vector), so no Jacobian of the whole rhs is needed; with
//          preconditioner = model, left-preconditioned by P = I - gamma J_M factored with KLU,
//          J_M the model's sparse Jacobian of the integrator's part if it has one, else of its
//          implicit (stiff) part (the coupled model: the structure block). SPGMR's dot products
//          and norms are the vector's, so on a parallel vector they are global.
// A distributed model (Model::distribution, issue 15): J is block diagonal over the ranks (the
// model's jacobian_pattern / jacobian give this rank's diagonal block in local indices, and the
// model promises that nothing couples two ranks' blocks; the coupled model's implicit part is
// the structure, owned by rank 0, and zero elsewhere). Each rank then factors and solves its own
// block with KLU on the local part of the parallel vector: no communication inside the solve,
// while the Newton iteration's norms and convergence test stay global (the vector's). The
// setup and solve flags are agreed over the ranks (the worst of them on every rank), so a
// factorization that fails on one rank is a recoverable failure, or a fatal one, on all of
// them, and no rank steps on alone. The same holds for the dense solver of the model's
// Jacobian (each rank its own dense block, exact for a block-diagonal J) and for the KLU
// preconditioner of gmres (P block diagonal by the same promise). Difference-quotient dense
// Jacobians have no distributed form: refused with one line.
#pragma once

#include <memory>
#include <string>

#include "sundials_util.hpp"

namespace dela::integ {

// gmres with preconditioner = model: P = I - gamma J_M and its KLU (a rank's block on ranks).
// The integrator keeps it alive while the solver runs and points CallbackState::prec at it.
struct KluPreconditioner {
  RhsPart part = RhsPart::full;
  CsrMatrix J;  // J_M at the last setup with jok = false
  SUNMatrix P = nullptr;
  SUNLinearSolver ls = nullptr;
  KluPreconditioner() = default;
  KluPreconditioner(const KluPreconditioner&) = delete;
  KluPreconditioner& operator=(const KluPreconditioner&) = delete;
  ~KluPreconditioner();
};

struct NewtonLinearSystem {
  SUNMatrix A = nullptr;         // null for gmres (matrix-free)
  SUNLinearSolver ls = nullptr;
  bool model_jacobian = false;  // set the integrator's Jacobian callback (jac_callback)
  std::unique_ptr<KluPreconditioner> prec;  // gmres + preconditioner = model: set prec_setup/solve
};

// The preconditioner callbacks of ARKODE and CVODE (the two share these signatures); user data:
// the CallbackState, whose `prec` is the KluPreconditioner.
int prec_setup(double t, N_Vector y, N_Vector fy, int jok, int* jcur, double gamma, void* user_data);
int prec_solve(double t, N_Vector y, N_Vector fy, N_Vector r, N_Vector z, double gamma, double delta, int lr,
               void* user_data);

// `y`: the integrator's state vector (serial or parallel); cb.jac gets the model's pattern when
// the model's Jacobian is used. Throws InputError (integrator.linear_solver / .method) for
// what the model or a distributed state cannot do.
// `krylov_dim`, `preconditioner`: gmres only (SPGMR's maximum Krylov dimension; none | model).
NewtonLinearSystem make_newton_linear_system(const Model& m, N_Vector y, const std::string& linear_solver,
                                             const std::string& jacobian, sundials::CallbackState& cb,
                                             SUNContext ctx, int krylov_dim = 0,
                                             const std::string& preconditioner = "none");

}  // namespace dela::integ
