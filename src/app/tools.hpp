// Research tools on top of run_case: work-precision comparison of integrators, observed order
// of convergence under refinement, validation against published tables, regression against
// stored results. Each returns what it measured and writes CSV + PNG (+ Markdown) when given an
// output folder; the command-line layer (main.cpp) only parses arguments.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace dela {
class StateLayout;
}

namespace dela::tools {

// --- dela compare-integrators --------------------------------------------------------------
// Work-precision study: every table at every step (or tolerance) against one reference run.
//   error = ||y(T) - y_ref(T)|| / ||y_ref(T)||   (relative 2-norm of the final state),
// plus, per summary key q of the model's results (or the keys given), |q - q_ref| / |q_ref|.
// Reference (unless given): an adaptive run at rtol = min(rtol)/100 (rtol studies: two orders
// tighter than the tightest requested) or 1e-10 (dt studies), atol = rtol * atol_ratio, with
// explicit Verner 8(5)6 — or, if the case is stiff, the L-stable SDIRK 5(3)4 (KLU on the
// model's sparse Jacobian if it has one). Stiff: an explicit method would need more than
// kStiffSteps steps for stability alone, span / h_stable, where h_stable is the model's
// stable-step hint or, failing that, 3/rho(J) with the spectral radius of the model's Jacobian
// at t0 (power iteration; ~3 is where explicit RK stability regions of order 4-8 end on the
// imaginary and negative real axes). The reference state is cached in the output folder
// (reference_state.txt) and reused with `reuse_reference` if its configuration is unchanged.
// Each row of work_precision.csv is written when its run ends; runs that would start after
// `max_wall_s` are skipped and listed.
// A history column q (`histories`, a prefix of its name in history.csv, e.g. "CL") is compared
// over the whole output grid: err_hist_q = max_k |q(t_k) - q_ref(t_k)| / max_k |q_ref(t_k)|.
struct CompareSpec {
  std::filesystem::path case_file;
  // "TABLE" (method inferred: ARKODE ERK/dela tables -> erk, DIRK -> dirk) or
  // "METHOD:TABLE" (e.g. multistage:SEBER_BENDIKSEN_4STAGE) or "cvode-bdf", "cvode-adams",
  // optionally followed by integrator options "@key=value" (as for stable-step).
  std::vector<std::string> tables;
  std::vector<double> dts;    // fixed steps (exclusive with rtols)
  std::vector<double> rtols;  // adaptive tolerances (atol = rtol * atol_ratio)
  std::vector<std::vector<double>> table_dts;  // fixed steps per table (instead of dts/rtols)
  std::vector<std::string> histories;          // history columns compared (see above)
  double atol_ratio = 1e-3;
  std::vector<std::string> overrides;   // applied to every run
  std::vector<std::string> reference;   // overrides of the reference run (empty: chosen)
  std::string reference_why;            // with `reference`: how it was chosen (for the CSV)
  std::vector<std::string> quantities;  // summary keys compared (empty: the model's results)
  bool reuse_reference = false;
  double max_wall_s = 0;                // 0: no budget
  std::filesystem::path output_dir;     // empty: nothing written
  bool plots = true;                    // PNGs next to the CSV (tests switch them off)
};
inline constexpr double kStiffSteps = 1e4;
struct CompareRow {
  std::string table;
  double step_or_tol = 0, error = 0, wall_s = 0;
  long rhs_evals = 0, steps = 0;
  bool failed = false, skipped = false;
  std::vector<double> quantity_errors;  // one per CompareResult::quantities
  std::vector<double> history_errors;   // one per CompareSpec::histories
};
struct CompareResult {
  std::vector<CompareRow> rows;
  std::vector<std::string> quantities;
  std::vector<std::string> histories;  // the history columns matched (full names)
  std::string reference;      // integrator of the reference run
  std::string reference_why;  // how it was chosen
  long reference_rhs_evals = 0, reference_steps = 0;
  double reference_wall_s = 0;  // of the run that computed it (also when reused)
  bool reference_reused = false;
  bool stiff = false;
  double stability_steps = 0;  // span / h_stable (0: unknown)
};
CompareResult compare_integrators(const CompareSpec& spec);

// --- dela convergence ------------------------------------------------------------------------
// Observed order under refinement of one option. Values go from coarse to fine: increasing for
// an integer option (modes, cells), decreasing for a real one (dt, a tolerance); anything else
// is refused. With h = 1/value (integer options) or h = value (real ones):
//   error e_i = |q_i - q_ref|;  p_i = log(e_{i-1}/e_i) / log(h_{i-1}/h_i).
// q_ref: the exact solution for keys named *_error (e_i = |q_i|); otherwise the Richardson limit
// of the three finest runs (core/richardson.hpp) when they converge monotonically, else the
// finest run; "final_state" (2-norm of the state difference) always against the finest run.
// A quantity whose errors are all below kRoundOff times its scale (declared by the model, else
// the largest |q_i|) is reported converged, without orders. An order is flagged, not given,
// when the error does not decrease (non-monotone), when q_i - q_ref changes sign (oscillating),
// or when e_i is at round-off. The default quantities are the keys the model declares results.
struct ConvergenceSpec {
  std::filesystem::path case_file;
  std::string param;            // section.key refined
  std::vector<double> values;   // from coarse to fine
  std::vector<std::string> quantities;  // summary keys; empty: the results (+ final_state)
  std::vector<std::string> overrides;
  std::filesystem::path output_dir;
};
inline constexpr double kRoundOff = 1e-12;
struct ConvergenceRow {
  double value = 0;
  std::string quantity;
  double computed = 0;        // q_i (NaN for final_state)
  double error = 0;
  double observed_order = 0;  // NaN unless status is "ok"
  double expected_order = 0;  // NaN if nobody declares one
  std::string reference;      // "exact", "finest run", "Richardson limit"
  // "ok", "first" (no order for the first row), "non-monotone", "oscillating", "round-off",
  // "converged" (all errors at round-off), "reference" (the finest run itself)
  std::string status;
};
std::vector<ConvergenceRow> convergence(const ConvergenceSpec& spec);

// The assessment of one sequence (h coarse to fine) as described above: errors, orders (NaN
// unless status "ok"), status per row and the reference used. scale <= 0: the largest |q_i|.
struct Assessment {
  std::vector<double> error, order;
  std::vector<std::string> status;
  std::string reference;
};
Assessment assess_sequence(const std::vector<double>& h, const std::vector<double>& q, bool exact,
                           double scale);
Assessment classify(const std::vector<double>& h, const std::vector<double>& err,
                    const std::vector<double>& sign, double floor, const std::string& reference,
                    bool all_converged = true);

// --- dela stable-step -----------------------------------------------------------------------
// The largest fixed step at which each method runs the case stably for `steps` steps, by
// bisection. A run at step h (t_end = t0 + steps h, fixed step) is stable when it completes
// (no solver failure: NaN, non-physical state) and its final state stays bounded,
//   ||y_N|| <= growth ||y_0||   (2-norm),
// and so does each top-level block b of the model's StateLayout that is not zero at t0
// (a nested layout such as the coupled model's "fluid.*" or "structure.*" counts as one):
//   ||y_N,b|| <= growth ||y_0,b||,
// unless the same span at h/2 (2 steps of h/2 per step of h) shows that growth too:
//   ||y_N,b(h)|| <= growth ||y_2N,b(h/2)||   (the excess over the physics' own growth).
// The per-block test catches a slowly growing mode of a small block (the thin plate of the
// coupled panel, whose norm is 1e-6 of the fluid's) that the whole-state norm does not see
// (issue 16); the h/2 run keeps a block that grows physically (the fluttering plate over a
// long window) from reading as unstable. A block at rest at t0 (mesh displacement, work) is
// tested in the total only. Found by such a test: a mode that grows enough over `steps` steps;
// a scheme only marginally unstable (Dormand-Prince on the imaginary axis) needs more steps.
// For a linear problem y' = lambda y this finds |R(h lambda)|^steps = growth, so the limit is
// found to about ln(growth) / (steps |d|R|/dh|) of the stability boundary. The bracket starts
// at the case's stable-step hint (tool_common.hpp: the model's hint, else 3/rho(J), else
// --dt-start), is widened by factors of 2, then halved until (hi - lo) <= rel_tol lo; the
// reported step is the stable end lo. Rows: the step, the step in units of the model's own hint
// (a CFL number), right-hand-side evaluations per step and per unit time (evals/step / h).
// A table spec is as for compare-integrators, optionally followed by integrator options
// "@key=value" (e.g. "multistage:SEBER_BENDIKSEN_4STAGE@freeze_after_stage=0": dissipation
// evaluated in every stage).
struct StableStepSpec {
  std::filesystem::path case_file;
  std::vector<std::string> tables;
  long steps = 1000;
  double growth = 2.0;
  double rel_tol = 1e-3;
  double dt_start = 0;  // 0: the hint
  std::vector<std::string> overrides;
  std::filesystem::path output_dir;  // empty: nothing written
  bool plots = true;
};
struct StableStepRow {
  std::string table;
  double dt = 0;              // largest stable step found (NaN: none)
  double dt_unstable = 0;     // smallest unstable step seen (the bracket's other end)
  double cfl = 0;             // dt / the model's hint (NaN without one)
  double evals_per_step = 0;  // rhs evaluations (explicit + implicit) per step at dt
  double evals_per_time = 0;  // evals_per_step / dt
  int runs = 0;
  std::string status;         // "ok", "no stable step" (stable below 2^-30 of the hint),
                              // "no instability" (stable up to 2^30 of the hint)
};
struct StableStepResult {
  std::vector<StableStepRow> rows;
  double hint = 0;
  std::string hint_how;
};
StableStepResult stable_step(const StableStepSpec& spec);
// The boundedness test above for one run: "" if y_N is bounded, else what grew ("the state",
// "non-finite state" or "block NAME (xRATIO[, xEXCESS over h/2])"). `y_half`: the state of the
// same span at h/2 (null: none, every block's growth counts). `layout` describes the vectors.
std::string growth_violation(const StateLayout& layout, const std::vector<double>& y0,
                             const std::vector<double>& yN, double growth,
                             const std::vector<double>* y_half = nullptr);

// --- dela spectrum ---------------------------------------------------------------------------
// The largest eigenvalues of the Jacobian of the right-hand side (`part` = whole) or of its
// explicit IMEX part (`part` = explicit: what bounds the explicit stages) at one state: the
// case's initial state at run.t0, or a checkpoint of the case (`restart`, the same physics).
// Restarted Arnoldi (`krylov` vectors, `restarts` cycles, each from the leading Ritz vector's
// real + imaginary part) on the operator S^-1 J S, with S = diag(s) the typical size of each
// state entry (the largest |y| of its block component, 1 for a block at zero), by one-sided
// differences
//   J S v ~ (f(y + eps S v / |v|_inf) - f(y)) |v|_inf / eps,   eps = 1e-7
// (S^-1 J S has J's eigenvalues; the scaling only keeps each entry's perturbation relative).
// Per Ritz value: the estimate |h_{m+1,m} e_m^T u| / |lambda| of its relative residual, and
// where its eigenvector (in S units) lives: the block and entity of the largest share of
// |u|^2 and that share. Per explicit table (ERK names, dela's explicit tables, or an IMEX
// DIRK name for its ERK partner): along each of the `count` largest Ritz values' rays the
// stability boundary r(theta) (butcher::stability_radius), the largest step
//   h_max = min_k r(theta_k) / |lambda_k|
// and h_max / hint, the largest `integrator.cfl` (hint = the model's explicit_stable_step for
// part = explicit, stable_step for whole). h_max is the limit of the eigenvalues found: an
// eigenvalue of smaller modulus outside the `count` could still bound a table whose region is
// narrow on its ray. The Jacobian is the full evaluation's (FreezeMode::evaluate): a scheme
// that freezes a part after some stage has another stability function (`stable-step` follows
// it).
struct SpectrumSpec {
  std::filesystem::path case_file;
  std::filesystem::path restart;  // empty: the initial state
  std::string part = "whole";     // whole | explicit
  int krylov = 40, restarts = 3, count = 8;
  std::vector<std::string> tables;
  std::vector<std::string> overrides;
  std::filesystem::path output_dir;  // empty: nothing written
  bool plots = true;
};
struct SpectrumEigen {
  double re = 0, im = 0, residual = 0;  // residual relative to |lambda|
  std::string block;
  std::size_t entity = 0;
  double share = 0;
};
struct SpectrumLimit {
  std::string table, erk;  // as given, and the explicit table used
  int stages = 0;
  double h_max = 0, cfl = 0;  // cfl NaN without a hint
  int limiting = 0;           // rank of the eigenvalue that sets h_max
  double theta = 0, radius = 0;
};
struct SpectrumResult {
  double t = 0, hint = 0;  // hint 0: none
  std::string hint_how;
  std::vector<SpectrumEigen> eigen;  // by |lambda|, largest first
  std::vector<SpectrumLimit> limits;
  long rhs_evals = 0;
};
SpectrumResult spectrum(const SpectrumSpec& spec);

// --- dela work-precision --------------------------------------------------------------------
// A work-precision study from each table's own stable step downward. stable_step() finds h_s
// for every table (`stable_steps` fixed steps from t0, bisection to `stable_rel_tol`); each table
// then runs at the largest steps <= h_s that land on the case's output grid,
//   h_k = output_dt / (n_0 refine^k),  n_0 = max(1, ceil(output_dt / h_s)),  k = 0..levels-1,
// so that every method (the native multistage scheme included) samples the history at the same
// times, and compare_integrators() measures each run against one tight reference. The error e
// used below is that of the first history column compared, else of the final state. Per table:
//   observed order p = log(e_{k-1}/e_k) / log(h_{k-1}/h_k) of the two finest rows with
//     e > kWorkPrecisionFloor (round-off of the reference);
//   cost at a target accuracy E: rhs evaluations and wall time interpolated log-linearly
//     between the two rows whose errors bracket E; if already the first row that ran (h_0,
//     or the next if h_0, stable over stable_steps steps, failed over the case's span) is below
//     E the cost is that row's and the entry is marked "stability-limited" (a larger step would
//     be accurate enough but is not stable); NaN if no row reaches E.
// The cheapest table per target (in rhs evaluations, and separately in wall time) is marked.
// Reference (unless --reference): Verner 8(5)6 at the fixed step h_ref = (the finest step of
// the study) / kReferenceRefine, which divides output_dt, so that the reference lands on the
// output grid too (an adaptive reference interpolates its history between steps: on the
// verification problem that alone is a 1e-8 error) and its error, ~ (1/4)^6 of an order-6 run
// at the finest step, is far below every row's.
inline constexpr double kWorkPrecisionFloor = 1e-10;
inline constexpr double kReferenceRefine = 4;
struct WorkPrecisionSpec {
  CompareSpec compare;  // case, tables, histories, quantities, overrides, reference, output
  int levels = 4;
  double refine = 2;
  long stable_steps = 200;
  double stable_rel_tol = 1e-2;
  std::vector<double> targets = {1e-2, 1e-3, 1e-4};
};
struct WorkPrecisionTarget {
  double evals = 0, wall_s = 0;  // NaN: not reached
  bool stability_limited = false, cheapest_evals = false, cheapest_wall = false;
};
struct WorkPrecisionRow {
  std::string table;
  double stable_dt = 0, order = 0;  // order NaN: fewer than two rows above the floor
  std::vector<WorkPrecisionTarget> targets;  // one per spec.targets
};
struct WorkPrecisionResult {
  CompareResult compare;
  std::vector<StableStepRow> stable;
  std::vector<WorkPrecisionRow> rows;
  std::string error_name;  // what e is
};
WorkPrecisionResult work_precision(const WorkPrecisionSpec& spec);

// --- dela neutral-point ---------------------------------------------------------------------
// The value of one option (`parameter`, section.key) at which the growth rate σ of a history
// column changes sign: the flutter onset of a transient case (equations and the search in
// tool_neutral_point.cpp). σ = least-squares slope of ln(half peak-to-peak amplitude) of the
// column against time over its last `cycles` cycles after t = settle.
struct NeutralPointSpec {
  std::filesystem::path case_file;
  std::string parameter;
  double lo = 0, hi = 0;     // starting bracket
  std::string history;       // column (prefix of its name in history.csv)
  int cycles = 3;
  double settle = 0;         // extrema before this time are not used
  double rel_tol = 1e-3;     // on the parameter
  double sigma_tol = 0;      // |sigma| at which a point counts as the root (0: off)
  int max_iter = 12;         // regula-falsi runs after the bracket
  std::string fit = "extrema";  // growth-rate measure: extrema (fit_growth) or pencil (fit_growth_pencil)
  int order = 8;             // pencil: number of poles
  std::vector<std::string> overrides;
  std::filesystem::path output_dir;  // empty: nothing written (no run folders either)
};
struct GrowthFit {
  double sigma = 0, omega = 0;   // growth rate and angular frequency (NaN: too few extrema)
  int amplitudes = 0;            // half-cycle amplitudes used (pencil: half cycles in the window)
  double t_first = 0, t_last = 0;
  double amplitude = 0;          // the amplitude at t_first (pencil: of the dominant mode)
};
GrowthFit fit_growth(const std::vector<double>& t, const std::vector<double>& x, int cycles, double settle);
// The dominant oscillatory mode of x(t) after `settle` by the matrix pencil (tool_neutral_point.cpp).
GrowthFit fit_growth_pencil(const std::vector<double>& t, const std::vector<double>& x, double settle, int order);
struct NeutralPointRow {
  double value = 0, sigma = 0, omega = 0, t_first = 0, t_last = 0, t_reached = 0, amplitude = 0;
  int amplitudes = 0;
  bool failed = false;
  std::string status;
};
struct NeutralPointResult {
  std::vector<NeutralPointRow> rows;  // in run order
  double root = 0, lo = 0, hi = 0;    // root NaN: no sign change found
  std::string status, column;
};
NeutralPointResult neutral_point(const NeutralPointSpec& spec);

// --- dela validate / dela regression --------------------------------------------------------
// Returns the number of failed rows (0: all pass). `name` may be "all". `resume`: finished runs
// of the same configuration already in the output folder are read back, not run again.
int validate(const std::string& name, const std::filesystem::path& root,
             const std::filesystem::path& output_dir, bool include_slow, bool resume = false);
int regression(const std::string& name, const std::filesystem::path& root, bool update);

// RFC-4180 CSV (quoted fields, "" escapes); '#' lines are comments.
std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path);

}  // namespace dela::tools
