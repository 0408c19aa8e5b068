// Limit-cycle assessment of a time history: detects that the transient has died out and
// classifies the motion (Dowell 1975 ch. 3; Dowell, J. Sound Vib. 85(3), 1982):
//   damped            the oscillation decayed below `damped_tol` (flat or buckled static state);
//   lco               a stationary periodic oscillation crossing the undeflected position;
//   periodic_buckled  a stationary periodic oscillation about a buckled position that never
//                     crosses W = 0;
//   chaotic           at the end of the run the window extremes still wander without a trend
//                     (aperiodic, bounded);
//   not_settled       still drifting (e.g. slow growth close to onset): no amplitude reported.
//
// Stationarity test: the last three windows of length T_w (a whole number `cycles` of the
// current period, measured from the last maxima of W_probe: wiggles of a flat top dropped,
// and with k maxima per cycle the lag after which the maxima repeat, as near a node line of
// one mode of the cycle — the panel centre above lambda ~ 1100, issue 18) are compared; the motion is
// settled when the maxima and minima of W_probe and the maximum of max|W| change from window
// to window by less than `rel_tol` of the amplitude AND the distance from the last window's
// value to the settled value, estimated from the ratio of the last two changes (geometric
// approach), is below it too. The amplitude is then measured over the last window only, so
// that this distance bounds its error (issue 11: the last two windows held a decaying
// overshoot, +0.14 % at λ = 800 with 8×3 modes).
#pragma once

#include <string>
#include <vector>

namespace dela::modal_vk {

enum class Regime { not_settled = -1, damped = 0, lco = 1, periodic_buckled = 2, chaotic = 3 };
std::string regime_name(Regime r);

struct Samples {
  std::vector<double> t, w, wmax;  // time, W at the probe, max |W| over the plate
  void add(double ti, double wi, double mi) {
    t.push_back(ti);
    w.push_back(wi);
    wmax.push_back(mi);
  }
};

struct LcoOptions {
  double rel_tol = 1e-3;     // stationarity of the window extremes, relative to amplitude
  double damped_tol = 1e-6;  // oscillation range (W/h) below which the motion is "damped"
  int cycles = 6;            // periods per window
  double min_window = 1.0;   // shortest window (nondimensional time) before periods are known
};

struct LcoResult {
  bool settled = false;
  Regime regime = Regime::not_settled;
  double t_settled = 0.0;         // start of the three stationary windows
  double amplitude_probe = 0.0;   // max |W_probe| over the stationary windows
  double half_range_probe = 0.0;  // (max − min)/2 of W_probe
  double mean_probe = 0.0;        // (max + min)/2 of W_probe
  double amplitude_max = 0.0;     // max over the windows of max|W| on the plate
  double frequency = 0.0;         // 2π / period (nondimensional radian frequency)
  double period = 0.0;
  double window = 0.0;       // length of each comparison window; the last is [t1 − window, t1]
  double peak_spread = 0.0;  // spread of the maxima in the last window / amplitude
  std::string message;
};

// `final` = the run has reached its end time: an unsettled history is then classified as
// chaotic or not_settled.
LcoResult assess_lco(const Samples& s, const LcoOptions& opt, bool final);

}  // namespace dela::modal_vk
