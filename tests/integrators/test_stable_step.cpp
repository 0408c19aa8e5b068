// `dela stable-step` against the theory of linear stability: on the oscillator
// y' = (A - sigma I) y (eigenvalues -sigma +- i omega, models/verification) a Runge-Kutta
// step multiplies each eigencomponent by R(h lambda), the scheme's stability function, here
// computed from the Butcher table itself (independently of the integrators), with the
// freezable part -sigma y treated as the native scheme does: evaluated in stages < F and
// reused from stage F-1 afterwards. The tool's step must lie between the exact limit
// (|R| = 1) and the step at which |R|^N reaches the growth bound, to its bisection tolerance.
// Closed forms: classical RK4 and the seed paper's 4-stage scheme 2 sqrt(2), 3-stage order 3
// sqrt(3), on the imaginary axis.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>

#include "core/state_layout.hpp"
#include "integrators/butcher_tables.hpp"
#include "stability_function.hpp"
#include "test_case_file.hpp"
#include "tools.hpp"

namespace dela {
namespace {

namespace fs = std::filesystem;

// |R| for the eigenvalue i omega - sigma at step h, the -sigma part frozen after stage F.
double amplification(const butcher::Table& t, int F, double omega, double sigma, double h) {
  return std::abs(test::stability_function(t, F, omega, sigma, h));
}

// The first h > 0 where f(h) > bound, by a scan and bisection (f continuous, f <= bound near 0).
template <class F>
double first_crossing(F f, double bound, double h_max) {
  double lo = 0, hi = 0;
  for (double h = 1e-3; h <= h_max; h += 1e-3)
    if (f(h) > bound) {
      hi = h;
      break;
    } else {
      lo = h;
    }
  EXPECT_GT(hi, 0) << "no crossing below " << h_max;
  for (int k = 0; k < 60; ++k) {
    const double m = 0.5 * (lo + hi);
    (f(m) > bound ? hi : lo) = m;
  }
  return lo;
}

struct Limits {
  double exact, growth;  // |R| = 1 and |R|^N = G
};
Limits theory(const butcher::Table& t, int F, double sigma, long N, double G) {
  auto R = [&](double h) { return amplification(t, F, 1.0, sigma, h); };
  return {first_crossing(R, 1.0 + 1e-13, 10.0), first_crossing(R, std::pow(G, 1.0 / N), 10.0)};
}

const char* kCase = R"(
[case]
model = verification_ode
analysis = transient
[run]
t_end = 1
progress_s = 0
[integrator]
method = erk
[verification_ode]
problem = linear_oscillator
omega = 1
)";

fs::path write_case() { return test::write_test_case("stable_step", kCase); }

tools::StableStepResult run_tool(const std::vector<std::string>& tables, double sigma, long N,
                                 const fs::path& out = {}) {
  tools::StableStepSpec s;
  s.case_file = write_case();
  s.tables = tables;
  s.steps = N;
  s.growth = 2.0;
  s.rel_tol = 1e-5;
  s.dt_start = 0.5;
  s.overrides = {"verification_ode.sigma=" + std::to_string(sigma)};
  s.output_dir = out;
  s.plots = false;
  return tools::stable_step(s);
}

void expect_within(const tools::StableStepRow& r, const Limits& L) {
  EXPECT_EQ(r.status, "ok") << r.table;
  EXPECT_GE(r.dt, L.exact * (1 - 2e-5)) << r.table;
  EXPECT_LE(r.dt, L.growth * (1 + 2e-5)) << r.table;
}

TEST(StableStep, ImaginaryAxisLimitsOfClassicalSchemes) {
  const long N = 2000;
  const auto res = run_tool({"CLASSICAL_RK4_4", "multistage:SEBER_BENDIKSEN_4STAGE",
                             "ARKODE_KNOTH_WOLKE_3_3", "ARKODE_DORMAND_PRINCE_7_4_5"},
                            0.0, N);
  ASSERT_EQ(res.rows.size(), 4u);
  const double closed[3] = {2 * std::sqrt(2.0), 2 * std::sqrt(2.0), std::sqrt(3.0)};
  const butcher::Table tabs[4] = {butcher::dela_table("CLASSICAL_RK4_4"),
                                  butcher::dela_table("SEBER_BENDIKSEN_4STAGE"),
                                  butcher::load_arkode("ARKODE_KNOTH_WOLKE_3_3"),
                                  butcher::load_arkode("ARKODE_DORMAND_PRINCE_7_4_5")};
  for (int k = 0; k < 4; ++k) {
    const Limits L = theory(tabs[k], 0, 0.0, N, 2.0);
    if (k < 3) {
      EXPECT_NEAR(L.exact, closed[k], 1e-9) << tabs[k].name;
    }
    expect_within(res.rows[static_cast<std::size_t>(k)], L);
    EXPECT_NEAR(res.rows[static_cast<std::size_t>(k)].evals_per_time,
                res.rows[static_cast<std::size_t>(k)].evals_per_step / res.rows[static_cast<std::size_t>(k)].dt, 1e-12);
  }
  // Dormand-Prince 5(4) is only marginally stable on the imaginary axis (|R(iy)| - 1 stays
  // below 3e-5 up to y ~ 1): its "stable step" depends on the run length, as the criterion
  // predicts, and lies well above the exact limit here.
  const Limits dp = theory(tabs[3], 0, 0.0, N, 2.0);
  EXPECT_NEAR(dp.exact, 0.99, 0.01);
  EXPECT_GT(dp.growth, 1.15 * dp.exact);
}

// With damping, freezing the dissipation after stage 2 changes the stability function and the
// limit; the tool must follow the theory of each variant.
TEST(StableStep, FrozenDissipationFollowsItsStabilityFunction) {
  const long N = 2000;
  const double sigma = 0.8;
  const auto res = run_tool({"multistage:SEBER_BENDIKSEN_4STAGE",
                             "multistage:SEBER_BENDIKSEN_4STAGE@freeze_after_stage=0"},
                            sigma, N);
  ASSERT_EQ(res.rows.size(), 2u);
  const auto sb = butcher::dela_table("SEBER_BENDIKSEN_4STAGE");
  const Limits frozen = theory(sb, 2, sigma, N, 2.0), full = theory(sb, 0, sigma, N, 2.0);
  expect_within(res.rows[0], frozen);
  expect_within(res.rows[1], full);
  EXPECT_GT(std::abs(frozen.exact - full.exact), 1e-2 * full.exact)
      << "the two variants should have distinguishable limits at sigma = " << sigma;
}

TEST(StableStep, WritesItsTable) {
  const fs::path out = fs::temp_directory_path() / "dela_stable_step_out";
  fs::remove_all(out);
  const auto res = run_tool({"CLASSICAL_RK4_4"}, 0.0, 200, out);
  std::ifstream is(out / "stable_step.csv");
  ASSERT_TRUE(is.good());
  std::string text((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("table,dt,dt_unstable,cfl,evals_per_step,evals_per_time,runs,status"), std::string::npos);
  EXPECT_NE(text.find("CLASSICAL_RK4_4,"), std::string::npos);
  // Four stages per step (+ one initial evaluation of ARKODE over the 200 steps).
  EXPECT_NEAR(res.rows.at(0).evals_per_step, 4.0, 0.01);
}


// Issue 16: the growth test per top-level block. A two-block linear system stepped N times by
// RK4 (each block an oscillator y' = [[0, w], [-w, 0]] y, advanced exactly by R(i h w)^N):
// a dominant "fluid" block well inside the stability region, and a "structure" block 1e-3 of
// its size (a nested layout: q and v are two blocks of one top-level block) whose frequency
// puts h w just past RK4's imaginary-axis limit 2 sqrt(2), so that it grows by 4 over the
// window. The whole-state norm grows by less than 1 % (the old criterion called the step
// stable); the block test must name the structure, and must not name a block whose growth
// the same span at h/2 shows too (the physics').
TEST(StableStep, ASlowlyGrowingSmallBlockIsUnstable) {
  const long N = 300;
  const auto rk4 = butcher::dela_table("CLASSICAL_RK4_4");
  auto R = [&](double y) { return test::stability_function(rk4, 0, y, 0.0, 1.0); };
  // h w of the structure: |R(i h w)|^N = 4 (h = 1).
  const double w_s = first_crossing([&](double y) { return std::abs(R(y)); }, std::pow(4.0, 1.0 / N), 10.0);
  ASSERT_GT(w_s, 2 * std::sqrt(2.0));
  const double w_f = 0.5;  // |R|^N = 0.968

  StateLayout structure;
  structure.add("q", 1);
  structure.add("v", 1);
  StateLayout layout;
  layout.add("fluid", 1, {"a", "b"});
  layout.add_layout("structure", structure);
  layout.add("mesh", 2);  // at rest at t0, moves: tested in the total only

  // u = y1 + i y2 of each oscillator obeys u' = -i w u: u_N = conj(R(i h w))^N u_0.
  const std::complex<double> uf0(1.0, 0.0), us0(0.0, 1e-3);
  const std::complex<double> ufN = std::pow(std::conj(R(w_f)), double(N)) * uf0;
  const std::complex<double> usN = std::pow(std::conj(R(w_s)), double(N)) * us0;
  const std::vector<double> y0 = {uf0.real(), uf0.imag(), us0.real(), us0.imag(), 0.0, 0.0};
  const std::vector<double> yN = {ufN.real(), ufN.imag(), usN.real(), usN.imag(), 1e-3, 1e-3};

  auto norm = [](const std::vector<double>& y) {
    double s = 0;
    for (double v : y) s += v * v;
    return std::sqrt(s);
  };
  EXPECT_NEAR(std::abs(usN) / std::abs(us0), 4.0, 1e-6);
  EXPECT_LT(norm(yN), 1.01 * norm(y0)) << "the old, whole-state criterion sees no growth";
  EXPECT_EQ(tools::growth_violation(layout, y0, yN, 2.0), "block structure (x4)");
  // The same window with the structure inside its limit (h w = 2.8) is bounded, although the
  // mesh block grew from zero.
  const std::complex<double> usN2 = std::pow(std::conj(R(2.8)), double(N)) * us0;
  const std::vector<double> yN2 = {ufN.real(), ufN.imag(), usN2.real(), usN2.imag(), 1e-3, 1e-3};
  EXPECT_EQ(tools::growth_violation(layout, y0, yN2, 2.0), "");
  // The whole-state test still applies.
  std::vector<double> yN3 = yN2;
  yN3[0] *= 3.0;
  yN3[1] *= 3.0;
  EXPECT_EQ(tools::growth_violation(layout, y0, yN3, 2.0), "the state");

  // A structure that grows physically (eigenvalue i w + a, e^{a N h} = 3: a fluttering plate
  // over a long window) at a resolved step (h w = 0.3) grows x3 at h and at h/2 (2N steps):
  // not unstable. Past the limit (h w = w_s) it grows far more at h than at h/2, where RK4
  // damps that frequency (|R(i w_s / 2)| = 0.96).
  const double a = std::log(3.0) / double(N);
  auto grown = [&](double w, double h, long n) {  // the structure block after n steps of h
    const auto z = std::pow(std::conj(test::stability_function(rk4, 0, w, -a, h)), double(n)) * us0;
    return std::vector<double>{ufN.real(), ufN.imag(), z.real(), z.imag(), 1e-3, 1e-3};
  };
  const auto slow = grown(0.3, 1.0, N), slow_half = grown(0.3, 0.5, 2 * N);
  EXPECT_NEAR(std::hypot(slow[2], slow[3]) / 1e-3, 3.0, 0.01);
  EXPECT_EQ(tools::growth_violation(layout, y0, slow, 2.0), "block structure (x2.99)")
      << "without the h/2 run the physical growth reads as instability";
  EXPECT_EQ(tools::growth_violation(layout, y0, slow, 2.0, &slow_half), "");
  const auto fast = grown(w_s, 1.0, N), fast_half = grown(w_s, 0.5, 2 * N);
  const std::string why = tools::growth_violation(layout, y0, fast, 2.0, &fast_half);
  EXPECT_EQ(why.rfind("block structure (x", 0), 0u) << why;
  EXPECT_NE(why.find("over h/2"), std::string::npos) << why;
}

}  // namespace
}  // namespace dela
