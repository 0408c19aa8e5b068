// `dela spectrum` against spectra known in closed form:
//   - the stability boundary of classical tables on the imaginary and negative real axes
//     (RK4: 2 sqrt 2 and 2.7852935634; three-stage order 3: sqrt 3 and 2.5127453266);
//   - the oscillator y' = (A - sigma I) y: eigenvalues -sigma +- i omega, and RK4's largest step
//     on that ray from the test's own stability function (stability_function.hpp, written
//     independently of the integrators library);
//   - heat1d with no reaction: the top eigenvalue of the discrete Laplacian,
//     -(4 kappa / h^2) sin^2(n pi / (2 (n + 1))), whose stable-step hint h^2 / (2 kappa) puts
//     |lambda_1| x hint at 2 sin^2(...);
//   - the coupled Euler panel: the largest eigenvalue is i omega_max of the undamped plate (a
//     dense eigensolve in the test), and the model's hint 1/omega_max is not shorter than that;
//   - the isentropic vortex: the fluid's CFL-1 hint bounds its spectral radius.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>

#include <Eigen/Dense>

#include "core/case_runner.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "coupled/coupled_config.hpp"
#include "integrators/butcher_tables.hpp"
#include "stability_function.hpp"
#include "test_case_file.hpp"
#include "tools.hpp"

namespace dela {
namespace {

namespace fs = std::filesystem;

const char* kOscillator = R"(
[case]
model = verification_ode
analysis = transient
[run]
t_end = 1
output_dt = 0.5
checkpoint_dt = 0.5
progress_s = 0
[integrator]
method = erk
[verification_ode]
problem = linear_oscillator
omega = 2
sigma = 0.1
)";

const char* kHeat = R"(
[case]
model = heat1d
analysis = transient
[run]
t_end = 1
progress_s = 0
[integrator]
method = erk
[heat1d]
n = 60
kappa = 1
reaction = 0
)";

fs::path write_case(const char* text) { return test::write_test_case("spectrum", text); }

tools::SpectrumSpec spec_of(const fs::path& file, std::vector<std::string> tables = {}) {
  tools::SpectrumSpec s;
  s.case_file = file;
  s.tables = std::move(tables);
  s.plots = false;
  return s;
}

