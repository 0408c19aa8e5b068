// Options of the modal_vk analyses, each bound once to its key (core/options.hpp): the member
// initializer is the default. Every modal_vk analysis declares all four sections, so one case
// file serves all of them and `--case.analysis=...` or a sweep's sub-cases switch analysis on
// the same file. Renamed in session 4 (issue 9): [modal_vk_static] → [modal_vk_static], [modal_vk_stability] →
// [modal_vk_stability], [modal_vk_lco] → [modal_vk_lco], [modal_vk_sweep] → [modal_vk_sweep].
#pragma once

#include <string>
#include <vector>

#include "core/options.hpp"
#include "modal_vk/lco.hpp"

namespace dela::modal_vk {

inline constexpr long kMaxLoadSteps = 100000;
inline constexpr double kMaxScanPoints = 1e5;
inline constexpr double kMaxSweepPoints = 1e4;

struct StaticOptions {
  std::string parameter = "none";
  int steps = 1;
  template <class B>
  static void bind(B& b) {
    b.section("modal_vk_static", "modal_vk.static: load stepping of the static equilibrium")
        .choice("parameter", &StaticOptions::parameter, {"none", "pressure", "RT", "Rx", "Ry"},
                "load stepped from 0 to its [modal_vk] value (none: one solve at full load)")
        .integer("steps", &StaticOptions::steps, "number of load steps",
                 Range::closed(1, kMaxLoadSteps));
  }
};

struct StabilityOptions {
  double lambda_min = 0.0, lambda_max = 5000.0, lambda_step = 25.0;
  double rtol = 1e-5;
  double zeta_min = 1e-6;
  template <class B>
  static void bind(B& b) {
    using S = StabilityOptions;
    b.section("modal_vk_stability", "modal_vk.flutter_boundary: search for λ_cr")
        .real("lambda_min", &S::lambda_min, "lower end of the λ scan", Range::non_negative())
        .real("lambda_max", &S::lambda_max, "upper end of the λ scan", Range::positive())
        .real("lambda_step", &S::lambda_step, "scan step before bisection", Range::positive())
        .real("rtol", &S::rtol, "bisection stops when the bracket is below rtol·λ",
              Range::half_open(0.0, 1e-2))
        .real("zeta_min", &S::zeta_min,
              "a complex eigenvalue pair counts as flutter only above this equivalent damping "
              "ratio |Im Ω|/(2 Re Ω): rejects rounding of degenerate uncoupled pairs (μ/M = 0)",
              Range::closed(0.0, 0.1));
  }
};

struct LcoSectionOptions {
  double check_dt = 5.0;
  template <class B>
  static void bind(B& b) {
    using S = LcoSectionOptions;
    b.section("modal_vk_lco", "modal_vk.lco: detection of the end of the transient")
        .real("rel_tol", &S::rel_tol, "window extremes must agree to rel_tol of the amplitude",
              Range::half_open(0.0, 0.1))
        .real("damped_tol", &S::damped_tol,
              "oscillation range (W/h) below which the motion is damped", Range::positive())
        .integer("cycles", &S::cycles, "periods per comparison window", Range::at_least(2))
        .real("min_window", &S::min_window,
              "window length before a period is known (nondim. time)", Range::positive())
        .real("check_dt", &S::check_dt, "interval between stationarity checks (nondim. time)",
              Range::positive());
  }
  // The stationarity test's options (lco.hpp), as members the binder can point at.
  double rel_tol = LcoOptions{}.rel_tol, damped_tol = LcoOptions{}.damped_tol;
  int cycles = LcoOptions{}.cycles;
  double min_window = LcoOptions{}.min_window;
  LcoOptions lco() const { return {rel_tol, damped_tol, cycles, min_window}; }
};

struct SweepSectionOptions {
  std::string parameter = "modal_vk.lambda";
  std::vector<double> values = {};
  double from = 400.0, to = 1200.0;
  long count = 9;
  long threads = 0;
  bool keep_runs = false;
  bool fit_onset = false;
  bool continuation = false;
  double onset_range = 0.1;
  template <class B>
  static void bind(B& b) {
    using S = SweepSectionOptions;
    b.section("modal_vk_sweep", "modal_vk.lco_sweep / modal_vk.boundary_sweep: swept parameter")
        .text("parameter", &S::parameter, "section.key that is swept")
        .reals("values", &S::values, "explicit list of values (overrides from/to/count)")
        .real("from", &S::from, "first value")
        .real("to", &S::to, "last value")
        .integer("count", &S::count, "number of evenly spaced values",
                 Range::at_least(1))  // upper bound: check_sweep (register.cpp)
        .integer("threads", &S::threads, "worker threads (0: all cores)", Range::non_negative())
        .flag("keep_runs", &S::keep_runs,
              "keep every point's output in OUT/runs/<value>/ (summary, history, checkpoints "
              "with [run] checkpoint_dt): a sweep run again into the same OUT resumes")
        .flag("continuation", &S::continuation,
              "lco_sweep: run the values one after another in the order given, each from the "
              "previous value's final state (follows one LCO branch; list the values up and "
              "down to show hysteresis); not resumable, threads unused")
        .flag("fit_onset", &S::fit_onset, "lco_sweep: fit A ∝ (λ − λ_cr)^p near onset")
        .real("onset_range", &S::onset_range,
              "lco_sweep: fit points with 0 < (λ − λ_cr)/λ_cr ≤ this", Range::positive());
  }
  // The swept values: the explicit list, else `count` evenly spaced in [from, to].
  std::vector<double> points() const {
    if (!values.empty()) return values;
    std::vector<double> v;
    for (long i = 0; i < count; ++i) v.push_back(count == 1 ? from : from + (to - from) * i / (count - 1));
    return v;
  }
};

}  // namespace dela::modal_vk
