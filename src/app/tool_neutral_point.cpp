// dela neutral-point: the parameter value at which a transient case turns from decaying to
// growing (the flutter onset), from the growth rate of one history column (tools.hpp).
//
// Growth rate of a column x(t_i) (fit_growth):
//   1. extrema: every interior sample that is a strict local maximum or minimum of x (after
//      t_settle), refined to the vertex of the parabola through it and its two neighbours
//      (core/extremum.hpp); then a zig-zag filter: a reversal counts only if it swings by at
//      least 0.1 (max − min of x after t_settle), and of consecutive extrema of one kind the
//      most extreme is kept (the wiggles of higher modes on the dominant one would otherwise be
//      half-cycles of near-zero amplitude), giving (t_k, x_k), alternately maxima and minima;
//   2. half-cycle amplitudes A_k = |x_k − x_{k−1}| / 2 at the times t̄_k = (t_k + t_{k−1}) / 2:
//      for x = c + e^{σt} cos(ωt + φ) the extrema alternate in sign about c, so that
//      A_k = e^{σ t̄_k} cosh(σ Δ / 2) with Δ = π/ω — the offset c drops out and
//      A_{k+1}/A_k = e^{σΔ} exactly, whatever the phase;
//   3. σ = the least-squares slope of ln A_k against t̄_k over the last 2·cycles amplitudes
//      (the last `cycles` periods; all after t_settle if fewer), ω = π / (mean spacing of t̄_k).
// For an energy column (E_tot = T + U ∝ e^{2σt}(a + b cos 2ωt)) the same fit gives 2σ: its
// sign changes at the same point. σ is in the inverse time unit of the case.
//
// Growth rate of the dominant mode (fit_growth_pencil, `--fit pencil`): the matrix pencil of
// Hua & Sarkar (1990, IEEE Trans. ASSP 38, 814) on the uniformly sampled x_i = x(t_0 + iΔ),
// i = 0..n−1, t_0 ≥ settle, modelled as x_i = Σ_k c_k z_k^i with z_k = e^{s_k Δ}:
//   1. Hankel matrix Y_{ij} = x_{i+j}, (n − m) × (m + 1), pencil parameter m = n/2;
//   2. its thin SVD Y = U Σ Vᵀ; V_r = the first `order` right singular vectors, (m + 1) × r;
//   3. z_k = eigenvalues of V₁⁺ V₂ (V₁ = V_r without its last row, V₂ without its first);
//   4. c = the least-squares solution of the Vandermonde system Σ_k c_k z_k^i = x_i;
//   5. the dominant mode = the pole with Im s_k > 0 (an oscillation; the offset is the pole at
//      s = 0) and the largest |c_k|; σ = Re s_k, ω = Im s_k, amplitude 2|c_k| at t_0.
// Two modes of near frequencies beat on the tip history near a flutter boundary, so the extrema
// fit's σ depends on its window; the pencil separates them (tests/app/test_neutral_point.cpp,
// NeutralPoint.PencilSeparatesTwoBeatingModes). σ is then the rate of the mode that carries the
// most amplitude over the whole window [settle, t_end], at the amplitude the run reaches there
// (written as `amplitude` in neutral_point.csv: the statement "σ at a stated amplitude").
//
// Neutral point: σ(p) at both ends of [lo, hi]; while they have the same sign the end with
// the smaller |σ| is moved outwards by the bracket's width (the lower end halved instead if
// that would cross zero from a positive value), at most kMaxExpand times; then regula falsi
// with the Illinois modification (the retained end's σ halved when the same end is kept twice)
//   p_new = (p_lo σ_hi − p_hi σ_lo) / (σ_hi − σ_lo),
// until the bracket, or the change of p_new from the previous point, is below rel_tol |p_new|
// or |σ(p_new)| is below sigma_tol, at most max_iter runs. The root is the last regula-falsi point (linear interpolation of σ between
// the final bracket ends). Every run keeps its folder OUT/runs/<param>=<value>/ and is read
// back if the study is run again (resume).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <Eigen/Dense>
#include <complex>

#include "core/case_runner.hpp"
#include "core/errors.hpp"
#include "core/extremum.hpp"
#include "core/output.hpp"
#include "core/plot.hpp"
#include "tool_common.hpp"
#include "tools.hpp"

