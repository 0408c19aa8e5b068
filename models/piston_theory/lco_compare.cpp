// piston_theory.lco_compare: the same piston-theory panel ([plate_fe], [piston_theory], [run],
// [integrator] of the case) integrated with each structural model of [piston_theory_lco_compare] structures
// (linear, von-karman-global, corotational), one sub-case per structure (the case's own
// configuration with plate_fe.structure replaced, validated against the same schema), and the
// centre-deflection histories put side by side.
// Per structure k (summary keys with '-' -> '_'): amplitude_k = LCO half peak-to-peak of the
// probe deflection over the last window of [piston_theory_lco_compare] cycles maxima, in units of the
// thickness h (lco_measure.hpp), mean_k, peak_k, frequency_k (nondimensional radian
// frequency in tau = t (D/(rho h a^4))^1/2, Dowell's time, timed by the maxima at the point below), drift_k and growth_k against the
// window before, growth_rate_k = ln(growth_k)/(cycles periods) per unit tau, settled_k =
// settle_error_k < settle_tol (estimated distance to the settled amplitude, lco_measure.hpp;
// also for the point), wall_k [s]; amplitude_point_k the same
// half peak-to-peak at the node nearest to ([piston_theory_lco_compare] point_x, point_y) of the panel, and
// amplitude_max_k the largest max|w|/h over the nodes in the last window (modal_vk's
// amplitude_max). The centre of a fluttering panel is close to the node line of the second
// streamwise mode, so its amplitude is more sensitive to the mode mix than these two.
// Files: lco_compare.csv (t, tau, w/h at the probe and the point, max|w|/h, per structure),
// lco_compare.png (probe histories).
// Continuation ([piston_theory_lco_compare] lambdas, issue 18): above lambda ~ 950 the panel
// has two stable LCOs and a run from rest lands on either, depending on the mesh. With a list
// of lambdas every (structure, mesh) sub-run becomes a chain over them (core/sweep.hpp
// run_continuation): step s starts from the final state of step s - 1 at the same mesh, so all
// meshes, and the modal model's modal_vk.lco_sweep with continuation, follow the same branch.
// The keys above then end in _s<s>, lambda_s<s> is the step's lambda; lco_continuation.csv
// and .png hold them per step.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "core/plot.hpp"
#include "core/richardson.hpp"
#include "core/registry.hpp"
#include "core/sweep.hpp"
#include "piston_theory/lco_compare.hpp"
#include "piston_theory/lco_measure.hpp"
#include "piston_theory/piston_theory.hpp"
#include "plate_fe/plate_config.hpp"
#include "plate_fe/analyses.hpp"

