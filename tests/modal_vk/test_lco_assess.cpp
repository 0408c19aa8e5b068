// Detection of the end of the transient and classification, on synthetic histories with known
// answers, and on short runs of the default case.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/case_runner.hpp"
#include "modal_vk/lco.hpp"

using namespace dela;
using namespace dela::modal_vk;
constexpr double pi = std::numbers::pi;

namespace {
Samples make(double t_end, double dt, double (*f)(double)) {
  Samples s;
  for (double t = 0; t <= t_end + 1e-12; t += dt) s.add(t, f(t), std::abs(f(t)) * 1.1);
  return s;
}
}  // namespace

TEST(ModalVkLco, SettlesOnGrowingThenSaturatingSine) {
  // A(t) → 1.3 with a decaying transient; ω = 30.
  auto f = +[](double t) { return 1.3 * (1 - 0.8 * std::exp(-2 * t)) * std::sin(30 * t); };
  const Samples s = make(12, 0.002, f);
  const LcoResult r = assess_lco(s, {}, true);
  ASSERT_TRUE(r.settled) << r.message;
  EXPECT_EQ(r.regime, Regime::lco);
  EXPECT_NEAR(r.amplitude_probe, 1.3, 2e-3);
  EXPECT_NEAR(r.frequency, 30.0, 0.05);
  // The transient has died out to rel_tol where 1.04 e^{-2t} < 1e-3: t > 3.5.
  EXPECT_GT(r.t_settled, 3.0);
  // Before it has died out the same signal is reported as not settled.
  const Samples early = make(2.0, 0.002, f);
  EXPECT_FALSE(assess_lco(early, {}, false).settled);
}

TEST(ModalVkLco, FrequencyOfAProbeWithSeveralMaximaPerCycle) {
  // A probe near a node line of one mode of the cycle: the second and third harmonics give
  // the signal three maxima per period 2 pi/30 (as the panel centre above lambda ~ 1100).
  // The intervals between successive maxima are fractions of the period; the cycle is the
  // lag after which the maxima repeat.
  auto f = +[](double t) {
    const double env = 1 - 0.8 * std::exp(-2 * t);
    return env * (0.3 * std::sin(30 * t) + 0.25 * std::sin(60 * t + 1.0) +
                  0.3 * std::sin(90 * t + 0.3));
  };
  const Samples s = make(12, 0.001, f);
  int maxima = 0;  // in one period of the settled signal
  for (double t = 10; t < 10 + 2 * pi / 30; t += 1e-5)
    maxima += f(t) > f(t - 1e-5) && f(t) >= f(t + 1e-5);
  ASSERT_GE(maxima, 2);
  const LcoResult r = assess_lco(s, {}, true);
  ASSERT_TRUE(r.settled) << r.message;
  EXPECT_EQ(r.regime, Regime::lco);
  EXPECT_NEAR(r.frequency, 30.0, 0.05);
  EXPECT_NEAR(r.period, 2 * pi / 30, 1e-4);
}

TEST(ModalVkLco, FrequencyOfAFlatTopWhoseShallowDipIsSometimesMissed) {
  // sin + 0.12 sin(3 theta): a dip 0.2 % of the amplitude deep at the top and a bump at the
  // bottom (3 maxima per period); sampled at 105 points per period the dip falls between
  // samples in some cycles (2 maxima), so the maxima repeat with no fixed lag, as the panel
  // centre at lambda = 1200 (successive maxima: "frequency" 65 here, 170 there).
  auto f = +[](double t) {
    return (1 - 0.8 * std::exp(-2 * t)) * (std::sin(30 * t) + 0.12 * std::sin(90 * t));
  };
  const LcoResult r = assess_lco(make(12, 0.002, f), {}, true);
  ASSERT_TRUE(r.settled) << r.message;
  EXPECT_NEAR(r.frequency, 30.0, 0.05);
}

TEST(ModalVkLco, SlowApproachIsNotSettledEarly) {
  // Near onset the cycle is approached slowly: A = 0.5 (1 + 0.2 e^{−0.05t}). Two windows that
  // differ by < 1e-3 occur already at t ≈ 50 with a 1.6 % error; the geometric remainder test
  // waits until the amplitude itself is within the tolerance.
  auto f = +[](double t) { return 0.5 * (1 + 0.2 * std::exp(-0.05 * t)) * std::sin(30 * t); };
  const LcoResult r = assess_lco(make(200, 0.002, f), {}, true);
  ASSERT_TRUE(r.settled) << r.message;
  EXPECT_NEAR(r.amplitude_probe, 0.5, 2e-3 * 0.5);  // within the stationarity tolerance
  const LcoResult early = assess_lco(make(60, 0.002, f), {}, false);
  EXPECT_FALSE(early.settled) << "amplitude error " << early.amplitude_probe / 0.5 - 1;
}

TEST(ModalVkLco, DampedOneSidedAndDrifting) {
  auto damped = +[](double t) { return 0.5 + 0.2 * std::exp(-3 * t) * std::sin(20 * t); };
  const LcoResult d = assess_lco(make(12, 0.002, damped), {}, true);
  ASSERT_TRUE(d.settled);
  EXPECT_EQ(d.regime, Regime::damped);
  EXPECT_NEAR(d.mean_probe, 0.5, 1e-5);

  auto buckled = +[](double t) { return 0.8 + 0.3 * std::sin(25 * t); };
  const LcoResult b = assess_lco(make(6, 0.002, buckled), {}, true);
  ASSERT_TRUE(b.settled);
  EXPECT_EQ(b.regime, Regime::periodic_buckled);
  EXPECT_NEAR(b.half_range_probe, 0.3, 1e-3);

  auto growing = +[](double t) { return 0.01 * std::exp(0.2 * t) * std::sin(25 * t); };
  const LcoResult g = assess_lco(make(10, 0.002, growing), {}, true);
  EXPECT_FALSE(g.settled);
  EXPECT_EQ(g.regime, Regime::not_settled);
}

