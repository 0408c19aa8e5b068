#include "integrator_options.hpp"

#include <algorithm>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/options.hpp"

namespace dela::integ {

template <class B>
void Options::bind(B& b) {
  b.section("integrator", "time integrator (SUNDIALS ARKODE/CVODE or native multistage)")
      .choice("method", &Options::method,
              {"erk", "multistage", "dirk", "imex", "cvode-bdf", "cvode-adams"},
              "erk: ARKODE explicit table; multistage: native explicit RK with frozen "
              "dissipation; dirk: ARKStep implicit; imex: ARKStep additive pair; cvode-*: CVODE")
      .text("table", &Options::table,
            "Butcher table by name (`dela tables`); default: ARKODE_DORMAND_PRINCE_7_4_5 (erk), "
            "SEBER_BENDIKSEN_4STAGE (multistage), ARKODE_SDIRK_5_3_4 (dirk), "
            "ARKODE_ARK436L2SA_DIRK_6_3_4 (imex); 'user' reads butcher_A/b/c")
      .choice("backend", &Options::backend, {"arkstep", "erkstep"},
              "ARKODE module for explicit tables. ARKStep with no implicit part reaches every "
              "table's order with SUNDIALS 6.4.1; ERKStep is kept for comparison "
              "(tests/integrators/test_order_explicit.cpp)")
      .real("dt", &Options::dt, "fixed step (> 0) or adaptive stepping (0)", Range::non_negative())
      .real("rtol", &Options::rtol, "relative tolerance (adaptive)", Range::positive())
      .real("atol", &Options::atol, "absolute tolerance (adaptive)", Range::positive())
      .real("initial_dt", &Options::initial_dt,
            "first step of an adaptive run (0: the integrator estimates it)", Range::non_negative())
      .integer("max_steps", &Options::max_steps, "maximum steps between two outputs",
               Range::at_least(1))
      .choice("linear_solver", &Options::linear_solver, {"dense", "klu", "gmres"},
              "linear solver of the Newton iteration (dirk, imex, cvode-bdf); klu uses the "
              "model's sparse Jacobian; gmres is matrix-free Newton-Krylov (difference-quotient "
              "J v, no Jacobian needed; on MPI ranks too)")
      .integer("krylov_dim", &Options::krylov_dim, "gmres: maximum Krylov subspace dimension",
               Range::closed(1, 500))
      .choice("preconditioner", &Options::preconditioner, {"none", "model"},
              "gmres: none, or model (KLU of I - gamma J with the model's sparse Jacobian of the "
              "integrated part, else of its implicit part, e.g. the coupled model's structure)")
      .choice("jacobian", &Options::jacobian, {"model", "difference-quotient"},
              "Jacobian for the dense solver: the model's, or SUNDIALS' difference quotients")
      .integer("freeze_after_stage", &Options::freeze_after_stage,
               "multistage: stages >= this reuse the frozen part (paper: dissipation only in "
               "stages 1-2); 0 evaluates everything in every stage",
               Range::at_least(0))
      .real("cfl", &Options::cfl,
            "the step as a multiple of the model's stable-step hint: multistage with dt = 0 "
            "steps at cfl * hint; adaptive erk and imex cap every step at cfl * the hint of "
            "the explicit part, evaluated on each accepted state (ARKODE's stability "
            "function; imex: e.g. the coupled model's fluid CFL), and a given first step "
            "(initial_dt, a restart's) at cfl * the hint at t0; ARKODE's own first-step "
            "estimate is left alone; 0: no cap",
            Range::non_negative())
      .integer("cfl_every", &Options::cfl_every,
               "adaptive erk and imex with cfl > 0: the stable-step hint is taken on the first "
               "accepted state and then every cfl_every steps, the cap held in between (a hint "
               "can cost half a right-hand side: the coupled model's spring sweeps and moving "
               "geometry); 1: every step",
               Range::at_least(1))
      .real("step_hold", &Options::step_hold,
            "ARKODE adaptive: a new step between 1 and step_hold times the last one keeps the "
            "last one (ARKODE's fixed-step bounds, default 1.5: fewer Newton matrix updates); "
            "1 lets every step take the controller's size, which a cfl cap needs when it is "
            "less than step_hold times the step in hand",
            Range::at_least(1.0))
      .integer("dense_output_degree", &Options::dense_output_degree,
               "ARKODE: degree of the Hermite interpolant that gives output times between steps "
               "(0: ARKODE's default, 5; degree 3 needs no extra right-hand-side evaluations)",
               Range::closed(0, 5))
      .integer("jacobian_every", &Options::jacobian_every,
               "dirk, imex: steps between evaluations of the model's Jacobian (Newton reuses it "
               "in between; 0: ARKODE's default, 51, or sooner on a convergence failure)",
               Range::at_least(0))
      .integer("predictor", &Options::predictor,
               "dirk, imex: initial guess of each implicit stage (ARKODE predictor: 0 the last "
               "step's value, 1 its maximum-order interpolant, 2 variable order, 3 cutoff "
               "order, 5 minimum correction)",
               Range::closed(0, 5))
      .choice("vector", &Options::vector, {"threaded", "serial"},
              "ARKODE, CVODE: threaded runs the state vector's operations (stage sums, norms) on "
              "the OpenMP threads when the state has 16384 or more entries, with reductions that "
              "do not depend on the thread count; serial is SUNDIALS' serial vector throughout "
              "(the baseline of bench_coupled_imex_step)")
      .choice("linearly_implicit", &Options::linearly_implicit, {"auto", "off"},
              "imex: auto takes one Newton iteration per stage, with the Jacobian evaluated once "
              "and no convergence test, when the model's implicit part is linear with a fixed "
              "Jacobian (e.g. the coupled model's linear plate; ARKStepSetLinear) and the solver "
              "uses the model's Jacobian (klu, or dense with jacobian = model); off always "
              "iterates")
      .integer("max_order", &Options::max_order,
               "CVODE maximum order (0: method default, 5 BDF / 12 Adams)", Range::closed(0, 12))
      .reals("butcher_A", &Options::butcher_A, "table 'user': A, stages x stages, row-major")
      .reals("butcher_b", &Options::butcher_b, "table 'user': weights b")
      .reals("butcher_c", &Options::butcher_c, "table 'user': nodes c")
      .reals("butcher_d", &Options::butcher_d,
             "table 'user': embedding weights (optional, enables adaptivity)")
      .integer("butcher_order", &Options::butcher_order, "table 'user': order q",
               Range::at_least(1))
      .integer("butcher_embedded_order", &Options::butcher_embedded_order,
               "table 'user': embedding order p", Range::at_least(0));
}

void declare(Schema& schema) { declare_options<Options>(schema); }

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s = "{";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s + "}";
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

Options read(const Config& cfg) {
  Options o = read_options<Options>(cfg);

  if (o.table == "default") {
    if (o.method == "erk") o.table = "ARKODE_DORMAND_PRINCE_7_4_5";
    else if (o.method == "multistage") o.table = "SEBER_BENDIKSEN_4STAGE";
    else if (o.method == "dirk") o.table = "ARKODE_SDIRK_5_3_4";
    else if (o.method == "imex") o.table = "ARKODE_ARK436L2SA_DIRK_6_3_4";
  }
  const std::string key = "integrator.table";
  ConfigErrors errors;
  auto fail = [&](const std::string& k, const std::string& msg) { errors.add(cfg.origin(k), k, msg); };
  if (o.method == "erk" || o.method == "multistage") {
    std::vector<std::string> allowed = butcher::arkode_erk_names();
    for (const auto& n : butcher::dela_explicit_names()) allowed.push_back(n);
    allowed.push_back("user");
    if (contains(butcher::arkode_dirk_names(), o.table)) {
      // An implicit table under an explicit method is a wrong method, not an unknown name.
      const bool pair = contains(butcher::arkode_imex_names(), o.table);
      fail(key, "'" + o.table + "' is an implicit (DIRK) table; method = " + o.method +
                    " takes explicit tables only: use method = dirk" +
                    (pair ? " (or imex, whose explicit partner is " +
                                butcher::imex_partner(o.table) + ")"
                          : std::string()));
    } else if (!contains(allowed, o.table)) {
      std::string msg = "unknown explicit table '" + o.table + "'; allowed: " + join(allowed);
      const std::string near = closest_match(o.table, allowed);
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      fail(key, msg);
    } else {
      o.explicit_table = butcher::load_explicit(
          o.table,
          {o.butcher_A, o.butcher_b, o.butcher_c, o.butcher_d, o.butcher_order,
           o.butcher_embedded_order},
          cfg);
    }
    if (o.method == "erk" && o.dt == 0.0 && o.explicit_table.stages > 0 &&
        o.explicit_table.embedded_order == 0)
      fail("integrator.dt", "table " + o.table +
                                    " has no embedding, so it cannot adapt its step: give dt > 0");
    if (o.method == "multistage" && o.dt == 0.0 && o.cfl == 0.0)
      fail("integrator.dt", "multistage needs a fixed step dt > 0 or a cfl > 0");
  } else if (o.method == "dirk" || o.method == "imex") {
    const auto& allowed = o.method == "dirk" ? butcher::arkode_dirk_names()
                                             : butcher::arkode_imex_names();
    if (contains(butcher::arkode_erk_names(), o.table) ||
        contains(butcher::dela_explicit_names(), o.table)) {
      fail(key, "'" + o.table + "' is an explicit table; method = " + o.method +
                    " takes implicit ones: use method = erk or multistage, or a table of "
                    "`dela tables` marked " + o.method);
    } else if (!contains(allowed, o.table)) {
      std::string msg = "unknown " + o.method + " table '" + o.table + "'; allowed: " + join(allowed);
      const std::string near = closest_match(o.table, allowed);
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      fail(key, msg);
    }
  }  // CVODE methods take no table: `table` is ignored (run_info.json names the method).
  if ((o.method == "cvode-adams" || o.method == "cvode-bdf") && o.dt > 0.0)
    fail("integrator.dt", "CVODE is adaptive only; use dt = 0");
  errors.throw_if_any();
  return o;
}

}  // namespace dela::integ
