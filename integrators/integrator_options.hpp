// The options of the [integrator] section, read once into a plain struct.
#pragma once

#include <string>
#include <vector>

#include "butcher_tables.hpp"

namespace dela {
class Config;
class Schema;
}  // namespace dela

namespace dela::integ {

// The members' initializers are the defaults of [integrator] (bound in integrator_options.cpp).
struct Options {
  std::string method = "erk";       // erk | multistage | dirk | imex | cvode-bdf | cvode-adams
  std::string table = "default";    // resolved table name ("default" replaced per method)
  std::string backend = "arkstep";  // arkstep | erkstep (method erk)
  double dt = 0.0;       // > 0: fixed step; 0: adaptive
  double rtol = 1e-6, atol = 1e-9;
  double initial_dt = 0.0;
  long max_steps = 500000;
  std::string linear_solver = "dense";  // klu | dense | gmres
  int krylov_dim = 10;                  // gmres: SPGMR's maximum Krylov dimension
  std::string preconditioner = "none";  // gmres: none | model (KLU of I - gamma J_M)
  std::string jacobian = "model";       // model | difference-quotient (dense only)
  long freeze_after_stage = 2;
  double cfl = 0.0;
  long cfl_every = 10;        // with cfl: calls of ARKODE's stability function per hint
  double step_hold = 1.5;     // ARKODE adaptive: a proposed step in [h, step_hold h] keeps h
  int max_order = 0;          // CVODE: 0 = method default
  int dense_output_degree = 0;  // ARKODE Hermite interpolant at output times (0: its default)
  int jacobian_every = 0;       // ARKStep Newton: steps between Jacobian evaluations (0: default)
  int predictor = 0;            // ARKStep Newton: stage predictor (ARKStepSetPredictorMethod)
  std::string vector = "threaded";  // threaded | serial: the state vector's operations (threaded_vector.hpp)
  std::string linearly_implicit = "auto";  // auto | off: ARKStepSetLinear when the model says so
  // table 'user': butcher_A, _b, _c, _d, _order, _embedded_order as given
  std::vector<double> butcher_A, butcher_b, butcher_c, butcher_d;
  int butcher_order = 1, butcher_embedded_order = 0;
  butcher::Table explicit_table;  // for erk / multistage

  template <class B>
  static void bind(B& b);
};

void declare(Schema& schema);
Options read(const Config& cfg);

}  // namespace dela::integ
