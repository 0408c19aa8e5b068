// dela neutral-point (src/app/tool_neutral_point.cpp): the growth-rate fit on a known signal and
// the search on a case whose flutter onset has a closed form.
//
// The case (tests/app/neutral_strip.cfg): the linear two-mode simply supported strip,
// W = q1 sin(pi xi) + q2 sin(2 pi xi), piston theory with aerodynamic damping g = (lambda mu/M)^1/2
// (models/modal_vk/plate_model.hpp, eq. (1) with no stretching). Galerkin with the mass
// A = diag(1/2, 1/2), K = diag(pi^4, 16 pi^4)/2 and the aerodynamic coupling
// int psi_1 psi_2' = -4/3, int psi_2 psi_1' = +4/3 gives q'' + g q' + J q = 0 with
//   J = [[pi^4, -8 lambda/3], [8 lambda/3, 16 pi^4]],
//   Omega = 17 pi^4/2 +- (225 pi^8/4 - 64 lambda^2/9)^1/2   (coalescence at 45 pi^4/16 = 273.96,
//   the validated mu/M = 0 value of validation/modal_vk_linear_limits).
// A mode s^2 + g s + Omega = 0 is neutral (s = i omega) when Im(Omega)^2 = g^2 Re(Omega):
//   64 lambda^2/9 - 225 pi^8/4 = lambda (mu/M) 17 pi^4/2,
// whose positive root at mu/M = 0.1 is lambda_F = 279.8466 (the transient's growth rate is
// sigma = -g/2 + Re (g^2/4 - Omega)^1/2 of the least stable root).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>

#include "core/errors.hpp"
#include "tools.hpp"

