// modal_vk.lco_sweep and modal_vk.boundary_sweep: each point is a sub-case of the same file
// with overrides, run by run_sweep ([modal_vk_sweep] threads at a time; with keep_runs each
// point keeps OUT/runs/<name>/ and the sweep resumes); results as CSV and PNG.
#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>

#include "core/errors.hpp"
#include "core/plot.hpp"
#include "core/sweep.hpp"
#include "modal_vk/analysis_options.hpp"
#include "modal_vk/analyses.hpp"

namespace dela::modal_vk {

namespace {

// Runs `analysis` for every swept value through run_sweep (core/sweep.hpp), in point order;
// an InputError in any point is re-thrown. With `continuation` (lco_sweep) the points run in
// sequence through run_continuation, each from the previous point's final state; the point
// names then carry their position, as a value may appear twice (up and down).
std::vector<CaseResult> run_points(AnalysisContext& ctx, const SweepSectionOptions& o,
                                   const std::string& analysis, const std::vector<double>& values) {
  std::vector<SweepPoint> points;
  const bool chain = o.continuation && analysis == "modal_vk.lco";
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string value = format_real(values[i], 17);
    const std::string name = o.parameter + "=" + format_real(values[i], 10);
    points.push_back({chain ? std::to_string(i) + "_" + name : name,
                      {"case.analysis=" + analysis, o.parameter + "=" + value}});
  }
  SweepOptions so;
  so.what = analysis == "modal_vk.lco" ? "modal_vk.lco_sweep" : "modal_vk.boundary_sweep";
  so.threads = o.threads;
  so.keep_runs = o.keep_runs;
  return chain ? run_continuation(ctx, points, so) : run_sweep(ctx, points, so);
}

double get(const Summary& s, const std::string& k, double def = NAN) {
  auto it = s.find(k);
  return it == s.end() ? def : it->second;
}

// Onset law: A ∝ (λ − λ_cr)^p near a supercritical Hopf bifurcation (p = ½); λ_cr from a
// flutter_boundary sub-case, the fit over the settled points within onset_range of it.
void fit_onset(AnalysisContext& ctx, const SweepSectionOptions& o, const std::vector<double>& xs,
               const std::vector<double>& amp) {
  auto& sum = ctx.result.summary;
  const CaseResult b = ctx.run_subcase({"case.analysis=modal_vk.flutter_boundary"});
  const double lcr = get(b.summary, "lambda_cr");
  if (std::isnan(lcr)) return;
  sum["lambda_cr"] = lcr;
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;  // log-log fit
  double ax = 0, ay = 0, axx = 0, axy = 0;         // A² linear in λ
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double e = (xs[i] - lcr) / lcr;
    if (!(e > 0.0 && e <= o.onset_range) || !(amp[i] > 0.0)) continue;
    const double X = std::log(xs[i] - lcr), Y = std::log(amp[i]);
    sx += X, sy += Y, sxx += X * X, sxy += X * Y, n += 1;
    const double A2 = amp[i] * amp[i];
    ax += xs[i], ay += A2, axx += xs[i] * xs[i], axy += xs[i] * A2;
  }
  sum["onset_points"] = n;
  if (n < 2) return;
  sum["onset_exponent"] = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double slope = (n * axy - ax * ay) / (n * axx - ax * ax);
  const double icpt = (ay - slope * ax) / n;
  sum["lambda_onset_fit"] = -icpt / slope;  // A² = slope (λ − λ_onset)
}

}  // namespace