namespace dela::tools {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMaxExpand = 4;
constexpr double kMinSwing = 0.1;  // fit_growth's zig-zag threshold, of the range of x

void check_spec(const NeutralPointSpec& s) {
  if (s.parameter.find('.') == std::string::npos)
    throw InputError("command line", "--parameter", "must be section.key, not '" + s.parameter + "'");
  if (!(std::isfinite(s.lo) && std::isfinite(s.hi) && s.lo < s.hi))
    throw InputError("command line", "--bracket", "must be LO,HI with LO < HI");
  if (s.history.empty()) throw InputError("command line", "--history", "give a history column");
  if (s.cycles < 1) throw InputError("command line", "--cycles", "must be a positive integer");
  if (!(s.rel_tol > 0 && s.rel_tol < 1)) throw InputError("command line", "--rel-tol", "must be in (0, 1)");
  if (s.max_iter < 1) throw InputError("command line", "--max-iter", "must be a positive integer");
  if (s.fit != "extrema" && s.fit != "pencil")
    throw InputError("command line", "--fit", "must be extrema or pencil, not '" + s.fit + "'");
  if (s.order < 2) throw InputError("command line", "--order", "must be an integer >= 2");
}

class Evaluator {
 public:
  // The log counts against the most runs the search can make.
  Evaluator(const NeutralPointSpec& spec, NeutralPointResult& res)
      : spec_(spec), res_(res), log_("neutral-point", static_cast<std::size_t>(2 + kMaxExpand + spec.max_iter)) {}

  const NeutralPointRow& at(double p) {
    NeutralPointRow row;
    row.value = p;
    const std::string name = spec_.parameter + "=" + fmt(p, 10);
    RunOptions o;
    o.progress = false;
    o.resume = !spec_.output_dir.empty();
    if (!spec_.output_dir.empty()) o.output_dir = spec_.output_dir / "runs" / name;
    log_.start(res_.rows.size(), name);
    const PlotSuppressor no_run_plots;  // a history.png per run costs a Python start each
    const CaseResult r = run_case(spec_.case_file, concat(spec_.overrides, {name}), o);
    if (r.interrupt_signal) throw SolverError("neutral-point: interrupted", r.t_reached);
    row.failed = r.failed;
    row.t_reached = r.t_reached;
    const auto& cols = r.history.columns;
    const std::size_t j = static_cast<std::size_t>(
        std::find_if(cols.begin(), cols.end(), [&](const std::string& c) { return c.rfind(spec_.history, 0) == 0; }) -
        cols.begin());
    if (j >= cols.size())
      throw InputError(spec_.case_file.string(), "--history",
                       "no history column starts with '" + spec_.history + "'");
    res_.column = r.history.columns[j];
    const GrowthFit f =
        spec_.fit == "pencil" ? fit_growth_pencil(r.history.column(0), r.history.column(j), spec_.settle, spec_.order)
                              : fit_growth(r.history.column(0), r.history.column(j), spec_.cycles, spec_.settle);
    row.sigma = f.sigma, row.omega = f.omega, row.amplitudes = f.amplitudes, row.amplitude = f.amplitude;
    row.t_first = f.t_first, row.t_last = f.t_last;
    row.status = f.amplitudes < 2 ? "too few extrema" : (r.failed ? "solver failure: " + r.failure : "ok");
    log_.done(res_.rows.size(), name + ": sigma " + fmt(row.sigma, 6) + " (" + std::to_string(f.amplitudes) +
                                    " amplitudes, " + row.status + ")");
    if (!(f.amplitudes >= 2 && std::isfinite(f.sigma)))
      throw SolverError("neutral-point: no growth rate at " + name + " (" + row.status +
                            "; run longer or give --settle / --cycles)", r.t_reached);
    res_.rows.push_back(row);
    return res_.rows.back();
  }