TEST(Spectrum, StabilityRadiusClosedForms) {
  const auto rk4 = butcher::dela_table("CLASSICAL_RK4_4");
  const auto kw3 = butcher::load_arkode("ARKODE_KNOTH_WOLKE_3_3");
  EXPECT_NEAR(butcher::stability_radius(rk4, M_PI / 2), 2 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(butcher::stability_radius(rk4, M_PI), 2.7852935634, 1e-9);
  EXPECT_NEAR(butcher::stability_radius(kw3, M_PI / 2), std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(butcher::stability_radius(kw3, M_PI), 2.5127453266, 1e-9);
  // R(z) of RK4 is the degree-4 Taylor polynomial of e^z.
  const std::complex<double> z(-0.7, 1.3);
  EXPECT_NEAR(std::abs(butcher::stability_function(rk4, z) -
                       (1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0)),
              0.0, 1e-14);
  EXPECT_THROW(butcher::stability_radius(butcher::load_arkode("ARKODE_SDIRK_2_1_2"), M_PI),
               std::invalid_argument);
}

TEST(Spectrum, OscillatorEigenvaluesAndTheLargestStep) {
  const fs::path out = fs::temp_directory_path() / "dela_spectrum_oscillator";
  fs::remove_all(out);
  auto s = spec_of(write_case(kOscillator), {"CLASSICAL_RK4_4", "ARKODE_ARK436L2SA_DIRK_6_3_4"});
  s.output_dir = out;
  const auto r = tools::spectrum(s);
  ASSERT_EQ(r.eigen.size(), 2u);  // the whole space: an invariant subspace, exact
  for (const auto& e : r.eigen) {
    EXPECT_NEAR(e.re, -0.1, 1e-7);
    EXPECT_NEAR(std::abs(e.im), 2.0, 1e-7);
    EXPECT_LT(e.residual, 1e-12);
    EXPECT_EQ(e.block, "ode");
  }
  EXPECT_EQ(r.hint, 0.0);  // the oscillator gives no hint
  ASSERT_EQ(r.limits.size(), 2u);
  EXPECT_TRUE(std::isnan(r.limits[0].cfl));
  EXPECT_EQ(r.limits[1].erk, "ARKODE_ARK436L2SA_ERK_6_3_4");  // the pair's explicit table
  EXPECT_EQ(r.limits[1].stages, 6);
  // RK4's largest step on lambda = -0.1 + 2i: the first h with |R(h lambda)| > 1 by the
  // test's own stability function, scanned and bisected.
  const auto rk4 = butcher::dela_table("CLASSICAL_RK4_4");
  auto amp = [&](double h) { return std::abs(test::stability_function(rk4, 0, 2.0, 0.1, h)); };
  double lo = 0, hi = 0;
  for (double h = 1e-3; hi == 0; h += 1e-3) (amp(h) > 1 + 1e-12 ? hi : lo) = h;
  for (int k = 0; k < 60; ++k) {
    const double m = 0.5 * (lo + hi);
    (amp(m) > 1 + 1e-12 ? hi : lo) = m;
  }
  EXPECT_NEAR(r.limits[0].h_max, lo, 1e-7);
  EXPECT_TRUE(fs::exists(out / "spectrum.csv"));
  EXPECT_TRUE(fs::exists(out / "stability_limits.csv"));
}

TEST(Spectrum, Heat1dTopEigenvalueIsTheDiscreteLaplacians) {
  auto s = spec_of(write_case(kHeat));
  s.krylov = 30;  // fewer vectors than nodes: the restarts must converge it
  s.restarts = 12;
  s.count = 2;
  const auto r = tools::spectrum(s);
  const int n = 60;
  const double h = 1.0 / (n + 1), sn = std::sin(n * M_PI / (2.0 * (n + 1)));
  const double top = -4.0 / (h * h) * sn * sn;
  ASSERT_FALSE(r.eigen.empty());
  EXPECT_NEAR(r.eigen[0].re / top, 1.0, 1e-6);
  EXPECT_NEAR(r.eigen[0].im, 0.0, 1e-6 * std::abs(top));
  EXPECT_NEAR(std::abs(r.eigen[0].re) * r.hint, 2.0 * sn * sn, 1e-5);
}

// The Arnoldi estimate of the whole coupled system's largest eigenvalue against the plate's
// exact highest frequency (a dense eigensolve of M^-1/2 K0 M^-1/2 here, lumped M), and the
// model's hint 1/omega_max (a power iteration whose Rayleigh quotient is a lower bound of
// omega_max^2, so the hint can only be long): independent computations.
TEST(Spectrum, CoupledPanelTopFrequencyIsThePlatesHighest) {
  const std::string file = std::string(DELA_SOURCE_DIR) + "/input/coupled_panel_euler.cfg";
  auto s = spec_of(file);
  s.count = 2;
  const auto r = tools::spectrum(s);
  ASSERT_EQ(r.eigen.size(), 2u);
  ASSERT_GT(r.hint, 0);
  const auto model = coupled::make_coupled_model(load_case(RawConfig::from_file(file)));
  const auto& plate = model->structure().structure();
  const Eigen::VectorXd m = plate.lumped_mass().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd A = m.asDiagonal() * Eigen::MatrixXd(plate.linear_stiffness()) * m.asDiagonal();
  const double omega_max = std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues().maxCoeff());
  const double lambda = std::hypot(r.eigen[0].re, r.eigen[0].im);
  // the one-sided differences of a linear structure: round-off only, eps_mach / 1e-7 ~ 2e-9
  EXPECT_NEAR(lambda / omega_max, 1.0, 1e-7);
  EXPECT_LT(std::abs(r.eigen[0].re), 1e-6 * std::abs(r.eigen[0].im));
  EXPECT_LT(r.eigen[0].residual, 1e-10);
  EXPECT_EQ(r.eigen[0].block.rfind("structure.", 0), 0u) << r.eigen[0].block;
  EXPECT_GE(r.hint * omega_max, 1.0 - 1e-12);
}

TEST(Spectrum, FluidCflHintBoundsTheSpectralRadius) {
  auto s =
      spec_of(std::string(DELA_SOURCE_DIR) + "/input/euler_vortex.cfg", {"ARKODE_ZONNEVELD_5_3_4"});
  const auto r = tools::spectrum(s);
  ASSERT_FALSE(r.eigen.empty());
  ASSERT_GT(r.hint, 0);
  EXPECT_LT(r.eigen[0].residual, 1e-8);
  EXPECT_LE(std::hypot(r.eigen[0].re, r.eigen[0].im) * r.hint, 1.0);
  // the limit is a step at which the case's own table is stable on every eigenvalue found
  ASSERT_EQ(r.limits.size(), 1u);
  const auto zt = butcher::load_arkode("ARKODE_ZONNEVELD_5_3_4");
  for (const auto& e : r.eigen)
    EXPECT_LE(std::abs(butcher::stability_function(
                  zt, r.limits[0].h_max * std::complex<double>(e.re, e.im))),
              1.0 + 1e-9);
}

TEST(Spectrum, AnalysesTheCheckpointsState) {
  const fs::path file = write_case(kOscillator);
  const fs::path run = fs::temp_directory_path() / "dela_spectrum_checkpoint_run";
  fs::remove_all(run);
  RunOptions o;
  o.output_dir = run;
  o.progress = false;
  ASSERT_FALSE(run_case(file, {}, o).failed);
  ASSERT_TRUE(fs::exists(run / "checkpoint.bin"));
  auto s = spec_of(file);
  s.restart = run / "checkpoint.bin";
  const auto r = tools::spectrum(s);
  EXPECT_NEAR(r.t, 0.5, 1e-12);  // the last checkpoint before t_end
  ASSERT_EQ(r.eigen.size(), 2u);
  EXPECT_NEAR(r.eigen[0].re, -0.1, 1e-7);
  // another case's checkpoint is refused
  s.overrides = {"verification_ode.omega=3"};
  EXPECT_THROW(tools::spectrum(s), InputError);
}

TEST(Spectrum, BadInputIsRefusedBeforeAnythingIsWritten) {
  const fs::path out = fs::temp_directory_path() / "dela_spectrum_bad";
  fs::remove_all(out);
  auto s = spec_of(write_case(kOscillator));
  s.output_dir = out;
  s.part = "implicit";
  EXPECT_THROW(tools::spectrum(s), InputError);
  s.part = "explicit";  // the oscillator has no IMEX split
  EXPECT_THROW(tools::spectrum(s), InputError);
  s.part = "whole";
  s.krylov = 1;
  EXPECT_THROW(tools::spectrum(s), InputError);
  s.krylov = 10;
  s.count = 11;
  EXPECT_THROW(tools::spectrum(s), InputError);
  s.count = 2;
  s.tables = {"ARKODE_SDIRK_2_1_2"};  // implicit, no explicit partner
  EXPECT_THROW(tools::spectrum(s), InputError);
  s.tables = {};
  s.restart = out / "missing.bin";
  EXPECT_THROW(tools::spectrum(s), InputError);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace dela