void run_lco_sweep(AnalysisContext& ctx) {
  const auto o = read_options<SweepSectionOptions>(ctx.cfg);
  const std::vector<double> values = o.points();
  const std::vector<CaseResult> res = run_points(ctx, o, "modal_vk.lco", values);
  const std::string& key = o.parameter;
  Table t;
  t.columns = {key + " [-]",        "settled [-]",   "regime [-]",    "amplitude_probe [-]",
               "amplitude_max [-]", "frequency [-]", "t_settled [-]", "failed [-]"};
  t.notes.push_back(
      "modal_vk.lco_sweep: one modal_vk.lco run per value; regime -1 "
      "not_settled, 0 damped, 1 lco, 2 periodic_buckled, 3 chaotic; amplitudes "
      "only for settled runs (NaN otherwise)");
  std::vector<double> xs, amp, ampm;
  int settled = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const Summary& s = res[i].summary;
    const bool ok = !res[i].failed && get(s, "settled", 0.0) == 1.0;
    settled += ok;
    t.add_row({values[i], ok ? 1.0 : 0.0, get(s, "regime", -1.0), get(s, "amplitude_probe"),
               get(s, "amplitude_max"), get(s, "frequency"), get(s, "t_settled"),
               res[i].failed ? 1.0 : 0.0});
    if (ok) {
      xs.push_back(values[i]);
      amp.push_back(get(s, "amplitude_probe"));
      ampm.push_back(get(s, "amplitude_max"));
    }
  }
  auto& sum = ctx.result.summary;
  sum["points"] = static_cast<double>(values.size());
  sum["settled_points"] = settled;
  sum.declare({"points", "settled_points"}, SummaryKind::counter);

  if (o.fit_onset && o.parameter == "modal_vk.lambda") fit_onset(ctx, o, xs, amp);
  for (std::size_t i = 0; i < xs.size(); ++i) sum["amplitude_probe_" + std::to_string(i)] = amp[i];
  if (ctx.out.enabled()) {
    ctx.out.write("lco_sweep.csv", t.csv());
    PlotSpec spec;
    spec.title = "LCO amplitude vs " + key;
    spec.xlabel = key;
    spec.ylabel = "W/h";
    spec.series.push_back({"max |W| at probe", xs, amp, "o-"});
    spec.series.push_back({"max |W| over plate", xs, ampm, "s--"});
    plot_png(ctx.out.file("lco_sweep.png"), spec);
  }
}

void run_boundary_sweep(AnalysisContext& ctx) {
  const auto o = read_options<SweepSectionOptions>(ctx.cfg);
  const std::vector<double> values = o.points();
  const std::vector<CaseResult> res = run_points(ctx, o, "modal_vk.flutter_boundary", values);
  const std::string& key = o.parameter;
  Table t;
  t.columns = {
      key + " [-]", "found [-]", "lambda_cr [-]", "divergence [-]", "flutter_frequency [-]",
      "failed [-]"};
  t.notes.push_back("modal_vk.boundary_sweep: one modal_vk.flutter_boundary run per value");
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const Summary& s = res[i].summary;
    const bool ok = !res[i].failed && get(s, "found", 0.0) == 1.0;
    t.add_row({values[i], ok ? 1.0 : 0.0, get(s, "lambda_cr"), get(s, "divergence"),
               get(s, "flutter_frequency"), res[i].failed ? 1.0 : 0.0});
    if (ok) {
      xs.push_back(values[i]);
      ys.push_back(get(s, "lambda_cr"));
      ctx.result.summary["lambda_cr_" + std::to_string(i)] = ys.back();
    }
  }
  auto& sum = ctx.result.summary;
  sum["points"] = static_cast<double>(values.size());
  sum["found_points"] = static_cast<double>(xs.size());
  sum.declare({"points", "found_points"}, SummaryKind::counter)
      .declare({"monotone_increasing", "monotone_decreasing"}, SummaryKind::flag);
  if (!xs.empty()) {
    sum["lambda_cr_first"] = ys.front();
    sum["lambda_cr_last"] = ys.back();
    sum["lambda_cr_ratio"] = ys.back() / ys.front();  // sensitivity to the swept parameter
    bool inc = true, dec = true;
    for (std::size_t i = 1; i < ys.size(); ++i) {
      inc = inc && ys[i] > ys[i - 1];
      dec = dec && ys[i] < ys[i - 1];
    }
    sum["monotone_increasing"] = inc ? 1.0 : 0.0;
    sum["monotone_decreasing"] = dec ? 1.0 : 0.0;
  }
  if (ctx.out.enabled()) {
    ctx.out.write("boundary_sweep.csv", t.csv());
    PlotSpec spec;
    spec.title = "flutter boundary vs " + key;
    spec.xlabel = key;
    spec.ylabel = "lambda_cr";
    spec.series.push_back({"lambda_cr", xs, ys, "o-"});
    plot_png(ctx.out.file("boundary_sweep.png"), spec);
  }
}

}  // namespace dela::modal_vk