namespace dela::piston {

void declare_lco_compare(Schema& s) {
  declare_options<LcoCompareOptions>(s);
  s.retire_section("lco_compare", "piston_theory_lco_compare");
}

std::vector<std::string> lco_structures(const Config& c) {
  return plate::read_structure_list(c, "piston_theory_lco_compare.structures",
                                    read_options<LcoCompareOptions>(c).structures);
}

int nearest_node(const plate::PlateStructure& s, double fx, double fy) {
  Eigen::Vector3d lo = s.mesh().nodes[0], hi = lo;
  for (const auto& X : s.mesh().nodes) lo = lo.cwiseMin(X), hi = hi.cwiseMax(X);
  const Eigen::Vector3d p(lo.x() + fx * (hi.x() - lo.x()), lo.y() + fy * (hi.y() - lo.y()), 0.0);
  std::size_t best = 0;
  for (std::size_t n = 1; n < s.mesh().num_nodes(); ++n)
    if ((s.mesh().nodes[n] - p).squaredNorm() < (s.mesh().nodes[best] - p).squaredNorm()) best = n;
  return int(best);
}

namespace {

struct SubRun {
  std::vector<double> t, w;  // time [s], probe deflection / h
  std::vector<double> w2;    // deflection / h at the second point
  std::vector<double> wmax;  // max |w| / h over the nodes
  LcoMeasure lco, lco2;
  double amplitude_max = 0.0;  // max of wmax over the last measurement window
  double wall = 0.0, steps = 0.0;
  bool failed = false;
  std::string failure;
  // The LCO frequency from the point's maxima (x = point_x): the centre lies near the node
  // line of the (2,1) component, and above lambda ~ 1100 its signal has 2-3 maxima per cycle
  // (modal_vk 16x5 at lambda = 1100: centre "frequency" 160.8 against 66.8 at 0.75a), so its
  // maxima do not time the cycle. The centre's maxima remain the fallback.
  double frequency() const { return lco2.measured ? lco2.frequency : lco.frequency; }
};

// What the comparison needs from the case, read once.
struct Study {
  std::vector<std::string> names;
  std::vector<int> meshes;  // empty: the case's own mesh
  std::size_t per = 1;      // sub-runs per structure
  LcoCompareOptions lo;
  PistonParams pp;
  plate::PlateOptions po;
  double T_s = 1.0;  // Dowell's time scale (rho h a^4/D)^1/2 of the case's structure
  std::string label(std::size_t j) const {
    return meshes.empty() ? names[j / per]
                          : names[j / per] + " " + std::to_string(meshes[j % per]) + "x" +
                                std::to_string(meshes[j % per]);
  }
  std::string key(std::size_t j) const {
    std::string k = plate::structure_key(names[j / per]);
    if (!meshes.empty()) k += "_" + std::to_string(meshes[j % per]);
    return k;
  }
};

Study read_study(AnalysisContext& ctx) {
  Study st;
  st.names = lco_structures(ctx.cfg);
  st.lo = read_options<LcoCompareOptions>(ctx.cfg);
  st.pp = piston_params(ctx.cfg);
  // The plate's own options through plate_fe's reader (no plate_fe key read here).
  st.po = plate::plate_options(ctx.cfg);
  auto m = ctx.make_model();
  const auto& sec = plate::as_plate(*m).structure().setup().section;
  const double a = st.pp.length;
  st.T_s = std::sqrt(sec.rho_h * a * a * a * a / sec.Db(0, 0));
  for (double n : st.lo.meshes) {
    if (n != std::floor(n))
      ctx.cfg.fail("piston_theory_lco_compare.meshes", "entries must be integers");
    st.meshes.push_back(int(n));
  }
  st.per = std::max<std::size_t>(st.meshes.size(), 1);
  return st;
}

// One sub-case per (structure, mesh): the case itself as a transient run with the structure
// (and mesh) overridden.
std::vector<SweepPoint> sweep_points(const Study& st) {
  std::vector<SweepPoint> pts;
  for (std::size_t j = 0; j < st.names.size() * st.per; ++j) {
    SweepPoint p{st.label(j),
                 {"case.analysis=transient", "plate_fe.structure=" + st.names[j / st.per]}};
    if (!st.meshes.empty()) {
      const std::string n = std::to_string(st.meshes[j % st.per]);
      p.overrides.push_back("plate_fe.n_chord=" + n);
      p.overrides.push_back("plate_fe.n_span=" + n);
    }
    pts.push_back(std::move(p));
  }
  return pts;
}

// The LCO measures of one sub-run from its history (probe, second point, max|w| columns).
SubRun measure(const CaseResult& r, const Study& st) {
  SubRun s;
  const double h = st.po.thickness;
  const int cycles = st.lo.cycles;
  s.failed = r.failed;
  s.failure = r.failure;
  s.wall = r.wall_s;
  s.steps = r.summary.count("steps") ? r.summary.at("steps") : double(r.stats.steps);
  if (!r.history.rows.empty()) {
    const std::size_t jw = r.history.find("probe_uz"), j2 = r.history.find("point_uz"),
                      jm = r.history.find("max_abs_uz");
    for (const auto& row : r.history.rows) {
      s.t.push_back(row[0]);
      s.w.push_back(row[jw] / h);
      s.w2.push_back(row[j2] / h);
      s.wmax.push_back(row[jm] / h);
    }
  }
  s.lco = measure_lco(s.t, s.w, st.po.stats_from, cycles);
  s.lco2 = measure_lco(s.t, s.w2, st.po.stats_from, cycles);
  // max|w| over the same window as the probe measurement (the last `cycles` periods).
  if (s.lco.measured && s.frequency() > 0.0) {
    const double from = s.t.back() - double(cycles) * 2.0 * M_PI / s.frequency();
    for (std::size_t i = 0; i < s.t.size() && i < s.wmax.size(); ++i)
      if (s.t[i] >= from) s.amplitude_max = std::max(s.amplitude_max, s.wmax[i]);
  }
  return s;
}

void put_summary(Summary& sum, const SubRun& s, const std::string& key, const Study& st) {
  const double T_s = st.T_s;
  const int cycles = st.lo.cycles;
  sum["amplitude_" + key] = s.lco.amplitude;
  sum["amplitude_point_" + key] = s.lco2.amplitude;
  sum["amplitude_max_" + key] = s.amplitude_max;
  sum["mean_" + key] = s.lco.mean;
  sum["peak_" + key] = s.lco.peak;
  sum["frequency_" + key] = s.frequency() * T_s;
  sum["drift_" + key] = s.lco.drift;
  sum["settle_error_" + key] = s.lco.settle_error;
  sum["settle_error_point_" + key] = s.lco2.settle_error;
  sum["growth_" + key] = s.lco.growth;
  // Exponential rate of the amplitude between the two windows (cycles periods apart), per
  // unit tau: ~0 for a settled LCO, the linear growth rate for an unbounded flutter.
  sum["growth_rate_" + key] =
      s.lco.growth > 0.0 ? std::log(s.lco.growth) * s.lco.frequency * T_s / (2.0 * M_PI * cycles)
                         : 0.0;
  // Settled: the estimated distance of both measured amplitudes to their settled values
  // (lco_measure.hpp) is below settle_tol, not merely the last change.
  sum["settled_" + key] = s.lco.measured && !s.failed && s.lco.settle_error < st.lo.settle_tol &&
                                  s.lco2.settle_error < st.lo.settle_tol
                              ? 1.0
                              : 0.0;
  sum["wall_" + key] = s.wall;
  sum["steps_" + key] = s.steps;
  sum.declare("settled_" + key, SummaryKind::flag)
      .declare("steps_" + key, SummaryKind::counter)
      .declare("wall_" + key, SummaryKind::diagnostic)
      .declare("drift_" + key, SummaryKind::diagnostic)
      .declare("settle_error_" + key, SummaryKind::diagnostic)
      .declare("settle_error_point_" + key, SummaryKind::diagnostic);
}

// Mesh limit from the last three meshes of the sequence (cell size 1/n).
void put_extrapolation(Summary& sum, const std::vector<SubRun>& runs, const Study& st,
                       const std::string& suffix = "") {
  const std::size_t per = st.per;
  const auto& meshes = st.meshes;
  if (meshes.size() < 3) return;
  for (std::size_t k = 0; k < st.names.size(); ++k) {
    const std::size_t j = k * per + per - 3;
    const std::array<double, 3> hs = {1.0 / meshes[per - 3], 1.0 / meshes[per - 2],
                                      1.0 / meshes[per - 1]};
    const std::string key = plate::structure_key(st.names[k]);
    const bool measured =
        runs[j].lco.measured && runs[j + 1].lco.measured && runs[j + 2].lco.measured;
    const bool measured2 =
        runs[j].lco2.measured && runs[j + 1].lco2.measured && runs[j + 2].lco2.measured;
    auto put = [&](const std::string& what, std::array<double, 3> v) {
      const Extrapolation e = measured ? richardson(hs, v) : Extrapolation{};
      sum[what + "_" + key + "_extrapolated" + suffix] = e.limit;
      sum[what + "_" + key + "_extrapolated_p2" + suffix] = e.limit_p2;
      sum[what + "_" + key + "_order" + suffix] = e.order;
    };
    put("amplitude",
        {runs[j].lco.amplitude, runs[j + 1].lco.amplitude, runs[j + 2].lco.amplitude});
    put("frequency", {runs[j].frequency() * st.T_s, runs[j + 1].frequency() * st.T_s,
                      runs[j + 2].frequency() * st.T_s});
    // The point amplitude (x = point_x): meshes with a node there (n a multiple of 4 for 0.75).
    const Extrapolation e2 = measured2 ? richardson(hs, {runs[j].lco2.amplitude,
                                                         runs[j + 1].lco2.amplitude,
                                                         runs[j + 2].lco2.amplitude})
                                       : Extrapolation{};
    sum["amplitude_point_" + key + "_extrapolated" + suffix] = e2.limit;
    sum["amplitude_point_" + key + "_extrapolated_p2" + suffix] = e2.limit_p2;
    sum["amplitude_point_" + key + "_order" + suffix] = e2.order;
  }
}

// Side-by-side table on the common output grid (shorter histories padded with NaN).
Table side_by_side(const std::vector<SubRun>& runs, const Study& st) {
  Table t;
  t.columns = {"t [s]", "tau [-]"};
  for (const char* what : {"w_probe/h ", "w_point/h ", "max|w|/h "})
    for (std::size_t j = 0; j < runs.size(); ++j) t.columns.push_back(what + st.label(j) + " [-]");
  std::size_t rows = 0;
  for (const auto& s : runs) rows = std::max(rows, s.t.size());
  const SubRun* longest = &runs[0];
  for (const auto& s : runs)
    if (s.t.size() == rows) longest = &s;
  for (std::size_t i = 0; i < rows; ++i) {
    std::vector<double> row = {longest->t[i], longest->t[i] / st.T_s};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const auto& s : runs) row.push_back(i < s.w.size() ? s.w[i] : nan);
    for (const auto& s : runs) row.push_back(i < s.w2.size() ? s.w2[i] : nan);
    for (const auto& s : runs) row.push_back(i < s.wmax.size() ? s.wmax[i] : nan);
    t.add_row(row);
  }
  t.notes.push_back("plate_fe_piston, lambda = " + format_real(st.pp.lambda) +
                    ", mass ratio = " + format_real(st.pp.mass_ratio) +
                    ", M = " + format_real(st.pp.mach) + ", mesh " + std::to_string(st.po.n_chord) +
                    "x" + std::to_string(st.po.n_span) + "x2, tau = t/" + format_real(st.T_s, 8) +
                    " s");
  for (std::size_t j = 0; j < runs.size(); ++j)
    t.notes.push_back(st.label(j) + ": amplitude " + format_real(runs[j].lco.amplitude, 6) +
                      " h, drift " + format_real(runs[j].lco.drift, 3) + ", growth " +
                      format_real(runs[j].lco.growth, 6));
  return t;
}

// Probe histories; a structure that grows without bound is cut where it leaves twice the
// largest bounded amplitude (the CSV has it all).
PlotSpec history_plot(const std::vector<SubRun>& runs, const Study& st) {
  const double settle_tol = st.lo.settle_tol;
  double bound = 0.0;
  for (const auto& s : runs)
    if (s.lco.measured && s.lco.growth < 1.0 + settle_tol) bound = std::max(bound, s.lco.peak);
  if (bound == 0.0) bound = std::numeric_limits<double>::infinity();
  PlotSpec spec;
  spec.title = "centre deflection, lambda = " + format_real(st.pp.lambda);
  spec.xlabel = "tau = t (D/(rho h a^4))^1/2";
  spec.ylabel = "w_probe / h";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    PlotSeries ps;
    ps.label = st.label(k);
    const LcoMeasure& l = runs[k].lco;
    if (l.measured && l.drift < settle_tol)
      ps.label += " (A = " + format_real(l.amplitude, 4) + " h)";
    else if (l.measured && l.growth > 1.0)
      ps.label += " (grows, rate " +
                  format_real(std::log(l.growth) * l.frequency * st.T_s /
                                  (2.0 * M_PI * st.lo.cycles),
                              4) +
                  " per unit tau)";
    ps.style = "-";
    bool cut = false;
    for (std::size_t i = 0; i < runs[k].t.size(); ++i) {
      if (std::abs(runs[k].w[i]) > 2.0 * bound) {
        cut = true;
        break;
      }
      ps.x.push_back(runs[k].t[i] / st.T_s);
      ps.y.push_back(runs[k].w[i]);
    }
    if (cut) ps.label += ", cut at |w| > " + format_real(2.0 * bound, 3) + " h";
    spec.series.push_back(ps);
  }
  return spec;
}

