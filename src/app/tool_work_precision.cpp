// dela work-precision: see tools.hpp for the step sequence, the order and the cost at a target
// accuracy. The runs and the reference are compare-integrators'; the stable steps stable-step's.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/plot.hpp"
#include "tool_common.hpp"
#include "tools.hpp"

namespace dela::tools {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_spec(const WorkPrecisionSpec& s) {
  if (s.compare.tables.empty()) throw InputError("command line", "--tables", "give at least one table");
  if (!s.compare.dts.empty() || !s.compare.rtols.empty())
    throw InputError("command line", "--dt/--rtol",
                     "work-precision chooses the steps itself (from each table's stable step)");
  if (s.levels < 1 || s.levels > 20) throw InputError("command line", "--levels", "must be 1..20");
  if (!(s.refine > 1)) throw InputError("command line", "--refine", "must be a number > 1");
  if (s.stable_steps < 1) throw InputError("command line", "--stable-steps", "must be >= 1");
  for (double e : s.targets)
    if (!(e > 0 && e < 1)) throw InputError("command line", "--targets", "must lie in (0, 1)");
}

// The error e of a row (see tools.hpp): the first history column, else the final state.
double row_error(const CompareRow& r) {
  if (r.failed || r.skipped) return kNaN;
  return r.history_errors.empty() ? r.error : r.history_errors.front();
}

// Rows of one table, coarse to fine.
std::vector<const CompareRow*> rows_of(const CompareResult& c, const std::string& table) {
  std::vector<const CompareRow*> v;
  for (const auto& r : c.rows)
    if (r.table == table) v.push_back(&r);
  std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->step_or_tol > b->step_or_tol; });
  return v;
}

double observed_order(const std::vector<const CompareRow*>& rows) {
  std::vector<const CompareRow*> ok;
  for (auto* r : rows)
    if (row_error(*r) > kWorkPrecisionFloor) ok.push_back(r);
  if (ok.size() < 2) return kNaN;
  const auto* a = ok[ok.size() - 2];
  const auto* b = ok.back();
  return std::log(row_error(*a) / row_error(*b)) / std::log(a->step_or_tol / b->step_or_tol);
}

// Rows that failed at the start of the sequence (stable over stable_steps steps, not over the
// case's span) are passed over: the first row that ran is where stability allows.
WorkPrecisionTarget cost_at(const std::vector<const CompareRow*>& rows, double target) {
  WorkPrecisionTarget t{kNaN, kNaN};
  std::size_t first = 0;
  while (first < rows.size() && !std::isfinite(row_error(*rows[first]))) ++first;
  if (first == rows.size()) return t;
  if (row_error(*rows[first]) <= target) {
    t.evals = static_cast<double>(rows[first]->rhs_evals);
    t.wall_s = rows[first]->wall_s;
    t.stability_limited = true;
    return t;
  }
  for (std::size_t k = first + 1; k < rows.size(); ++k) {
    const double e0 = row_error(*rows[k - 1]), e1 = row_error(*rows[k]);
    if (!(e0 >= target && e1 <= target && e1 > 0)) continue;
    const double w = e0 == e1 ? 1.0 : std::log(e0 / target) / std::log(e0 / e1);
    auto lerp = [&](double a, double b) { return std::exp(std::log(a) + w * (std::log(b) - std::log(a))); };
    t.evals = lerp(static_cast<double>(rows[k - 1]->rhs_evals), static_cast<double>(rows[k]->rhs_evals));
    t.wall_s = lerp(std::max(rows[k - 1]->wall_s, 1e-9), std::max(rows[k]->wall_s, 1e-9));
    return t;
  }
  return t;
}

void mark_cheapest(std::vector<WorkPrecisionRow>& rows, std::size_t n_targets) {
  for (std::size_t j = 0; j < n_targets; ++j) {
    WorkPrecisionTarget *be = nullptr, *bw = nullptr;
    for (auto& r : rows) {
      auto& t = r.targets[j];
      if (std::isfinite(t.evals) && (!be || t.evals < be->evals)) be = &t;
      if (std::isfinite(t.wall_s) && (!bw || t.wall_s < bw->wall_s)) bw = &t;
    }
    if (be) be->cheapest_evals = true;
    if (bw) bw->cheapest_wall = true;
  }
}

