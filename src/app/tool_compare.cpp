// dela compare-integrators: see tools.hpp for what is measured and how the reference is chosen.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/case_runner.hpp"
#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/plot.hpp"
#include "tool_common.hpp"
#include "tools.hpp"

namespace dela::tools {

namespace {

constexpr const char* kRefFile = "reference_state.txt";
constexpr const char* kRefHistoryFile = "reference_history.csv";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Stiffness {
  bool stiff = false;
  double steps = 0;  // span / h_stable; 0: unknown
  bool has_jacobian = false;  // the model's full Jacobian (KLU for a stiff reference)
  std::string how;
};

Stiffness probe_stiffness(const Config& cfg) {
  Stiffness s;
  const auto model = registry().models().at(cfg.text("case.model")).make(cfg);
  std::vector<double> y0(model->size());
  model->initial_state(y0);
  s.has_jacobian = model->has_jacobian(RhsPart::full);
  const StepHint hint = stable_step_hint(*model, cfg.real("run.t0"), y0);
  s.how = hint.how;
  if (!(hint.h > 0)) return s;
  const double span = cfg.real("run.t_end") - cfg.real("run.t0");
  s.steps = span / hint.h;
  s.stiff = s.steps > kStiffSteps;
  s.how += "; span/h_stable = " + fmt(s.steps, 3) + (s.stiff ? " > " : " <= ") + fmt(kStiffSteps, 2);
  return s;
}

// FNV-1a: a stable fingerprint of the resolved reference configuration.
std::string fingerprint(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << h;
  return os.str();
}

struct Reference {
  std::vector<double> state;
  Summary summary;
  Table history;
  std::string integrator;
  long steps = 0, rhs_evals = 0;
  double wall_s = 0;
};

void save_reference(const std::filesystem::path& file, const std::string& key, const Reference& r) {
  std::ostringstream os;
  os << "# dela compare-integrators: reference final state, one value per line (--reuse-reference)\n"
     << "# key " << key << "\n# integrator " << r.integrator << "\n# cost " << r.steps << " "
     << r.rhs_evals << " " << std::setprecision(6) << r.wall_s << "\n" << std::setprecision(17);
  for (const auto& [k, v] : r.summary) os << "# summary " << k << " " << v << "\n";
  for (double v : r.state) os << v << "\n";
  write_file_atomic(file, os.str());
  write_file_atomic(file.parent_path() / kRefHistoryFile, r.history.csv());
}

Reference load_reference(const std::filesystem::path& file, const std::string& key, std::size_t n) {
  std::ifstream is(file);
  if (!is)
    throw InputError(file.string(), "--reuse-reference",
                     "no cached reference; run once without --reuse-reference");
  Reference r;
  std::string line, stored_key;
  while (std::getline(is, line)) {
    std::istringstream ls(line);
    std::string hash, tag;
    if (line.rfind("#", 0) == 0) {
      ls >> hash >> tag;
      if (tag == "key") ls >> stored_key;
      else if (tag == "integrator") std::getline(ls >> std::ws, r.integrator);
      else if (tag == "cost") ls >> r.steps >> r.rhs_evals >> r.wall_s;
      else if (tag == "summary") {
        std::string k;
        double v;
        if (ls >> k >> v) r.summary[k] = v;
      }
      continue;
    }
    double v;
    if (ls >> v) r.state.push_back(v);
  }
  if (stored_key != key)
    throw InputError(file.string(), "--reuse-reference",
                     "the cached reference was computed for another case or reference "
                     "configuration; run without --reuse-reference");
  if (r.state.size() != n)
    throw InputError(file.string(), "--reuse-reference",
                     "cached state has " + std::to_string(r.state.size()) + " values, the case " +
                         std::to_string(n));
  if (const auto h = file.parent_path() / kRefHistoryFile; std::filesystem::exists(h))
    r.history = read_table_csv(h);
  return r;
}

// max_k |q_k - r_k| / max_k |r_k| over the output grid; NaN if the grids differ.
double history_error(const Table& run, const Table& ref, const std::string& column) {
  if (run.rows.size() != ref.rows.size() || run.columns != ref.columns) return kNaN;
  const std::size_t j = ref.find(column);
  double num = 0, den = 0;
  for (std::size_t k = 0; k < ref.rows.size(); ++k) {
    const double t = ref.rows[k][0];
    if (std::abs(run.rows[k][0] - t) > 1e-9 * std::max(1.0, std::abs(t))) return kNaN;
    num = std::max(num, std::abs(run.rows[k][j] - ref.rows[k][j]));
    den = std::max(den, std::abs(ref.rows[k][j]));
  }
  return den > 0 ? num / den : num;
}

double rel_diff(double a, double ref) {
  return ref != 0 ? std::abs(a - ref) / std::abs(ref) : std::abs(a - ref);
}

std::string x_label(const CompareSpec& spec) { return spec.rtols.empty() ? "dt" : "rtol"; }

void write_csv(const CompareSpec& spec, const CompareResult& res, double total_s) {
  std::ostringstream csv;
  csv << "# work-precision study of " << spec.case_file.string() << "\n"
      << "# error: relative L2 norm of the final state against the reference run; err_<key>: "
         "relative error of that summary value\n"
      << "# reference: " << res.reference << " (" << res.reference_why << ")\n"
      << "# reference cost: " << res.reference_steps << " steps, " << res.reference_rhs_evals
      << " rhs evaluations, " << fmt(res.reference_wall_s, 4) << " s"
      << (res.reference_reused ? " (reused from " + std::string(kRefFile) + ")" : "") << "\n";
  for (const auto& r : res.rows)
    if (r.skipped)
      csv << "# skipped (--max-wall " << fmt(spec.max_wall_s) << " s): " << r.table << " "
          << x_label(spec) << "=" << fmt(r.step_or_tol) << "\n";
  csv << "# study wall time so far: " << fmt(total_s, 4) << " s\n"
      << "table,step_or_tol,error,rhs_evals,steps,wall_s,status";
  for (const auto& q : res.quantities) csv << ",err_" << q;
  for (const auto& q : spec.histories) csv << ",err_hist_" << q;
  csv << "\n" << std::setprecision(10);
  for (const auto& r : res.rows) {
    if (r.skipped) continue;
    csv << r.table << "," << r.step_or_tol << "," << r.error << "," << r.rhs_evals << ","
        << r.steps << "," << r.wall_s << "," << (r.failed ? "failed" : "ok");
    for (double e : r.quantity_errors) csv << "," << e;
    for (double e : r.history_errors) csv << "," << e;
    csv << "\n";
  }
  write_file_atomic(spec.output_dir / "work_precision.csv", csv.str());
}

// Two views: cost in right-hand-side evaluations (machine-independent, but blind to the
// Newton/linear-solver cost of implicit methods) and in integrator wall time. The error shown
// is that of the first history column compared, else of the final state.
void write_plots(const CompareSpec& spec, const CompareResult& res) {
  for (const bool wall : {false, true}) {
    PlotSpec p;
    std::string ref = res.reference;  // short enough for a title line
    for (const char* prefix : {"ARKStep explicit ", "ARKStep "})
      if (ref.rfind(prefix, 0) == 0) ref = ref.substr(std::strlen(prefix));
    p.title = "work-precision: " + spec.case_file.filename().string() + "\nreference: " + ref;
    p.xlabel = wall ? "integrator wall time [s]" : "right-hand-side evaluations";
    p.ylabel = spec.histories.empty()
                   ? "relative error of the final state against the reference"
                   : "max error of " + res.histories.front() + " / max |reference|";
    p.logx = p.logy = true;
    for (const auto& t : spec.tables) {
      PlotSeries s{t, {}, {}, "o-"};
      for (const auto& r : res.rows) {
        const double e = spec.histories.empty() ? r.error : r.history_errors.front();
        if (r.table == t && !r.skipped && e > 0)
          s.x.push_back(wall ? r.wall_s : static_cast<double>(r.rhs_evals)), s.y.push_back(e);
      }
      p.series.push_back(s);
    }
    plot_png(spec.output_dir / (wall ? "work_precision_wall.png" : "work_precision.png"), p);
  }
}

}  // namespace

namespace {

struct Job {
  std::string table;
  double x;  // dt or rtol
  std::vector<std::string> overrides;
};

void check_spec(const CompareSpec& spec) {
  if (spec.tables.empty()) throw InputError("command line", "--tables", "give at least one table");
  if (!spec.table_dts.empty()) {
    if (spec.table_dts.size() != spec.tables.size() || !spec.dts.empty() || !spec.rtols.empty())
      throw std::logic_error("compare_integrators: table_dts needs one list per table, no dts/rtols");
    for (const auto& l : spec.table_dts)
      for (double x : l)
        if (!(x > 0)) throw std::logic_error("compare_integrators: table_dts must be positive");
  } else if (spec.dts.empty() == spec.rtols.empty()) {
    throw InputError("command line", "--dt/--rtol", "give exactly one of --dt LIST or --rtol LIST");
  }
  for (double x : spec.dts.empty() ? spec.rtols : spec.dts)
    if (!(x > 0))
      throw InputError("command line", spec.dts.empty() ? "--rtol" : "--dt",
                       "values must be positive, not " + fmt(x));
  if (!(spec.atol_ratio > 0))
    throw InputError("command line", "--atol-ratio", "must be a positive number");
  if (spec.max_wall_s < 0) throw InputError("command line", "--max-wall", "must be >= 0 seconds");
}

// One run per table and step (or tolerance), every run's input checked before anything runs.
std::vector<Job> make_jobs(const CompareSpec& spec) {
  // Runs keep the case's output grid (the same for all, so that summary values sampled on it
  // compare) and print their own progress lines. Adaptive ARKODE/CVODE runs interpolate to
  // output times; fixed ARKODE steps do too; the native multistage scheme lands on them.
  // Checkpoints would restart the integrator, so there are none.
  const std::vector<std::string> base = concat({"run.checkpoint_dt=0"}, spec.overrides);
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < spec.tables.size(); ++i) {
    const std::string& t = spec.tables[i];
    const std::vector<double>& xs = !spec.table_dts.empty() ? spec.table_dts[i]
                                    : spec.dts.empty()       ? spec.rtols
                                                             : spec.dts;
    for (double x : xs) {
      std::vector<std::string> o = concat(base, spec_overrides(t));
      if (!spec.rtols.empty()) {
        o.push_back("integrator.dt=0");
        o.push_back("integrator.rtol=" + fmt(x, 17));
        o.push_back("integrator.atol=" + fmt(x * spec.atol_ratio, 17));
      } else {
        o.push_back("integrator.dt=" + fmt(x, 17));
      }
      jobs.push_back({t, x, o});
    }
  }
  // Every run's input is checked before anything runs or is written.
  for (const auto& j : jobs) {
    const Config c = load_study_case(spec.case_file, j.overrides);
    const double out_dt = c.real("run.output_dt"), dt = c.real("integrator.dt");
    if (c.text("integrator.method") == "multistage" && dt > 0 && out_dt > 0 &&
        std::abs(out_dt / dt - std::round(out_dt / dt)) > 1e-9 * (out_dt / dt))
      std::fprintf(stderr,
                   "[dela] compare-integrators: warning: run.output_dt = %g is not a multiple of "
                   "dt = %g: the native multistage scheme shortens steps to land on output times "
                   "(override run.output_dt)\n",
                   out_dt, dt);
  }

