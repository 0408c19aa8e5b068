// Time marching and initial conditions of the coupled system (coupled_split.cpp,
// steady_state.cpp) on a small case: a 1 m x 1 m simply supported aluminium plate (lumped
// mass) as the floor (zmin) of a fluid box [0,1]^2 x [0,0.5] with far-field conditions
// elsewhere, a gas at M = 0.5, rho = 1.2 kg/m^3, cavity at p_inf. The plate is thick
// (h = 0.1 m: omega_max / omega_1 ~ 0.34 (a/h)^2 ~ 34 with rotary inertia) and the sound
// speed high (3400 m/s), so that the fluid's and the structure's explicit steps are of the
// same order and every part of the system carries time-step error at the steps tested.
//  - every scheme on the WHOLE coupled system (IMEX with the structure implicit, the native
//    4-stage scheme with dissipation frozen after stage 2, an explicit ARKODE table) converges
//    to the same answer as a tight explicit reference at its order;
//  - the stable-step hint is min(fluid, 1/omega_max) and omega_max is the top eigenvalue;
//  - initial = mode_velocity puts a natural mode of the linear plate in the structure's v block;
//  - start = steady reaches the fluid-steady / structure-static state (residuals below the
//    tolerance) for a cavity overpressure, and its deflection is the static one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/case_runner.hpp"
#include "core/config.hpp"
#include "coupled/coupled_config.hpp"