// Continuation in lambda: one chain per (structure, mesh), `threads` chains at a time; step s
// of every chain is [j][s].
std::vector<std::vector<CaseResult>> run_chains(AnalysisContext& ctx, const Study& st) {
  const std::vector<SweepPoint> base = sweep_points(st);
  const std::vector<double>& lambdas = st.lo.lambdas;
  std::vector<std::vector<CaseResult>> out(base.size());
  parallel_for(
      base.size(),
      [&](std::size_t j) {
        std::vector<SweepPoint> chain;
        for (std::size_t s = 0; s < lambdas.size(); ++s) {
          SweepPoint p = base[j];
          p.name += " s" + std::to_string(s) + " lambda=" + format_real(lambdas[s], 10);
          p.overrides.push_back("piston_theory.lambda=" + format_real(lambdas[s], 17));
          chain.push_back(std::move(p));
        }
        out[j] = run_continuation(ctx, chain, SweepOptions{"lco_compare", 1, true, true});
      },
      st.lo.threads);
  return out;
}

// The continuation's summary (keys _s<s>) and its table: per step, lambda and each sub-run's
// amplitudes and frequency, then the mesh limits.
void summarize_chains(AnalysisContext& ctx, const std::vector<std::vector<CaseResult>>& chains,
                      const Study& st) {
  auto& sum = ctx.result.summary;
  const std::vector<double>& lambdas = st.lo.lambdas;
  Table t;
  t.columns = {"step [-]", "lambda [-]"};
  for (std::size_t j = 0; j < chains.size(); ++j)
    for (const char* what : {"w_point/h ", "w_probe/h ", "omega "})
      t.columns.push_back(what + st.label(j) + " [-]");
  t.notes.push_back("piston_theory.lco_compare continuation: step s starts from step s - 1's "
                    "final state at the same mesh; half peak-to-peak amplitudes, omega in tau");
  std::string failures;
  PlotSpec spec;
  spec.title = "LCO branch followed in lambda (continuation)";
  spec.xlabel = "lambda";
  spec.ylabel = "w/h at x = point_x (half peak-to-peak)";
  spec.series.resize(chains.size());
  for (std::size_t j = 0; j < chains.size(); ++j) spec.series[j] = {st.label(j), {}, {}, "o-"};
  for (std::size_t s = 0; s < lambdas.size(); ++s) {
    const std::string suffix = "_s" + std::to_string(s);
    std::vector<SubRun> runs;
    std::vector<double> row = {double(s), lambdas[s]};
    for (std::size_t j = 0; j < chains.size(); ++j) {
      runs.push_back(measure(chains[j][s], st));
      const SubRun& r = runs.back();
      put_summary(sum, r, st.key(j) + suffix, st);
      if (r.failed) failures += st.label(j) + " lambda " + format_real(lambdas[s]) + ": " + r.failure + "; ";
      row.insert(row.end(), {r.lco2.amplitude, r.lco.amplitude, r.frequency() * st.T_s});
      spec.series[j].x.push_back(lambdas[s]);
      spec.series[j].y.push_back(r.lco2.amplitude);
    }
    sum["lambda" + suffix] = lambdas[s];
    put_extrapolation(sum, runs, st, suffix);
    t.add_row(row);
  }
  if (!failures.empty()) {
    ctx.result.failed = true;
    ctx.result.failure = "piston_theory.lco_compare: " + failures;
  }
  if (!ctx.out.enabled()) return;
  ctx.out.write("lco_continuation.csv", t.csv());
  plot_png(ctx.out.file("lco_continuation.png"), spec);
}

}  // namespace