  return jobs;
}

// The reference run's overrides, chosen for the problem unless --reference gives them; the
// choice is recorded in `res`.
std::vector<std::string> reference_overrides(const CompareSpec& spec, const std::vector<std::string>& base,
                                             CompareResult& res) {
  const Config base_cfg = load_study_case(spec.case_file, base);
  std::vector<std::string> ref_over = spec.reference;
  const double tightest = spec.rtols.empty() ? 1e-8 : *std::min_element(spec.rtols.begin(), spec.rtols.end());
  if (ref_over.empty()) {
    const Stiffness st = probe_stiffness(base_cfg);
    res.stiff = st.stiff;
    res.stability_steps = st.steps;
    const double rtol = std::max(1e-13, tightest / 100);
    if (st.stiff) {
      ref_over = {"integrator.method=dirk", "integrator.table=ARKODE_SDIRK_5_3_4"};
      if (st.has_jacobian) ref_over.push_back("integrator.linear_solver=klu");
      else ref_over.push_back("integrator.jacobian=difference-quotient");
    } else {
      ref_over = {"integrator.method=erk", "integrator.table=ARKODE_VERNER_8_5_6"};
    }
    ref_over.push_back("integrator.dt=0");
    ref_over.push_back("integrator.rtol=" + fmt(rtol, 17));
    ref_over.push_back("integrator.atol=" + fmt(rtol * spec.atol_ratio, 17));
    res.reference_why = std::string(st.stiff ? "stiff" : "non-stiff") + " by " + st.how + "; rtol " +
                        (spec.rtols.empty() ? "1e-10 for a dt study"
                                            : "= tightest requested / 100");
  } else {
    res.reference_why = spec.reference_why.empty() ? "given by --reference" : spec.reference_why;
  }
  return ref_over;
}

// The reference: computed (and cached in the output folder), or read from the cache.
Reference obtain_reference(const CompareSpec& spec, const std::vector<std::string>& base,
                           const std::vector<std::string>& ref_over, StudyLog& log,
                           CompareResult& res) {
  const std::vector<std::string> ref_all = concat(base, ref_over);
  const Config ref_cfg = load_study_case(spec.case_file, ref_all);
  const std::string key = fingerprint(ref_cfg.resolved_ini());

  Reference ref;
  const auto ref_file = spec.output_dir / kRefFile;
  if (spec.reuse_reference) {
    if (spec.output_dir.empty())
      throw InputError("command line", "--reuse-reference", "needs an output folder");
    std::vector<double> y0(registry().models().at(ref_cfg.text("case.model")).make(ref_cfg)->size());
    ref = load_reference(ref_file, key, y0.size());
    res.reference_reused = true;
    log.note("reference reused from " + ref_file.string() + ": " + ref.integrator);
  } else {
    std::string ov;
    for (const auto& o : ref_over) ov += " " + o;
    log.note("reference run:" + ov + " (" + res.reference_why + ")");
    const CaseResult r = run_case(spec.case_file, ref_all, RunOptions{});
    if (r.failed) throw SolverError("reference run failed: " + r.failure, r.t_reached);
    ref = {r.final_state, r.summary, r.history, r.integrator, r.stats.steps,
           r.stats.rhs_evals + r.stats.rhs_evals_implicit, r.stats.wall_s};
    if (!spec.output_dir.empty()) save_reference(ref_file, key, ref);
  }
  res.reference = ref.integrator;
  res.reference_steps = ref.steps;
  res.reference_rhs_evals = ref.rhs_evals;
  res.reference_wall_s = ref.wall_s;  // when computed, also if reused
  log.note("reference: " + ref.integrator + ": " + std::to_string(ref.steps) + " steps, " +
           std::to_string(ref.rhs_evals) + " rhs evaluations, " + fmt(ref.wall_s, 3) + " s" +
           (res.reference_reused ? " (when computed)" : ""));

  return ref;
}

// One row: the run's error against the reference and its cost.
CompareRow run_job(const CompareSpec& spec, const Job& j, const Reference& ref,
                   const std::vector<std::string>& quantities,
                   const std::vector<std::string>& histories, std::size_t i, StudyLog& log) {
  CompareRow row;
  row.table = j.table;
  row.step_or_tol = j.x;
  const std::string what = j.table + " " + x_label(spec) + "=" + fmt(j.x);
  if (spec.max_wall_s > 0 && log.elapsed_s() >= spec.max_wall_s) {
    row.skipped = true;
    log.note("skipped (time budget --max-wall " + fmt(spec.max_wall_s) + " s spent): " + what);
    return row;
  }
  log.start(i, what);
  const CaseResult r = run_case(spec.case_file, j.overrides, RunOptions{});
  row.failed = r.failed;
  row.error = r.failed ? kNaN : rel_l2(r.final_state, ref.state);
  row.rhs_evals = r.stats.rhs_evals + r.stats.rhs_evals_implicit;
  row.steps = r.stats.steps;
  row.wall_s = r.stats.wall_s;
  for (const auto& q : quantities) {
    const auto it = r.summary.find(q);
    row.quantity_errors.push_back(r.failed || it == r.summary.end()
                                      ? kNaN
                                      : rel_diff(it->second, ref.summary.at(q)));
  }
  for (const auto& q : histories)
    row.history_errors.push_back(r.failed ? kNaN : history_error(r.history, ref.history, q));
  log.done(i, what + (r.failed ? ": FAILED (" + r.failure + ")"
                               : ": error " + fmt(row.error, 3) + ", " +
                                     std::to_string(row.rhs_evals) + " rhs evaluations, " +
                                     fmt(row.wall_s, 3) + " s"));
  return row;
}

}  // namespace

