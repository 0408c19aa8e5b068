#include "modal_vk/lco.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/extremum.hpp"

namespace dela::modal_vk {

std::string regime_name(Regime r) {
  switch (r) {
    case Regime::not_settled:
      return "not_settled";
    case Regime::damped:
      return "damped";
    case Regime::lco:
      return "lco";
    case Regime::periodic_buckled:
      return "periodic_buckled";
    case Regime::chaotic:
      return "chaotic";
  }
  return "?";
}

namespace {

struct Peak {
  double t, v;
};

// Local maxima (sign = +1) or minima (sign = −1) of v, refined by a parabola through the
// three samples around each: sampled extremes would differ between windows by the sampling
// phase, O((ωΔt)²), which is comparable to the stationarity tolerance.
std::vector<Peak> extrema(const std::vector<double>& t, const std::vector<double>& v, double sign) {
  std::vector<Peak> p;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    const double a = sign * v[i - 1], b = sign * v[i], c = sign * v[i + 1];
    if (!(b > a && b >= c)) continue;
    const auto [tv, vv] = parabola_vertex(t, v, i);
    p.push_back({tv, vv});
  }
  return p;
}

struct WindowStats {
  double wmax = -INFINITY, wmin = INFINITY, mmax = -INFINITY;
  double smax = -INFINITY, smin = INFINITY;  // sampled, for the damped test
  int maxima = 0;
  double peak_lo = INFINITY, peak_hi = -INFINITY;
};

WindowStats window(const Samples& s, const std::vector<Peak>& mx, const std::vector<Peak>& mn,
                   const std::vector<Peak>& pm, double lo, double hi) {
  WindowStats w;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (s.t[i] < lo || s.t[i] > hi) continue;
    w.smax = std::max(w.smax, s.w[i]);
    w.smin = std::min(w.smin, s.w[i]);
    w.mmax = std::max(w.mmax, s.wmax[i]);
  }
  w.wmax = w.smax;
  w.wmin = w.smin;
  for (const auto& p : mx)
    if (p.t >= lo && p.t <= hi) {
      w.wmax = std::max(w.wmax, p.v);
      ++w.maxima;
      w.peak_lo = std::min(w.peak_lo, p.v);
      w.peak_hi = std::max(w.peak_hi, p.v);
    }
  for (const auto& p : mn)
    if (p.t >= lo && p.t <= hi) w.wmin = std::min(w.wmin, p.v);
  for (const auto& p : pm)
    if (p.t >= lo && p.t <= hi) w.mmax = std::max(w.mmax, p.v);
  return w;
}

// Maxima per cycle: the smallest k (up to kMaxPeaksPerCycle) for which the last `cycles`
// periods of maxima repeat with lag k, |v_i - v_(i-k)| <= kRepeatTol of the half range; 1 if
// none does (a transient, or aperiodic motion). The probe may lie near a node line of a mode
// of the cycle (the panel centre and the (2,1) component): above lambda ~ 1100 its signal has
// 2-3 maxima per cycle, and the intervals between successive maxima are fractions of the period
// (16x5 modes at lambda = 1100: "frequency" 160.8 against 66.8 at x = 0.75a; README of
// validation/plate_piston_lco). piston_theory's lco_measure times the cycle at another point
// instead; here the probe is the only recorded point, so the repeat of the maxima sequence
// identifies the cycle. A single-peaked cycle gives k = 1: the period is then computed as before.
constexpr int kMaxPeaksPerCycle = 4;
constexpr double kRepeatTol = 1e-2;

int peaks_per_cycle(const std::vector<Peak>& mx, const std::vector<Peak>& mn, int cycles) {
  const std::size_t n = mx.size();
  for (int k = 1; k <= kMaxPeaksPerCycle; ++k) {
    const std::size_t span = static_cast<std::size_t>(cycles) * k;
    if (n < span + k) break;
    double hi = -INFINITY, lo = INFINITY;
    for (std::size_t i = n - span - k; i < n; ++i) hi = std::max(hi, mx[i].v);
    for (const auto& p : mn)
      if (p.t >= mx[n - span - k].t) lo = std::min(lo, p.v);
    const double half = 0.5 * (hi - lo);
    if (!(half > 0.0)) break;
    bool repeats = true;
    for (std::size_t i = n - span; i < n && repeats; ++i)
      repeats = std::abs(mx[i].v - mx[i - k].v) <= kRepeatTol * half;
    if (repeats) return k;
  }
  return 1;
}

