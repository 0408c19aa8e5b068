// dela stable-step: see tools.hpp for the stability criterion and the bisection.
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/case_runner.hpp"
#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/plot.hpp"
#include "core/state_layout.hpp"
#include "tool_common.hpp"
#include "tools.hpp"

namespace dela::tools {

namespace {

constexpr int kMaxDoublings = 30;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double norm2(const std::vector<double>& y) {
  double s = 0;
  for (double v : y) s += v * v;
  return std::sqrt(s);
}

// A block's top-level name: "structure" for "structure.q" (its nested layout), else its own.
std::string top_level(const std::string& block) { return block.substr(0, block.find('.')); }

// Squared 2-norms of y over each top-level block, in order of first appearance.
std::vector<std::pair<std::string, double>> block_norms2(const StateLayout& layout,
                                                         const std::vector<double>& y) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& b : layout.blocks()) {
    const std::string name = top_level(b.name);
    if (out.empty() || out.back().first != name) out.push_back({name, 0.0});
    for (std::size_t i = b.offset; i < b.offset + b.size; ++i) out.back().second += y[i] * y[i];
  }
  return out;
}

void check_spec(const StableStepSpec& s) {
  if (s.tables.empty()) throw InputError("command line", "--tables", "give at least one table");
  if (s.steps < 1) throw InputError("command line", "--steps", "must be a positive integer");
  if (!(s.growth > 1)) throw InputError("command line", "--growth", "must be a number > 1");
  if (!(s.rel_tol > 0 && s.rel_tol < 1))
    throw InputError("command line", "--rel-tol", "must be in (0, 1)");
  if (s.dt_start < 0) throw InputError("command line", "--dt-start", "must be >= 0");
}

class Prober {
 public:
  Prober(const StableStepSpec& spec, std::vector<std::string> overrides, double t0,
         const StateLayout& layout, const std::vector<double>& y0)
      : spec_(spec), over_(std::move(overrides)), t0_(t0), layout_(layout), y0_(y0) {}

  // One fixed-step run of spec.steps steps at h: stable or not, and its cost per step.
  bool stable(double h, double& evals_per_step) {
    ++runs_;
    const double span = static_cast<double>(spec_.steps) * h;
    const CaseResult r = run(h, span);
    if (r.failed || r.final_state.empty()) {
      why_ = r.failed ? "solver failure" : "no final state";
      return false;
    }
    if (r.final_state.size() != y0_.size()) {
      why_ = "final state of another size";
      return false;
    }
    why_ = growth_violation(layout_, y0_, r.final_state, spec_.growth);
    if (why_.rfind("block ", 0) == 0) {
      // A block grew: the physics (a fluttering plate) or the step? The same span at h/2.
      const CaseResult half = run(0.5 * h, span);
      if (!half.failed && half.final_state.size() == y0_.size())
        why_ = growth_violation(layout_, y0_, r.final_state, spec_.growth, &half.final_state);
    }
    if (!why_.empty()) return false;
    const long evals = r.stats.rhs_evals + r.stats.rhs_evals_implicit;
    evals_per_step = r.stats.steps > 0 ? static_cast<double>(evals) / static_cast<double>(r.stats.steps) : kNaN;
    return true;
  }
  int runs() const { return runs_; }
  const std::string& why() const { return why_; }  // why the last unstable run was

 private:
  CaseResult run(double h, double span) const {
    std::vector<std::string> o = over_;
    o.push_back("integrator.dt=" + fmt(h, 17));
    o.push_back("run.t_end=" + fmt(t0_ + span, 17));
    o.push_back("run.output_dt=" + fmt(span, 17));
    RunOptions quiet;
    quiet.progress = false;
    CaseResult r = run_case(spec_.case_file, o, quiet);
    if (r.interrupt_signal) throw SolverError("stable-step: interrupted", r.t_reached);
    return r;
  }

  const StableStepSpec& spec_;
  std::vector<std::string> over_;
  double t0_;
  const StateLayout& layout_;
  const std::vector<double>& y0_;
  std::string why_;
  int runs_ = 0;
};

StableStepRow bisect(const StableStepSpec& spec, const std::string& table, Prober& p, double h0,
                     double hint, const StudyLog& log, std::size_t index) {
  StableStepRow row;
  row.table = table;
  log.start(index, table);
  double lo = 0, hi = 0, cost_lo = kNaN, cost = kNaN;
  std::string why_hi;  // what made the run at hi unstable
  // Bracket [lo stable, hi unstable] from h0.
  if (p.stable(h0, cost)) {
    lo = h0, cost_lo = cost;
    for (int k = 0; k < kMaxDoublings && hi == 0; ++k) {
      const double h = 2 * lo;
      if (p.stable(h, cost)) lo = h, cost_lo = cost;
      else hi = h, why_hi = p.why();
    }
  } else {
    hi = h0, why_hi = p.why();
    for (int k = 0; k < kMaxDoublings && lo == 0; ++k) {
      const double h = hi / 2;
      if (p.stable(h, cost)) lo = h, cost_lo = cost;
      else hi = h, why_hi = p.why();
    }
  }
  if (lo == 0 || hi == 0) {
    row.status = lo == 0 ? "no stable step" : "no instability";
    row.dt = lo == 0 ? kNaN : lo;
    row.dt_unstable = hi == 0 ? kNaN : hi;
  } else {
    while (hi - lo > spec.rel_tol * lo) {
      const double h = 0.5 * (lo + hi);
      if (p.stable(h, cost)) lo = h, cost_lo = cost;
      else hi = h, why_hi = p.why();
    }
    row.status = "ok";
    row.dt = lo;
    row.dt_unstable = hi;
  }
  row.cfl = hint > 0 ? row.dt / hint : kNaN;
  row.evals_per_step = cost_lo;
  row.evals_per_time = cost_lo / row.dt;
  row.runs = p.runs();
  log.done(index, table + ": dt " + fmt(row.dt, 6) + " (" + row.status + ", " +
                      std::to_string(row.runs) + " runs" +
                      (why_hi.empty() ? "" : "; unstable at " + fmt(hi, 6) + ": " + why_hi) + ")");
  return row;
}