 private:
  const NeutralPointSpec& spec_;
  NeutralPointResult& res_;
  StudyLog log_;
};

// The bracket [lo, hi] with sigma of opposite signs (expanded if needed); false if none.
bool bracket(const NeutralPointSpec& s, Evaluator& ev, double& lo, double& slo, double& hi, double& shi) {
  lo = s.lo, hi = s.hi;
  slo = ev.at(lo).sigma, shi = ev.at(hi).sigma;
  for (int k = 0; k < kMaxExpand && (slo > 0) == (shi > 0); ++k) {
    const double w = hi - lo;
    if (std::abs(slo) < std::abs(shi)) {
      hi = lo, shi = slo;
      lo = (lo > 0 && lo - w <= 0) ? lo / 2 : lo - w;
      slo = ev.at(lo).sigma;
    } else {
      lo = hi, slo = shi;
      hi = hi + w;
      shi = ev.at(hi).sigma;
    }
  }
  return (slo > 0) != (shi > 0);
}

void write_outputs(const NeutralPointSpec& s, const NeutralPointResult& res) {
  std::ostringstream csv;
  csv << "# dela neutral-point " << s.case_file.string() << " --parameter " << s.parameter << "\n"
      << (s.fit == "pencil"
              ? "# sigma: real part of the dominant pole of a matrix pencil of order " + std::to_string(s.order) +
                    " on '" + res.column + "' after t = " + fmt(s.settle) + "\n"
              : "# sigma: least-squares slope of ln(half peak-to-peak amplitude) of '" + res.column +
                    "' against time over the last " + std::to_string(s.cycles) + " cycles after t = " +
                    fmt(s.settle) + "\n")
      << "# root " << fmt(res.root, 10) << " (" << res.status << "), final bracket [" << fmt(res.lo, 10)
      << ", " << fmt(res.hi, 10) << "]\n"
      << "value,sigma,omega,amplitudes,amplitude,t_first,t_last,t_reached,status\n";
  for (const auto& r : res.rows)
    csv << fmt(r.value, 12) << "," << fmt(r.sigma, 10) << "," << fmt(r.omega, 10) << "," << r.amplitudes
        << "," << fmt(r.amplitude, 6) << "," << fmt(r.t_first, 8) << "," << fmt(r.t_last, 8) << "," << fmt(r.t_reached, 8) << ",\""
        << r.status << "\"\n";
  write_file_atomic(s.output_dir / "neutral_point.csv", csv.str());
  PlotSpec p;
  p.title = "growth rate of " + res.column + ": " + s.case_file.filename().string();
  p.xlabel = s.parameter;
  p.ylabel = "growth rate sigma";
  std::vector<NeutralPointRow> sorted = res.rows;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
  PlotSeries runs{"runs", {}, {}, "o-"};
  for (const auto& r : sorted) runs.x.push_back(r.value), runs.y.push_back(r.sigma);
  p.series.push_back(runs);
  if (std::isfinite(res.root))
    p.series.push_back({"neutral point " + fmt(res.root, 5), {res.root}, {0.0}, "r*"});
  p.series.push_back({"sigma = 0", {sorted.front().value, sorted.back().value}, {0.0, 0.0}, "k:"});
  plot_png(s.output_dir / "neutral_point.png", p);
}

}  // namespace

GrowthFit fit_growth(const std::vector<double>& t, const std::vector<double>& x, int cycles, double settle) {
  GrowthFit f;
  struct Extremum {
    double t, x;
    bool max;
  };
  std::vector<Extremum> raw;  // every sampled extremum after settle, parabola-refined
  double xmin = INFINITY, xmax = -INFINITY;
  for (std::size_t i = 1; i + 1 < x.size() && i < t.size(); ++i) {
    if (t[i] < settle) continue;
    xmin = std::min(xmin, x[i]), xmax = std::max(xmax, x[i]);
    const bool max = x[i] > x[i - 1] && x[i] >= x[i + 1], min = x[i] < x[i - 1] && x[i] <= x[i + 1];
    if (!max && !min) continue;
    const auto [tv, xv] = parabola_vertex(t, x, i);
    raw.push_back({tv, xv, max});
  }
  // The zig-zag filter of step 1.
  const double swing = kMinSwing * (xmax - xmin);
  std::vector<Extremum> kept;
  for (const Extremum& e : raw) {
    if (kept.empty()) {
      kept.push_back(e);
    } else if (e.max == kept.back().max) {
      if (e.max ? e.x > kept.back().x : e.x < kept.back().x) kept.back() = e;  // more extreme
    } else if (std::abs(e.x - kept.back().x) >= swing) {
      kept.push_back(e);  // a reversal; a smaller one is a wiggle and is passed over
    }
  }
  std::vector<double> te, xe;
  for (const Extremum& e : kept) te.push_back(e.t), xe.push_back(e.x);
  std::vector<double> ta, la;  // amplitude times, ln amplitudes
  for (std::size_t k = 1; k < te.size(); ++k) {
    const double a = 0.5 * std::abs(xe[k] - xe[k - 1]);
    if (a > 0) ta.push_back(0.5 * (te[k] + te[k - 1])), la.push_back(std::log(a));
  }
  const std::size_t keep = std::min(ta.size(), static_cast<std::size_t>(2 * cycles));
  f.amplitudes = static_cast<int>(keep);
  f.sigma = f.omega = f.t_first = f.t_last = kNaN;
  if (keep < 2) return f;
  const std::size_t b = ta.size() - keep;
  double mt = 0, ml = 0;
  for (std::size_t k = b; k < ta.size(); ++k) mt += ta[k], ml += la[k];
  mt /= static_cast<double>(keep), ml /= static_cast<double>(keep);
  double stt = 0, stl = 0;
  for (std::size_t k = b; k < ta.size(); ++k) stt += (ta[k] - mt) * (ta[k] - mt), stl += (ta[k] - mt) * (la[k] - ml);
  f.sigma = stl / stt;
  f.t_first = ta[b], f.t_last = ta.back();
  f.amplitude = std::exp(la[b]);
  f.omega = M_PI * static_cast<double>(keep - 1) / (f.t_last - f.t_first);
  return f;
}