namespace dela {
namespace {

std::string box_case(const std::string& integrator, const std::string& extra = "") {
  return "[case]\nmodel = coupled\nanalysis = transient\n[run]\nt_end = 1e-3\noutput_dt = 1e-3\n"
         "[integrator]\n" + integrator + "\n"
         "[coupled]\nrho_inf = 1.2\na_inf = 3400\nupper_groups = zmin\n"
         "[euler]\nmach = 0.5\nthreads = 1\n"
         "[euler_mesh]\nbox_n = 4, 4, 2\nbox_lo = 0, 0, 0\nbox_hi = 1, 1, 0.5\n"
         "[euler_boundary]\nzmin = wall\nxmin = farfield\nxmax = farfield\nymin = farfield\nymax = farfield\n"
         "zmax = farfield\n"
         "[plate_fe]\nstructure = linear\nn_chord = 3\nn_span = 3\nE = 7e10\nnu = 0.3\nrho = 2700\n"
         "thickness = 0.1\nmass = lumped\nsupports = root, tip: uz, ry, uy; leading, trailing: uz, rx, ux\n"
         "probe = centre\ninitial = mode_velocity\ninitial_mode = 1\ninitial_velocity = 1.0\n" + extra;
}

CaseResult run(const std::string& text, const std::vector<std::string>& overrides = {}) {
  CaseResult r = run_case_text(text, "coupled_time", overrides, RunOptions{{}, {}, false});
  EXPECT_FALSE(r.failed) << r.failure;
  return r;
}

// |y - y_ref| / |y_ref| over the whole final state, and the probe deflection error [m].
struct Err {
  double state, probe;
};
Err error(const CaseResult& r, const CaseResult& ref) {
  double d = 0, n = 0;
  for (std::size_t i = 0; i < ref.final_state.size(); ++i) {
    d += std::pow(r.final_state[i] - ref.final_state[i], 2);
    n += std::pow(ref.final_state[i], 2);
  }
  return {std::sqrt(d / n), std::abs(r.summary.at("probe_uz") - ref.summary.at("probe_uz"))};
}

const CaseResult& reference() {
  static const CaseResult r =
      run(box_case("method = erk\ntable = ARKODE_VERNER_8_5_6\ndt = 0\nrtol = 1e-12\natol = 1e-14"));
  return r;
}

// Observed order of `integrator` (with dt = %g) between dt and dt/2.
double observed_order(const std::string& integrator, double dt, const char* name) {
  const auto& ref = reference();
  char buf[64];
  std::snprintf(buf, sizeof buf, "\ndt = %.17g", dt);
  const Err e1 = error(run(box_case(integrator + buf)), ref);
  std::snprintf(buf, sizeof buf, "\ndt = %.17g", dt / 2);
  const Err e2 = error(run(box_case(integrator + buf)), ref);
  const double p = std::log2(e1.probe / e2.probe);
  std::printf("%-28s dt %.2e: probe error %.3e -> %.3e (order %.2f), state error %.3e -> %.3e (order %.2f)\n",
              name, dt, e1.probe, e2.probe, p, e1.state, e2.state, std::log2(e1.state / e2.state));
  EXPECT_LT(e2.probe, 1e-3 * std::abs(ref.summary.at("probe_uz"))) << name;  // same answer
  return p;
}

TEST(CoupledTime, ImexWithTheStructureImplicitConvergesAtItsOrder) {
  // ARK4(3)6L[2]SA: order 4. Fixed steps; the Newton tolerance far below the step error.
  const double p = observed_order("method = imex\ntable = ARKODE_ARK436L2SA_DIRK_6_3_4\nlinear_solver = klu\n"
                                  "rtol = 1e-12\natol = 1e-14",
                                  2e-4, "imex ARK436L2SA");
  EXPECT_GT(p, 3.5);
  EXPECT_LT(p, 4.8);
}

TEST(CoupledTime, NativeFourStageWithFrozenDissipationConvergesAtSecondOrder) {
  // Seber & Bendiksen's 4-stage scheme (alpha = 1/4, 1/3, 1/2, 1) is second order on a
  // nonlinear system; freezing the dissipation after stage 2 keeps the dissipative part at
  // the first-order update of stage 2, so the scheme stays (at least) second order.
  const double p = observed_order("method = multistage\ntable = SEBER_BENDIKSEN_4STAGE\nfreeze_after_stage = 2",
                                  1e-4, "multistage frozen after 2");
  EXPECT_GT(p, 1.8);
}

TEST(CoupledTime, ExplicitTableOnTheWholeSystemConvergesAtItsOrder) {
  const double p = observed_order("method = erk\ntable = ARKODE_ZONNEVELD_5_3_4", 1e-4, "erk Zonneveld 4");
  EXPECT_GT(p, 3.5);
}

// The hint is min(fluid, structure); omega_max is the top of the spectrum (a wrong factor in
// the power iteration or the unit would move it well off the dense eigenvalue).
TEST(CoupledTime, StableStepHintCombinesFluidAndStructure) {
  const Config c = load_case(RawConfig::from_text(box_case("method = erk"), "hint"));
  const auto m = coupled::make_coupled_model(c);
  std::vector<double> y(m->size());
  m->initial_state(y);
  const auto& s = m->structure().structure();
  const Eigen::MatrixXd K(s.linear_stiffness());
  const Eigen::VectorXd ml = s.lumped_mass();
  const Eigen::MatrixXd A = ml.cwiseInverse().cwiseSqrt().asDiagonal() * K * ml.cwiseInverse().cwiseSqrt().asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
  const double wmax = std::sqrt(es.eigenvalues().maxCoeff()), w1 = std::sqrt(es.eigenvalues().minCoeff());
  std::printf("omega_1 %.6e (power %.6e), omega_max %.6e (power %.6e), fluid step %.3e s, structure %.3e s\n", w1,
              m->lowest_structural_frequency(), wmax, m->highest_structural_frequency(), m->fluid_stable_step(0, y),
              m->structure_stable_step());
  EXPECT_NEAR(m->lowest_structural_frequency(), w1, 1e-6 * w1);
  EXPECT_NEAR(m->highest_structural_frequency(), wmax, 2e-2 * wmax);  // power iteration: close, below
  EXPECT_NEAR(m->structure_stable_step(), 1.0 / m->highest_structural_frequency(), 1e-15);
  EXPECT_DOUBLE_EQ(m->stable_step(0, y), std::min(m->fluid_stable_step(0, y), m->structure_stable_step()));
}

// initial = mode_velocity: v0 is the first natural mode (K phi = omega_1^2 M phi), largest
// translational velocity 1 m/s; the fluid starts at the freestream.
TEST(CoupledTime, ModalInitialVelocityIsANaturalMode) {
  const Config c = load_case(RawConfig::from_text(box_case("method = erk"), "mode"));
  const auto m = coupled::make_coupled_model(c);
  std::vector<double> y(m->size());
  m->initial_state(y);
  const auto& s = m->structure().structure();
  const std::size_t n = s.num_free();
  const auto ys = m->structure_range().view(std::span<const double>(y));
  const Eigen::Map<const Eigen::VectorXd> q(ys.data(), Eigen::Index(n)), v(ys.data() + n, Eigen::Index(n));
  EXPECT_EQ(q.norm(), 0.0);
  const double w1 = m->lowest_structural_frequency();
  const Eigen::VectorXd r = s.linear_stiffness() * v - w1 * w1 * s.lumped_mass().cwiseProduct(v);
  EXPECT_LT(r.norm(), 1e-8 * (s.linear_stiffness() * v).norm());
  double vmax = 0;
  for (std::size_t i = 0; i < s.mesh().num_nodes(); ++i)
    for (int d = 0; d < 3; ++d)
      if (s.free_index(int(i), d) >= 0) vmax = std::max(vmax, std::abs(v(s.free_index(int(i), d))));
  EXPECT_NEAR(vmax, 1.0, 1e-12);
  const auto U = m->layout().handle("fluid.fluid").view(std::span<const double>(y));
  const auto V = m->layout().handle("fluid.volume").view(std::span<const double>(y));
  for (std::size_t i = 0; i < V.size(); ++i) ASSERT_NEAR(U[5 * i] / V[i], 1.2, 1e-12) << i;  // rho_inf
}

// Structural damping (plate_fe.damping = c, C = c M) in the coupled system: the energy
// balance becomes d(E_tot - W_e)/dt = -v^T C v = -2 c T, so (E_tot - W_e)(t) - (E_tot - W_e)(0)
// = -2 c int_0^t T dt (trapezoid over 200 rows per run: relative error ~ (omega dt)^2 / 12 ~ 1e-4).
// Without damping the left side is 0 to round-off (tests/coupled/test_coupled_rhs).
TEST(CoupledTime, StructuralDampingDissipatesTwoCTimesTheKineticEnergy) {
  const double c = 300.0;  // [1/s]: zeta = c / (2 omega_1) ~ 0.05
  const CaseResult r = run(box_case("method = erk\ntable = ARKODE_DORMAND_PRINCE_7_4_5\ndt = 0\nrtol = 1e-10\natol = 1e-14"),
                           {"plate_fe.damping=300", "run.output_dt=5e-6"});
  const auto& h = r.history;
  const auto t = h.column(0), T = h.column(h.find("T [J]")), d = h.column(h.find("E_tot - W_e"));
  double I = 0;
  for (std::size_t i = 1; i < t.size(); ++i) I += 0.5 * (t[i] - t[i - 1]) * (T[i] + T[i - 1]);
  const double lost = d.front() - d.back();
  std::printf("damping: E_tot - W_e fell by %.6e J, 2 c int T dt = %.6e J (E_tot(0) = %.3e J)\n", lost, 2 * c * I,
              h.column(h.find("E_tot [J]")).front());
  EXPECT_GT(lost, 0.1 * h.column(h.find("E_tot [J]")).front());  // a real loss
  EXPECT_NEAR(lost, 2 * c * I, 1e-3 * lost);
}

// start = steady with a cavity overpressure of 1 % p_inf: the pseudo-time relaxation reaches
// both residuals, and the state it gives is a fixed point of the coupled system itself (not
// only of the relaxed one): the plate, started at rest from it, stays where it is.
TEST(CoupledTime, SteadyStartIsAFixedPointOfTheCoupledSystem) {
  const CaseResult r = run(box_case("method = erk\ntable = ARKODE_DORMAND_PRINCE_7_4_5\ndt = 0\nrtol = 1e-10\natol = 1e-14"),
                           {"coupled.start=steady", "coupled.lower_pressure=1.01", "plate_fe.initial=rest",
                            "coupled.steady_tolerance=1e-8"});
  const auto& s = r.summary;
  std::printf("steady: %g steps to pseudo-time %.3e s, residuals fluid %.2e structure %.2e, probe %.6e m\n",
              s.at("steady_steps"), s.at("steady_pseudo_time"), s.at("steady_fluid_residual"),
              s.at("steady_structure_residual"), s.at("probe_uz"));
  EXPECT_LT(s.at("steady_fluid_residual"), 1e-8);
  EXPECT_LT(s.at("steady_structure_residual"), 1e-8);
  EXPECT_GT(s.at("steady_steps"), 10);
  const auto probe = r.history.column(r.history.find("probe_uz"));
  // Deflected into the fluid by the overpressure, ~0.00406 dp a^4 / D = 6.2e-5 m under a
  // uniform dp; the flow's own steady pressure changes it by some per cent.
  EXPECT_GT(probe.front(), 4e-5);
  EXPECT_LT(probe.front(), 8e-5);
  for (double w : probe) EXPECT_NEAR(w, probe.front(), 1e-6 * probe.front());
  EXPECT_LT(std::abs(s.at("E_tot") - r.history.column(r.history.find("E_tot")).front()), 1e-6 * s.at("E_tot"));
}

}  // namespace
}  // namespace dela