// The sub-runs go through run_sweep: progress per finished point and the sub-runs' own
// progress lines (prefixed by the point's label); with an output folder each keeps its run in
// OUT/runs/<label>/, so an interrupted comparison resumes (finished points read back,
// interrupted ones from their checkpoint.bin if [run] checkpoint_dt is set).
void run_lco_compare(AnalysisContext& ctx) {
  const Study st = read_study(ctx);
  if (!st.lo.lambdas.empty()) return summarize_chains(ctx, run_chains(ctx, st), st);
  const std::vector<CaseResult> results = run_sweep(
      ctx, sweep_points(st), SweepOptions{"lco_compare", st.lo.threads, true, true});
  std::vector<SubRun> runs;
  for (const auto& r : results) runs.push_back(measure(r, st));
  auto& sum = ctx.result.summary;
  std::string failures;
  for (std::size_t j = 0; j < runs.size(); ++j) {
    put_summary(sum, runs[j], st.key(j), st);
    if (runs[j].failed) failures += st.label(j) + ": " + runs[j].failure + "; ";
  }
  put_extrapolation(sum, runs, st);
  if (!failures.empty()) {
    ctx.result.failed = true;
    ctx.result.failure = "piston_theory.lco_compare: " + failures;
  }
  if (!ctx.out.enabled()) return;
  ctx.out.write("lco_compare.csv", side_by_side(runs, st).csv());
  plot_png(ctx.out.file("lco_compare.png"), history_plot(runs, st));
}

}  // namespace dela::piston