CompareResult compare_integrators(const CompareSpec& spec) {
  check_spec(spec);
  // Runs keep the case's output grid and print their own progress lines; no checkpoints.
  const std::vector<std::string> base = concat({"run.checkpoint_dt=0"}, spec.overrides);
  const std::vector<Job> jobs = make_jobs(spec);
  CompareResult res;
  const std::vector<std::string> ref_over = reference_overrides(spec, base, res);
  StudyLog log("compare-integrators", jobs.size());
  const Reference ref = obtain_reference(spec, base, ref_over, log, res);
  res.quantities = spec.quantities;
  if (res.quantities.empty())
    for (const auto& [k, v] : ref.summary)
      if (ref.summary.kind(k) == SummaryKind::result) res.quantities.push_back(k);
  for (const auto& q : res.quantities)
    if (!ref.summary.count(q)) {
      std::string allowed;
      for (const auto& [k, v] : ref.summary) allowed += (allowed.empty() ? "" : ", ") + k;
      throw InputError("command line", "--quantity", "the reference run has no summary value '" +
                                                         q + "'; it has: " + allowed);
    }
  for (const auto& q : spec.histories) {
    std::string allowed;
    for (const auto& c : ref.history.columns) allowed += (allowed.empty() ? "" : ", ") + c;
    try {
      res.histories.push_back(ref.history.columns.at(ref.history.find(q)));
    } catch (const std::out_of_range&) {
      throw InputError("command line", "--history",
                       "the reference history has no column starting with '" + q + "'; it has: " +
                           (allowed.empty() ? "none (recompute the reference)" : allowed));
    }
  }

  // Timings are measured one run at a time so that wall_s is comparable between rows; the CSV
  // is rewritten after every run, so an interrupted study keeps what it has.
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    res.rows.push_back(run_job(spec, jobs[i], ref, res.quantities, spec.histories, i, log));
    if (!spec.output_dir.empty() && !res.rows.back().skipped) write_csv(spec, res, log.elapsed_s());
  }
  if (!spec.output_dir.empty()) {
    write_csv(spec, res, log.elapsed_s());
    if (spec.plots) write_plots(spec, res);
  }
  return res;
}

}  // namespace dela::tools