TEST(ModalVkLco, AperiodicIsChaotic) {
  // Quasi-periodic with an incommensurate slow modulation: bounded, never stationary.
  auto q = +[](double t) {
    return std::sin(20 * t) * (1 + 0.3 * std::sin(std::sqrt(2.0) * 1.7 * t)) +
           0.4 * std::sin(pi * 9.1 * t);
  };
  const LcoResult r = assess_lco(make(40, 0.002, q), {}, true);
  EXPECT_FALSE(r.settled);
  EXPECT_EQ(r.regime, Regime::chaotic);
}

namespace {
const std::string kSquare = std::string(DELA_SOURCE_DIR) + "/input/modal_vk_lco_square.cfg";
}

TEST(ModalVkLco, DefaultCaseReachesLco) {
  const CaseResult r = run_case(kSquare);
  ASSERT_FALSE(r.failed) << r.failure;
  EXPECT_EQ(r.summary.at("settled"), 1.0);
  EXPECT_EQ(r.summary.at("regime"), 1.0);
  EXPECT_LT(r.summary.at("t_reached"), 60.0);  // stopped early: detected, not fixed time
  EXPECT_GT(r.summary.at("amplitude_probe"), 0.5);
  EXPECT_GE(r.summary.at("amplitude_max"), r.summary.at("amplitude_probe") - 1e-12);
}

TEST(ModalVkLco, BelowFlutterIsDamped) {
  // The decay must be resolved below damped_tol (1e-6): at the case's atol 1e-6 the state
  // sinks into the integrator's noise floor there, and "not growing" becomes a coin flip of
  // round-off (a rounding change in the RHS turned it into "chaotic"). atol 1e-9 resolves it.
  const CaseResult r =
      run_case(kSquare, {"modal_vk.lambda=300", "run.t_end=40", "integrator.atol=1e-9"});
  ASSERT_FALSE(r.failed);
  EXPECT_EQ(r.summary.at("regime"), 0.0);
  EXPECT_EQ(r.summary.at("amplitude_probe"), 0.0);
}

TEST(ModalVkLco, UnsettledRunReportsNoAmplitude) {
  const CaseResult r = run_case(kSquare, {"modal_vk.lambda=530", "run.t_end=1"});
  ASSERT_FALSE(r.failed);
  EXPECT_EQ(r.summary.at("settled"), 0.0);
  EXPECT_EQ(r.summary.count("amplitude_probe"), 0u);
}

TEST(ModalVkLco, RestartEqualsUninterruptedRun) {
  // The run is chunked at modal_vk_lco.check_dt; a checkpoint written at a chunk end and resumed gives
  // the same history and the same detected amplitude as the uninterrupted run.
  const std::string strip = std::string(DELA_SOURCE_DIR) + "/input/modal_vk_lco_strip.cfg";
  const auto dir = std::filesystem::temp_directory_path() / "dela_modal_vk_restart";
  std::filesystem::remove_all(dir);
  const std::vector<std::string> ov = {"run.checkpoint_dt=5", "modal_vk_lco.check_dt=2"};
  RunOptions first;
  first.progress = false;
  first.output_dir = dir / "a";
  auto short_ov = ov;
  short_ov.push_back("run.t_end=4");
  const CaseResult a = run_case(strip, short_ov, first);
  EXPECT_EQ(a.summary.at("settled"), 0.0);
  RunOptions resume;
  resume.progress = false;
  resume.restart_file = dir / "a" / "checkpoint.bin";
  const CaseResult b = run_case(strip, ov, resume);
  const CaseResult c = run_case(strip, ov);
  ASSERT_EQ(b.summary.at("settled"), 1.0);
  EXPECT_DOUBLE_EQ(b.summary.at("amplitude_probe"), c.summary.at("amplitude_probe"));
  EXPECT_DOUBLE_EQ(b.summary.at("t_settled"), c.summary.at("t_settled"));
  std::filesystem::remove_all(dir);
}

TEST(ModalVkLco, EarlyStopBoundsTheDistanceToTheSettledAmplitude) {
  // Issue 11: a decaying overshoot A(t) = A∞(1 + C e^{−αt}) checked every 5 time units as
  // modal_vk.lco does. Whenever the run is stopped as settled, the reported amplitude must lie
  // within rel_tol of A∞ — not only the change between windows.
  const double A = 1.0309, w = 36.0;
  for (double alpha : {0.6, 0.8, 1.0, 1.3, 1.6, 2.0, 2.5})
    for (double C : {0.02, 0.05, 0.1}) {
      Samples s;
      LcoResult r;
      for (double t1 = 5.0; t1 <= 60.0 && !r.settled; t1 += 5.0) {
        for (double t = s.t.empty() ? 0.0 : s.t.back() + 0.002; t <= t1 + 1e-12; t += 0.002) {
          const double v = A * (1 + C * std::exp(-alpha * t)) * std::sin(w * t);
          s.add(t, v, 1.1 * std::abs(v));
        }
        r = assess_lco(s, {}, false);
      }
      ASSERT_TRUE(r.settled) << "alpha " << alpha << " C " << C;
      EXPECT_LE(std::abs(r.amplitude_probe / A - 1.0), 1e-3)
          << "alpha " << alpha << " C " << C << " stopped at t = " << s.t.back();
      EXPECT_LE(std::abs(r.amplitude_max / (1.1 * A) - 1.0), 1e-3) << "alpha " << alpha;
    }
}