GrowthFit fit_growth_pencil(const std::vector<double>& t, const std::vector<double>& x, double settle, int order) {
  GrowthFit f;
  f.sigma = f.omega = f.t_first = f.t_last = f.amplitude = kNaN;
  std::size_t i0 = 0;
  while (i0 < t.size() && t[i0] < settle) ++i0;
  const std::size_t n = std::min(t.size(), x.size()) - std::min(i0, std::min(t.size(), x.size()));
  const std::size_t m = n / 2;
  if (n < 4 || m < static_cast<std::size_t>(order) + 1) return f;
  const double dt = (t[i0 + n - 1] - t[i0]) / static_cast<double>(n - 1);
  for (std::size_t i = 1; i < n; ++i)  // the pencil needs one sampling step
    if (std::abs(t[i0 + i] - t[i0 + i - 1] - dt) > 1e-3 * dt)
      throw InputError("history", "t", "pencil fit: the history is not uniformly sampled near t = " + fmt(t[i0 + i]));
  const auto ni = static_cast<Eigen::Index>(n), mi = static_cast<Eigen::Index>(m);
  const Eigen::Index r = order;
  Eigen::MatrixXd y(ni - mi, mi + 1);
  for (Eigen::Index i = 0; i < ni - mi; ++i)
    for (Eigen::Index j = 0; j <= mi; ++j) y(i, j) = x[i0 + static_cast<std::size_t>(i + j)];
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(y, Eigen::ComputeThinV);
  const Eigen::MatrixXd v = svd.matrixV().leftCols(r);
  const Eigen::MatrixXd zmat = v.topRows(mi).completeOrthogonalDecomposition().solve(v.bottomRows(mi));
  const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(zmat, false).eigenvalues();
  Eigen::MatrixXcd vander(ni, r);
  for (Eigen::Index k = 0; k < r; ++k) {
    std::complex<double> p = 1.0;
    for (Eigen::Index i = 0; i < ni; ++i) vander(i, k) = p, p *= z(k);
  }
  Eigen::VectorXcd xs(ni);
  for (Eigen::Index i = 0; i < ni; ++i) xs(i) = x[i0 + static_cast<std::size_t>(i)];
  const Eigen::VectorXcd c = vander.colPivHouseholderQr().solve(xs);
  double best = -1;
  for (Eigen::Index k = 0; k < r; ++k) {
    const std::complex<double> sk = std::log(z(k)) / dt;
    if (!(sk.imag() > 0) || std::abs(c(k)) <= best) continue;
    best = std::abs(c(k));
    f.sigma = sk.real(), f.omega = sk.imag(), f.amplitude = 2 * best;
  }
  f.t_first = t[i0], f.t_last = t[i0 + n - 1];
  f.amplitudes = std::isfinite(f.omega) ? static_cast<int>(f.omega * (f.t_last - f.t_first) / M_PI) : 0;
  return f;
}

NeutralPointResult neutral_point(const NeutralPointSpec& s) {
  check_spec(s);
  for (double p : {s.lo, s.hi})  // both ends' configurations before any run
    (void)load_study_case(s.case_file, concat(s.overrides, {s.parameter + "=" + fmt(p, 17)}));
  NeutralPointResult res;
  Evaluator ev(s, res);
  double lo, slo, hi, shi;
  if (!bracket(s, ev, lo, slo, hi, shi)) {
    res.status = "no sign change";
    res.root = kNaN;
  } else {
    int last = 0;  // +1: lo was replaced by the last point, -1: hi
    res.status = "max-iter";
    double prev = kNaN;
    for (int it = 0; it < s.max_iter; ++it) {
      const double p = (lo * shi - hi * slo) / (shi - slo);
      res.root = p;
      if (hi - lo <= s.rel_tol * std::abs(p) || std::abs(p - prev) <= s.rel_tol * std::abs(p)) {
        res.status = "converged";
        break;
      }
      prev = p;
      const double sp = ev.at(p).sigma;
      if (std::abs(sp) <= s.sigma_tol) {
        res.status = "converged (|sigma| <= sigma_tol)";
        break;
      }
      if ((sp > 0) == (slo > 0)) {
        lo = p, slo = sp;
        if (last == 1) shi *= 0.5;  // hi retained twice: Illinois
        last = 1;
      } else {
        hi = p, shi = sp;
        if (last == -1) slo *= 0.5;
        last = -1;
      }
    }
  }
  res.lo = lo, res.hi = hi;
  if (!s.output_dir.empty()) write_outputs(s, res);
  return res;
}

}  // namespace dela::tools