// The extrema without wiggles: a flat top with a shallow dip reads as two maxima in some
// cycles and as one in others (the centre at lambda = 1200: maxima 0.470 and 0.495 with a
// dip to 0.469 between them, the small one missing whenever the dip falls between samples),
// so that no lag repeats. In time order, an extremum that differs from the one before by less
// than kWiggle of the swing before that is dropped, and of two adjacent extrema of one kind
// the larger (smaller) is kept. Without wiggles the lists come back unchanged.
constexpr double kWiggle = 0.05;

void drop_wiggles(std::vector<Peak>& mx, std::vector<Peak>& mn) {
  struct E {
    double t, v;
    bool max;
  };
  std::vector<E> e;
  for (const auto& p : mx) e.push_back({p.t, p.v, true});
  for (const auto& p : mn) e.push_back({p.t, p.v, false});
  std::stable_sort(e.begin(), e.end(), [](const E& a, const E& b) { return a.t < b.t; });
  std::vector<E> k;
  for (const E& x : e) {
    if (!k.empty() && k.back().max == x.max) {
      if (x.max ? x.v > k.back().v : x.v < k.back().v) k.back() = x;
      continue;
    }
    const std::size_t n = k.size();
    if (n >= 2 && std::abs(x.v - k[n - 1].v) < kWiggle * std::abs(k[n - 1].v - k[n - 2].v))
      continue;
    k.push_back(x);
  }
  mx.clear();
  mn.clear();
  for (const E& x : k) (x.max ? mx : mn).push_back({x.t, x.v});
}

// Period from the last `cycles` periods of maxima of W_probe (median of the lag-k intervals,
// k maxima per cycle, wiggles dropped); 0 if too few.
double last_period(std::vector<Peak> mx, std::vector<Peak> mn, int cycles) {
  drop_wiggles(mx, mn);
  if (mx.size() < static_cast<std::size_t>(cycles) + 1) return 0.0;
  const std::size_t k = static_cast<std::size_t>(peaks_per_cycle(mx, mn, cycles));
  std::vector<double> d;
  for (std::size_t i = mx.size() - cycles * k; i < mx.size(); ++i) d.push_back(mx[i].t - mx[i - k].t);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

// The distance from the value reported (the last window's) to the settled value must be
// below the tolerance. For a geometric approach of the window values a_k (ratio
// ρ = d2/d1 in (0, 1)) that distance is d2 ρ/(1 − ρ), which matters close to onset where
// the cycle is approached slowly; for alternating changes (ρ < 0) the settled value lies
// between the last two. The last change itself must be small too, and a change that does
// not contract (ρ ≥ 1: noise of a settled cycle) is accepted only far below the tolerance.
bool settled_sequence(double a0, double a1, double a2, double tol) {
  const double d1 = a1 - a0, d2 = a2 - a1;
  if (std::abs(d2) > tol) return false;
  const double rho = d1 != 0.0 ? d2 / d1 : 2.0;
  if (rho <= 0.0) return std::abs(d1) <= tol;  // alternating: a∞ between a1 and a2
  if (rho >= 1.0) return std::abs(d2) <= 0.1 * tol;
  return std::abs(d2) * rho / (1.0 - rho) <= tol;
}

// The extremes of the history and the three comparison windows ending at its last sample.
struct Windows {
  std::vector<Peak> mx, mn, pm;  // maxima, minima of W_probe; maxima of max|W|
  double period = 0.0, Tw = 0.0, t1 = 0.0;
  WindowStats w0, w1, w2;
  double half = 0.0, mean = 0.0;  // of W_probe over the last window
};

// A settled result of regime g from the last window: the earlier windows still hold what is
// left of the transient (a decaying overshoot reads high in them).
void fill_settled(LcoResult& r, Regime g, const Windows& w) {
  r.settled = true;
  r.regime = g;
  r.t_settled = w.t1 - 3.0 * w.Tw;
  r.window = w.Tw;
  r.half_range_probe = w.half;
  r.mean_probe = w.mean;
  r.amplitude_probe = std::max(std::abs(w.w2.wmax), std::abs(w.w2.wmin));
  r.amplitude_max = w.w2.mmax;
  r.period = w.period;
  r.frequency = w.period > 0.0 ? 2.0 * std::numbers::pi / w.period : 0.0;
  r.peak_spread =
      w.w2.maxima > 0 && w.half > 0 ? (w.w2.peak_hi - w.w2.peak_lo) / w.half : 0.0;
}

// End of run without stationarity: a steady trend of the window maxima means the motion is
// still evolving (not settled); wandering extremes without a trend mean aperiodic motion.
LcoResult unsettled(const Samples& s, const Windows& w) {
  std::vector<double> highs;
  for (int k = 5; k >= 1; --k) {
    const double lo = w.t1 - k * w.Tw, hi = w.t1 - (k - 1) * w.Tw;
    if (lo < s.t.front()) continue;
    highs.push_back(window(s, w.mx, w.mn, w.pm, lo, hi).wmax -
                    window(s, w.mx, w.mn, w.pm, lo, hi).wmin);
  }
  int ups = 0, downs = 0;
  for (std::size_t i = 1; i < highs.size(); ++i) (highs[i] > highs[i - 1] ? ups : downs)++;
  LcoResult r;
  r.settled = false;
  r.period = w.period;
  r.amplitude_probe = 0.0;
  if (highs.size() >= 4 && ups > 0 && downs > 0) {
    r.regime = Regime::chaotic;
    r.message = "bounded aperiodic motion: window extremes wander without a trend";
  } else {
    r.regime = Regime::not_settled;
    r.message = "transient has not died out by the end of the run (increase run.t_end)";
  }
  r.amplitude_max = w.w2.mmax;  // the envelope seen, reported separately as peak_*
  r.half_range_probe = w.half;
  r.mean_probe = w.mean;
  return r;
}

}  // namespace