namespace {

using namespace dela::tools;

const std::filesystem::path kCase = std::filesystem::path(DELA_SOURCE_DIR) / "tests/app/neutral_strip.cfg";

double lambda_flutter(double mu_over_m) {
  const double pi4 = std::pow(M_PI, 4);
  const double a = 64.0 / 9.0, b = 17.0 * pi4 * mu_over_m / 2.0, c = 225.0 * pi4 * pi4 / 4.0;
  return (b + std::sqrt(b * b + 4 * a * c)) / (2 * a);
}

double sigma_exact(double lambda, double mu_over_m) {
  const double pi4 = std::pow(M_PI, 4), g = std::sqrt(lambda * mu_over_m);
  const std::complex<double> d = std::sqrt(std::complex<double>(225.0 * pi4 * pi4 / 4.0 - 64.0 * lambda * lambda / 9.0));
  double s = -INFINITY;
  for (const auto om : {17.0 * pi4 / 2.0 + d, 17.0 * pi4 / 2.0 - d})
    s = std::max(s, (-g / 2 + std::sqrt(g * g / 4 - om)).real());
  return s;
}

TEST(NeutralPoint, FitRecoversTheGrowthOfAnOffsetDampedSine) {
  // x = c + e^{sigma t} cos(omega t + phi): amplitudes exact up to the parabola's O((omega dt)^3).
  for (const double sigma : {-0.7, 0.0, 0.4}) {
    std::vector<double> t, x;
    for (int i = 0; i <= 4000; ++i) {
      t.push_back(i * 2.5e-3);
      x.push_back(0.3 + std::exp(sigma * t.back()) * std::cos(7.0 * t.back() + 0.4));
    }
    const GrowthFit f = fit_growth(t, x, 3, 1.0);
    EXPECT_EQ(f.amplitudes, 6);
    EXPECT_NEAR(f.sigma, sigma, 2e-5) << sigma;
    EXPECT_NEAR(f.omega, 7.0, 1e-4);
  }
  // A monotone signal has no extrema: no rate (NaN), not a number made up.
  const GrowthFit none = fit_growth({0, 1, 2, 3}, {0, 1, 2, 3}, 3, 0);
  EXPECT_EQ(none.amplitudes, 0);
  EXPECT_TRUE(std::isnan(none.sigma));
}

TEST(NeutralPoint, FitPassesOverTheWigglesOfAHigherMode) {
  // The M6 tip history's shape: a decaying dominant mode with a 2 % mode at 7.3x its
  // frequency, which puts clusters of sampled extrema at every peak. Each small reversal taken
  // for a half-cycle gave sigma = -327 1/s for a decay of about -10 1/s (session 9).
  const double sigma = -10.0, w = 2 * M_PI * 16.0;
  std::vector<double> t, x;
  for (int i = 0; i <= 400; ++i) {
    t.push_back(i * 5e-4);
    x.push_back(std::exp(sigma * t.back()) * std::cos(w * t.back()) + 0.02 * std::sin(7.3 * w * t.back()));
  }
  const GrowthFit f = fit_growth(t, x, 2, 0.03);
  EXPECT_EQ(f.amplitudes, 4);
  // The wiggle shifts each extremum by up to 2 % of the first amplitude: a bias of at most
  // ln(1.04) / (2 half-periods) ~ 1.3 1/s on this 0.06 s window.
  EXPECT_NEAR(f.sigma, sigma, 1.5);
  EXPECT_NEAR(f.omega, w, 0.05 * w);
}

TEST(NeutralPoint, PencilSeparatesTwoBeatingModes) {
  // The M6 tip history near the density fit's root (session 9): two modes of near frequencies
  // beat, so the extrema fit's slope depends on its window. An offset, a dominant mode and a 70 %
  // mode at 1.2x its frequency decaying twice as fast, sampled at 5e-4 s as the M6 history.
  const double sigma = -1.3, w = 170.0;
  std::vector<double> t, x;
  for (int i = 0; i <= 400; ++i) {
    t.push_back(i * 5e-4);
    const double ti = t.back();
    x.push_back(0.3 + std::exp(sigma * ti) * std::cos(w * ti + 0.4) + 0.7 * std::exp(2 * sigma * ti) * std::cos(1.2 * w * ti));
  }
  const GrowthFit p = fit_growth_pencil(t, x, 0.03, 8);
  EXPECT_NEAR(p.sigma, sigma, 1e-6);
  EXPECT_NEAR(p.omega, w, 1e-6);
  EXPECT_NEAR(p.amplitude, 2 * 0.5 * std::exp(sigma * 0.03), 1e-6);  // 2|c| of the cos's e^{+i w t} half
  EXPECT_DOUBLE_EQ(p.t_first, 0.03);
  // The extrema fit over the last two cycles is off by more than the rate itself here: the
  // reason for the pencil.
  const GrowthFit e = fit_growth(t, x, 2, 0.03);
  EXPECT_GT(std::abs(e.sigma - sigma), 1.0) << e.sigma;
  // A sampling that is not uniform is refused, not fitted.
  t[200] += 1e-4;
  EXPECT_THROW((void)fit_growth_pencil(t, x, 0.03, 8), dela::InputError);
}

// The search of lambda on the strip case, from [lo, hi], on the history W after the faster-decaying
// root of the pair (~e^{-g t}, g = 5.3) is gone.
NeutralPointSpec strip_search(double lo, double hi) {
  NeutralPointSpec s;
  s.case_file = kCase;
  s.parameter = "modal_vk.lambda";
  s.lo = lo, s.hi = hi;
  s.history = "W";
  s.settle = 1.5;
  s.rel_tol = 1e-6;
  return s;
}

TEST(NeutralPoint, PencilFindsTheOnsetFromBelowTheCoalescence) {
  // From [270, 290]: at 270 both roots of the strip decay at -g/2 and beat, which the extrema
  // fit gets wrong (-1.56 against -2.60, README.md); the pencil gets the rate of the least
  // stable root at every run and the same root.
  NeutralPointSpec s = strip_search(270, 290);
  s.fit = "pencil";
  s.overrides = {"run.output_dt=0.01"};  // 22 samples a period: the pencil's SVD costs samples cubed
  const NeutralPointResult r = neutral_point(s);
  ASSERT_TRUE(std::isfinite(r.root)) << r.status;
  for (const auto& row : r.rows) EXPECT_NEAR(row.sigma, sigma_exact(row.value, 0.1), 1e-3) << row.value;
  EXPECT_NEAR(r.root, lambda_flutter(0.1), 1e-3);
}

TEST(NeutralPoint, FindsTheClosedFormFlutterOnsetOfTheDampedTwoModeStrip) {
  const double exact = lambda_flutter(0.1);
  ASSERT_NEAR(exact, 279.8466, 1e-4);
  // Both unstable: the bracket must be widened downwards once (to 278). Below the coalescence
  // (273.96) both roots decay at -g/2 and the beating pair defeats a one-rate fit: not used.
  NeutralPointSpec s = strip_search(280.5, 283);
  s.cycles = 4;
  const NeutralPointResult r = neutral_point(s);
  ASSERT_TRUE(std::isfinite(r.root)) << r.status;
  EXPECT_EQ(r.status, "converged");
  // The fitted sigma against the closed form at every run; the root to the fit's error over
  // d sigma / d lambda (~0.17 per unit lambda near the root).
  for (const auto& row : r.rows) EXPECT_NEAR(row.sigma, sigma_exact(row.value, 0.1), 1e-3) << row.value;
  EXPECT_NEAR(r.root, exact, 1e-3);
  EXPECT_LE(r.rows.size(), 10u);
}

}  // namespace