void write_outputs(const StableStepSpec& spec, const StableStepResult& res) {
  std::ostringstream csv;
  csv << "# dela stable-step " << spec.case_file.string() << "\n"
      << "# stable: " << spec.steps << " fixed steps complete with ||y_N|| <= " << fmt(spec.growth)
      << " ||y_0||, for the whole state and each top-level block nonzero at t0; bisection to rel_tol " << fmt(spec.rel_tol) << "\n"
      << "# hint: " << res.hint_how << "\n"
      << "table,dt,dt_unstable,cfl,evals_per_step,evals_per_time,runs,status\n";
  for (const auto& r : res.rows)
    csv << r.table << "," << fmt(r.dt, 10) << "," << fmt(r.dt_unstable, 10) << "," << fmt(r.cfl, 10)
        << "," << fmt(r.evals_per_step, 6) << "," << fmt(r.evals_per_time, 10) << "," << r.runs
        << "," << r.status << "\n";
  write_file_atomic(spec.output_dir / "stable_step.csv", csv.str());
  if (!spec.plots) return;
  PlotSpec p;
  p.title = "largest stable step: " + spec.case_file.filename().string();
  p.xlabel = res.hint > 0 ? "stable step / the model's stable-step hint (CFL)" : "stable step";
  p.ylabel = "right-hand-side evaluations per unit time";
  p.logy = true;
  for (const auto& r : res.rows)
    if (std::isfinite(r.dt))
      p.series.push_back({r.table, {res.hint > 0 ? r.cfl : r.dt}, {r.evals_per_time}, "o"});
  plot_png(spec.output_dir / "stable_step.png", p);
}

}  // namespace

std::string growth_violation(const StateLayout& layout, const std::vector<double>& y0,
                             const std::vector<double>& yN, double growth,
                             const std::vector<double>* y_half) {
  if (y0.size() != layout.size() || yN.size() != layout.size() ||
      (y_half && y_half->size() != layout.size()))
    throw std::logic_error("growth_violation: vectors do not match the layout");
  const double n = norm2(yN);
  if (!std::isfinite(n)) return "non-finite state";
  if (n > growth * norm2(y0)) return "the state";
  const auto b0 = block_norms2(layout, y0), bN = block_norms2(layout, yN);
  const auto bH = y_half ? block_norms2(layout, *y_half) : bN;
  for (std::size_t k = 0; k < b0.size(); ++k) {
    if (!(b0[k].second > 0)) continue;  // at rest at t0: only in the total
    const double ratio = std::sqrt(bN[k].second / b0[k].second);
    if (!(ratio <= growth)) {
      // The growth the same span shows at h/2 is the physics': only the excess counts.
      const double excess = y_half ? std::sqrt(bN[k].second / bH[k].second) : ratio;
      if (!(excess <= growth))
        return "block " + b0[k].first + " (x" + fmt(ratio, 3) +
               (y_half ? ", x" + fmt(excess, 3) + " over h/2" : std::string()) + ")";
    }
  }
  return "";
}

StableStepResult stable_step(const StableStepSpec& spec) {
  check_spec(spec);
  const std::vector<std::string> base = concat({"run.checkpoint_dt=0"}, spec.overrides);
  // Every table's configuration is checked before any run.
  std::vector<std::vector<std::string>> table_over;
  for (const auto& t : spec.tables) {
    table_over.push_back(concat(base, spec_overrides(t)));
    (void)load_study_case(spec.case_file, concat(table_over.back(), {"integrator.dt=1"}));
  }
  const Config cfg = load_study_case(spec.case_file, base);
  const auto model = registry().models().at(cfg.text("case.model")).make(cfg);
  std::vector<double> y0(model->size());
  model->initial_state(y0);
  const double y0_norm = norm2(y0);
  const StateLayout& layout = model->layout();
  StableStepResult res;
  const StepHint hint = stable_step_hint(*model, cfg.real("run.t0"), y0);
  res.hint = hint.from_model ? hint.h : 0.0;
  res.hint_how = hint.how;
  const double h0 = spec.dt_start > 0 ? spec.dt_start : hint.h;
  if (!(h0 > 0))
    throw InputError("command line", "--dt-start",
                     "the case gives no stable-step hint (" + hint.how + "); give a starting step");
  if (spec.dt_start > 0) res.hint_how += "; bisection started at --dt-start " + fmt(h0);

  if (!(y0_norm > 0))
    throw InputError(spec.case_file.string(), "(initial state)",
                     "is zero: the growth criterion ||y_N|| <= growth ||y_0|| needs a nonzero start");

  StudyLog log("stable-step", spec.tables.size());
  log.note("start step " + fmt(h0, 6) + " from " + res.hint_how);
  for (std::size_t i = 0; i < spec.tables.size(); ++i) {
    Prober p(spec, table_over[i], cfg.real("run.t0"), layout, y0);
    res.rows.push_back(bisect(spec, spec.tables[i], p, h0, res.hint, log, i));
  }
  if (!spec.output_dir.empty()) write_outputs(spec, res);
  return res;
}

}  // namespace dela::tools
