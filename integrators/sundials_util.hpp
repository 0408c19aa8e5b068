// What every SUNDIALS adapter needs once: a context, checked calls, serial vectors that wrap
// std::span views, the RHS trampoline's exception bookkeeping, and CSR -> SUNSparseMatrix.
#pragma once

#include <chrono>
#include <cstdio>
#include <exception>
#include <span>
#include <stdexcept>
#include <string>

#include <nvector/nvector_serial.h>
#ifdef DELA_MPI
#include <nvector/nvector_parallel.h>
#endif
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_nonlinearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/model.hpp"
#include "core/sparse.hpp"
#include "threaded_vector.hpp"

namespace dela::sundials {

// Throws std::runtime_error naming the call if `flag` < 0 (or a null pointer was returned).
inline void check(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(std::string("SUNDIALS ") + call + " failed, flag " +
                                         std::to_string(flag));
}
template <class T>
T* check_ptr(T* p, const char* call) {
  if (!p) throw std::runtime_error(std::string("SUNDIALS ") + call + " returned null");
  return p;
}

// RAII SUNContext.
class Context {
 public:
  Context() { check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create"); }
  ~Context() { SUNContext_Free(&ctx_); }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  operator SUNContext() const { return ctx_; }

 private:
  SUNContext ctx_ = nullptr;
};

// This process's part of a vector (for a parallel vector N_VGetLength is the global length).
inline std::size_t local_length(N_Vector v) {
#ifdef DELA_MPI
  if (N_VGetVectorID(v) == SUNDIALS_NVEC_PARALLEL) return static_cast<std::size_t>(NV_LOCLENGTH_P(v));
#endif
  return static_cast<std::size_t>(N_VGetLength(v));
}
inline std::span<const double> view(N_Vector v) { return {N_VGetArrayPointer(v), local_length(v)}; }
inline std::span<double> view_mut(N_Vector v) { return {N_VGetArrayPointer(v), local_length(v)}; }

// The state vector of a model: serial, or SUNDIALS' parallel vector over the model's
// communicator (Model::distribution), so that every norm the integrator takes is global. The
// implicit methods' linear solver on a distributed state: newton_linear_solver.hpp.
// `threaded` = false: SUNDIALS' serial vector even for a long state (integrator.vector = serial).
inline N_Vector new_state_vector(const Model& m, sunindextype n, SUNContext ctx, bool threaded = true) {
  if (const auto d = m.distribution()) {
#ifdef DELA_MPI
    return check_ptr(N_VNew_Parallel(*static_cast<const MPI_Comm*>(d->comm), n,
                                     static_cast<sunindextype>(d->global_size), ctx),
                     "N_VNew_Parallel");
#else
    throw std::runtime_error("a distributed model in a build without MPI (configure with -DDELA_MPI=ON)");
#endif
  }
  if (!threaded) return check_ptr(N_VNew_Serial(n, ctx), "N_VNew_Serial");
  return new_state_vector_serial(n, ctx);  // threaded_vector.hpp
}

// Exceptions thrown inside callbacks are caught there and kept here:
//   RecoverableStateError -> return +1 (SUNDIALS retries with a smaller step),
//   anything else         -> return -1 and re-throw after the solver returns.
struct CallbackGuard {
  std::exception_ptr fatal;
  std::string last_recoverable;
  std::string solver_message;  // the solver's own text of its last error (error_handler)

  template <class F>
  int operator()(F&& f) noexcept {
    try {
      f();
      return 0;
    } catch (const RecoverableStateError& e) {
      last_recoverable = e.what();
      return 1;
    } catch (...) {
      fatal = std::current_exception();
      return -1;
    }
  }
  // After a failed solver call: re-throw the model's own exception if there was one,
  // otherwise a SolverError with the flag and the time reached.
  [[noreturn]] void fail(const std::string& what, int flag, double t_reached) {
    if (fatal) {
      auto e = fatal;
      fatal = nullptr;
      std::rethrow_exception(e);
    }
    std::string msg = what + " failed with flag " + std::to_string(flag);
    if (!solver_message.empty()) msg += ": " + solver_message;
    if (!last_recoverable.empty()) msg += " (last non-physical state: " + last_recoverable + ")";
    throw SolverError(msg, t_reached);
  }
};

// The SUNDIALS error handler of every adapter (ARKODE, CVODE and KINSOL share the signature):
// an error's text goes into the guard (user data: a CallbackGuard), to end the one-line failure
// message instead of a separate block on stderr; a warning is printed as one "[dela]" line.
inline void error_handler(int code, const char* module, const char* function, char* msg,
                          void* guard) {
  if (code < 0) {
    static_cast<CallbackGuard*>(guard)->solver_message = msg ? msg : "";
    return;
  }
  std::fprintf(stderr, "[dela] %s warning in %s: %s\n", module ? module : "SUNDIALS",
               function ? function : "?", msg ? msg : "");
}

// Copies a CSR matrix (fixed pattern) into a SUNDIALS CSR sparse matrix of matching size.
inline void copy_csr(const CsrMatrix& J, SUNMatrix A) {
  if (SM_NNZ_S(A) < J.nnz()) SUNSparseMatrix_Reallocate(A, J.nnz());
  sunindextype* rp = SUNSparseMatrix_IndexPointers(A);
  sunindextype* ci = SUNSparseMatrix_IndexValues(A);
  double* v = SUNSparseMatrix_Data(A);
  for (std::int64_t i = 0; i <= J.rows; ++i) rp[i] = J.row_ptr[i];
  for (std::int64_t k = 0; k < J.nnz(); ++k) ci[k] = J.col_idx[k], v[k] = J.values[k];
}

// Writes a CSR Jacobian into SUNDIALS' matrix: a CSR sparse matrix (KLU) or a dense one.
inline void fill_matrix(const CsrMatrix& J, SUNMatrix A) {
  if (SUNMatGetID(A) == SUNMATRIX_SPARSE) {
    copy_csr(J, A);
    return;
  }
  SUNMatZero(A);
  for (std::int64_t i = 0; i < J.rows; ++i)
    for (std::int64_t k = J.row_ptr[i]; k < J.row_ptr[i + 1]; ++k)
      SM_ELEMENT_D(A, i, J.col_idx[k]) = J.values[k];
}

// What the C callbacks of an adapter need; an adapter passes a pointer to it as user data.
struct CallbackState {
  Model* model = nullptr;
  CallbackGuard guard;
  CsrMatrix jac;                        // the model's Jacobian pattern and values
  RhsPart jac_part = RhsPart::full;     // which part of f the linear solver's J is of
  void* prec = nullptr;                 // gmres: the KluPreconditioner (newton_linear_solver.hpp)
};

// f, f_E or f_I of the model, selected by the member function pointer.
template <void (Model::*F)(double, std::span<const double>, std::span<double>)>
int rhs_callback(double t, N_Vector y, N_Vector ydot, void* user_data) {
  auto& s = *static_cast<CallbackState*>(user_data);
  return s.guard([&] { (s.model->*F)(t, view(y), view_mut(ydot)); });
}

// J = d f_part / d y from the model's CSR Jacobian (ARKODE and CVODE share this signature).
inline int jac_callback(double t, N_Vector y, N_Vector, SUNMatrix J, void* user_data, N_Vector,
                        N_Vector, N_Vector) {
  auto& s = *static_cast<CallbackState*>(user_data);
  return s.guard([&] {
    s.model->jacobian(s.jac_part, t, view(y), s.jac);
    fill_matrix(s.jac, J);
  });
}

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace dela::sundials