LcoResult assess_lco(const Samples& s, const LcoOptions& opt, bool final) {
  LcoResult r;
  if (s.t.size() < 8) {
    r.message = "too few samples";
    return r;
  }
  Windows w;
  w.mx = extrema(s.t, s.w, 1.0);
  w.mn = extrema(s.t, s.w, -1.0);
  w.pm = extrema(s.t, s.wmax, 1.0);
  w.period = last_period(w.mx, w.mn, opt.cycles);
  w.Tw = w.period > 0.0 ? std::max(opt.cycles * w.period, 1e-12) : opt.min_window;
  w.t1 = s.t.back();
  const double Tw = w.Tw, t1 = w.t1;
  if (t1 - s.t.front() < 3.0 * Tw) {
    r.message = final ? "the run ended before three comparison windows (increase run.t_end)"
                      : "history shorter than three windows";
    return r;
  }
  w.w0 = window(s, w.mx, w.mn, w.pm, t1 - 3.0 * Tw, t1 - 2.0 * Tw);
  w.w1 = window(s, w.mx, w.mn, w.pm, t1 - 2.0 * Tw, t1 - Tw);
  w.w2 = window(s, w.mx, w.mn, w.pm, t1 - Tw, t1);
  const WindowStats &w0 = w.w0, &w1 = w.w1, &w2 = w.w2;
  w.half = 0.5 * (w2.wmax - w2.wmin);
  w.mean = 0.5 * (w2.wmax + w2.wmin);

  // Damped: the oscillation range has decayed below the tolerance (and is not growing).
  const double range2 = w2.smax - w2.smin, range1 = w1.smax - w1.smin;
  if (range2 < opt.damped_tol * std::max(1.0, std::abs(w.mean)) && range2 <= range1 + 1e-300) {
    fill_settled(r, Regime::damped, w);
    r.period = r.frequency = 0.0;
    r.half_range_probe = 0.5 * range2;
    r.message = "oscillation decayed to a static state";
    return r;
  }
  if (w.period > 0.0 && w2.maxima >= opt.cycles - 1) {
    const double A = std::max(w.half, 1e-300);
    const double Am = std::max(w2.mmax, 1e-300);
    const bool stationary = settled_sequence(w0.wmax, w1.wmax, w2.wmax, opt.rel_tol * A) &&
                            settled_sequence(w0.wmin, w1.wmin, w2.wmin, opt.rel_tol * A) &&
                            settled_sequence(w0.mmax, w1.mmax, w2.mmax, opt.rel_tol * Am);
    if (stationary) {
      const bool one_sided = w2.wmin > 0.0 || w2.wmax < 0.0;
      fill_settled(r, one_sided ? Regime::periodic_buckled : Regime::lco, w);
      r.message =
          one_sided ? "periodic oscillation about a buckled position" : "limit-cycle oscillation";
      return r;
    }
  }
  if (!final) {
    r.message = "transient not yet died out";
    return r;
  }
  return unsettled(s, w);
}

}  // namespace dela::modal_vk