void write_outputs(const WorkPrecisionSpec& spec, const WorkPrecisionResult& res) {
  std::ostringstream csv;
  csv << "# dela work-precision " << spec.compare.case_file.string() << "\n"
      << "# error e: " << res.error_name << " (runs: work_precision.csv; stable steps: "
      << "stable_step/stable_step.csv)\n"
      << "# order: of the two finest rows with e > " << fmt(kWorkPrecisionFloor)
      << "; evals_at_E / wall_at_E: cost to reach e = E (log-linear between rows); "
      << "flag_at_E: s = stability-limited (already the stable step is that accurate), "
      << "* = cheapest in evals, + = cheapest in wall time\n"
      << "table,stable_dt,order";
  for (double e : spec.targets) csv << ",evals_at_" << fmt(e, 3) << ",wall_at_" << fmt(e, 3) << ",flag_at_" << fmt(e, 3);
  csv << "\n";
  for (const auto& r : res.rows) {
    csv << r.table << "," << fmt(r.stable_dt, 10) << "," << fmt(r.order, 4);
    for (const auto& t : r.targets)
      csv << "," << fmt(t.evals, 6) << "," << fmt(t.wall_s, 4) << ","
          << (t.stability_limited ? "s" : "") << (t.cheapest_evals ? "*" : "") << (t.cheapest_wall ? "+" : "");
    csv << "\n";
  }
  write_file_atomic(spec.compare.output_dir / "work_precision_summary.csv", csv.str());
  if (!spec.compare.plots) return;
  // Error against the step in units of the table's own stable step: the slope is the order,
  // the left end how accurate the scheme is where stability stops it.
  PlotSpec p;
  p.title = "error vs step: " + spec.compare.case_file.filename().string();
  p.xlabel = "step / the table's own largest stable step";
  p.ylabel = res.error_name;
  p.logx = p.logy = true;
  for (const auto& r : res.rows) {
    PlotSeries s{r.table, {}, {}, "o-"};
    for (const auto* c : rows_of(res.compare, r.table))
      if (row_error(*c) > 0) s.x.push_back(c->step_or_tol / r.stable_dt), s.y.push_back(row_error(*c));
    p.series.push_back(s);
  }
  plot_png(spec.compare.output_dir / "error_vs_step.png", p);
}

}  // namespace

WorkPrecisionResult work_precision(const WorkPrecisionSpec& spec) {
  check_spec(spec);
  const CompareSpec& cs = spec.compare;
  const Config cfg = load_study_case(cs.case_file, cs.overrides);
  const double out_dt = cfg.real("run.output_dt");
  if (!(out_dt > 0))
    throw InputError(cs.case_file.string(), "run.output_dt", "must be > 0 for a work-precision study");
  // The history columns named exist (time, then the model's diagnostics) before anything runs.
  if (!cs.histories.empty()) {
    const auto model = registry().models().at(cfg.text("case.model")).make(cfg);
    Table columns;
    columns.columns = concat({model->time_label()}, model->diagnostic_names());
    for (const auto& q : cs.histories)
      try {
        (void)columns.find(q);
      } catch (const std::out_of_range&) {
        std::string allowed;
        for (const auto& c : columns.columns) allowed += (allowed.empty() ? "" : ", ") + c;
        throw InputError("command line", "--history",
                         "the case's history has no column starting with '" + q + "'; it has: " + allowed);
      }
  }
  // Every table's configuration is checked (by stable_step) before any run.
  StableStepSpec ss;
  ss.case_file = cs.case_file;
  ss.tables = cs.tables;
  ss.steps = spec.stable_steps;
  ss.rel_tol = spec.stable_rel_tol;
  ss.overrides = cs.overrides;
  ss.output_dir = cs.output_dir.empty() ? cs.output_dir : cs.output_dir / "stable_step";
  ss.plots = cs.plots;
  WorkPrecisionResult res;
  res.stable = stable_step(ss).rows;

  CompareSpec run = cs;
  std::vector<std::string> unstable;
  run.tables.clear();
  for (const auto& r : res.stable) {
    if (!std::isfinite(r.dt)) {
      unstable.push_back(r.table);
      continue;
    }
    const double n0 = std::max(1.0, std::ceil(out_dt / r.dt * (1 - 1e-12)));
    std::vector<double> dts;
    for (int k = 0; k < spec.levels; ++k) dts.push_back(out_dt / (n0 * std::pow(spec.refine, k)));
    run.tables.push_back(r.table);
    run.table_dts.push_back(dts);
  }
  if (run.reference.empty()) {
    double finest = run.table_dts.empty() ? 0 : run.table_dts.front().back();
    for (const auto& l : run.table_dts) finest = std::min(finest, l.back());
    const double h_ref = finest / kReferenceRefine;
    run.reference = {"integrator.method=erk", "integrator.table=ARKODE_VERNER_8_5_6",
                     "integrator.dt=" + fmt(h_ref, 17)};
    run.reference_why = "Verner 8(5)6 at the fixed step " + fmt(h_ref, 6) + " = finest step / " +
                        fmt(kReferenceRefine) + " (work-precision default)";
  }
  for (const auto& t : unstable)
    StudyLog("work-precision", 0).note("no stable step found for " + t + ": left out of the study");
  if (run.tables.empty()) throw SolverError("work-precision: no table has a stable step", cfg.real("run.t0"));
  res.compare = compare_integrators(run);
  res.error_name = res.compare.histories.empty()
                       ? "relative L2 error of the final state"
                       : "max |" + res.compare.histories.front() + " - ref| / max |ref|";
  for (const auto& s : res.stable) {
    if (!std::isfinite(s.dt)) continue;
    WorkPrecisionRow row;
    row.table = s.table;
    row.stable_dt = s.dt;
    const auto rows = rows_of(res.compare, s.table);
    row.order = observed_order(rows);
    for (double e : spec.targets) row.targets.push_back(cost_at(rows, e));
    res.rows.push_back(row);
  }
  mark_cheapest(res.rows, spec.targets.size());
  if (!cs.output_dir.empty()) write_outputs(spec, res);
  return res;
}

}  // namespace dela::tools
