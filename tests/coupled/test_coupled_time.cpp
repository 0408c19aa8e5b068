// Time marching and initial conditions of the coupled system (coupled_split.cpp,
// steady_state.cpp) on a small case: a 1 m x 1 m simply supported aluminium plate (lumped
// mass) as the floor (zmin) of a fluid box [0,1]^2 x [0,0.5] with far-field conditions
// elsewhere, a gas at M = 0.5, rho = 1.2 kg/m^3, cavity at p_inf. The plate is thick
// (h = 0.05 m: omega_max / omega_1 ~ 0.34 (a/h)^2 ~ 140 with rotary inertia) and the sound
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
#include "box_case.hpp"

namespace dela {
namespace {

CaseResult run(const std::string& text, const std::vector<std::string>& overrides = {}) {
  RunOptions quiet;
  quiet.progress = false;
  CaseResult r = run_case_text(text, "coupled_time", overrides, quiet);
  EXPECT_FALSE(r.failed) << r.failure;
  return r;
}

// The box case's model and its initial state y.
std::unique_ptr<coupled::CoupledModel> box_model(std::vector<double>& y) {
  auto m = coupled::make_coupled_model(load_case(RawConfig::from_text(box_case("method = erk"), "box")));
  y.resize(m->size());
  m->initial_state(y);
  return m;
}

// Errors at t_end against the reference, each relative to what it measures: the structure
// block (q, v) over |y_s,ref|, and the fluid block over its change |U_ref - U(0)| (the fluid
// stays near the freestream, so |U_ref| would hide its time-step error).
struct Err {
  double structure, fluid;
};
struct Blocks {
  BlockHandle fluid, structure;
  std::vector<double> y0;
};
const Blocks& blocks() {
  static const Blocks b = [] {
    Blocks r;
    const auto m = box_model(r.y0);
    r.fluid = m->fluid_range(), r.structure = m->structure_range();
    return r;
  }();
  return b;
}
double rel(const CaseResult& r, const CaseResult& ref, BlockHandle h, const std::vector<double>* base) {
  double d = 0, n = 0;
  for (std::size_t i = h.offset; i < h.offset + h.size; ++i) {
    d += std::pow(r.final_state[i] - ref.final_state[i], 2);
    n += std::pow(ref.final_state[i] - (base ? (*base)[i] : 0.0), 2);
  }
  return std::sqrt(d / n);
}
Err error(const CaseResult& r, const CaseResult& ref) {
  const Blocks& b = blocks();
  return {rel(r, ref, b.structure, nullptr), rel(r, ref, b.fluid, &b.y0)};
}

const CaseResult& reference() {
  static const CaseResult r =
      run(box_case("method = erk\ntable = ARKODE_VERNER_8_5_6\ndt = 0\nrtol = 1e-12\natol = 1e-15"));
  return r;
}

// Observed orders of `integrator` between dt and dt/2 (structure, fluid). The fluid error has
// a floor near 1e-7 of its change in every scheme (seen from dt = 2e-5 down): the far-field
// condition switches between in- and outflow on the side faces, where u.n ~ 0 and the
// perturbation changes its sign (a non-smooth rhs), so fluid orders are asserted only where the
// error is far above that floor (the frozen dissipation); the structure's are asserted.
Err observed_order(const std::string& integrator, double dt, const char* name, Err* finest = nullptr) {
  const auto& ref = reference();
  char buf[64];
  std::snprintf(buf, sizeof buf, "\ndt = %.17g", dt);
  const Err e1 = error(run(box_case(integrator + buf)), ref);
  std::snprintf(buf, sizeof buf, "\ndt = %.17g", dt / 2);
  const Err e2 = error(run(box_case(integrator + buf)), ref);
  const Err p{std::log2(e1.structure / e2.structure), std::log2(e1.fluid / e2.fluid)};
  std::printf("%-30s dt %.2e: structure error %.3e -> %.3e (order %.2f), fluid error %.3e -> %.3e (order %.2f)\n",
              name, dt, e1.structure, e2.structure, p.structure, e1.fluid, e2.fluid, p.fluid);
  EXPECT_LT(e2.structure, 1e-3) << name;  // the same answer (the orders below say how fast)
  EXPECT_LT(e2.fluid, 1e-3) << name;
  if (finest) *finest = e2;
  return p;
}

// One test for the three schemes, so that the reference is computed once per process.
// IMEX, ARK4(3)6L[2]SA: order 4. Fixed steps; the Newton tolerance (rtol 1e-10: corrections
// below 1e-11 of the state) far below the step error (7e-7 at dt/2) and far enough above the
// round-off of the KLU solve that a rounding change cannot fail it (rtol 1e-13 did, once).
void imex_order() {
  const Err p = observed_order("method = imex\ntable = ARKODE_ARK436L2SA_DIRK_6_3_4\nlinear_solver = klu\n"
                               "rtol = 1e-10\natol = 1e-13",
                               1e-5, "imex ARK436L2SA");
  EXPECT_GT(p.structure, 3.5);
}

// The native 4-stage scheme (Seber & Bendiksen 2008, Sec. II.D), y_k = y_0 + alpha_k dt R(y_{k-1}),
// alpha = 1/4, 1/3, 1/2, 1: second order on a nonlinear system when every stage evaluates the
// whole R (freeze_after_stage = 0). With the dissipation D frozen after stage 2, the last stage
// uses D(y_1), y_1 = y_0 + dt/4 R: y_4 = y_0 + dt (F(y_3) + D(y_1)) has the dt^2 term
// dt^2 (F'R/2 + D'R/4) instead of dt^2 (F + D)'R/2, so the scheme is FIRST order in its
// dissipative part (second in the rest); the error is small because D is (a fourth difference).
void native_order() {
  // (On a linear system the scheme is the degree-4 Taylor polynomial: the linear structure,
  // which dominates its error, converges at 4.)
  Err e0, e2;
  const Err p0 = observed_order("method = multistage\ntable = SEBER_BENDIKSEN_4STAGE\nfreeze_after_stage = 0",
                                7e-6, "multistage, no freezing", &e0);
  EXPECT_GT(p0.structure, 1.8);
  const Err p2 = observed_order("method = multistage\ntable = SEBER_BENDIKSEN_4STAGE\nfreeze_after_stage = 2",
                                7e-6, "multistage, frozen after 2", &e2);
  EXPECT_NEAR(p2.fluid, 1.0, 0.15);
  EXPECT_GT(e2.fluid, 100 * e0.fluid);  // the frozen dissipation is what makes the error
}

void erk_order() {
  const Err p = observed_order("method = erk\ntable = ARKODE_ZONNEVELD_5_3_4", 7e-6, "erk Zonneveld 4");
  EXPECT_GT(p.structure, 3.5);
}

TEST(CoupledTime, ImexNativeAndExplicitSchemesConvergeAtTheirOrdersOnTheWholeSystem) {
  imex_order();
  native_order();
  erk_order();
}

// The linear plate's implicit part is linear (integrator.linearly_implicit = auto): one Newton
// step per implicit stage (ARK436L2SA: stages 2-6), the Jacobian evaluated once, and the same
// stages as the iterated Newton solve to its tolerance (rtol 1e-10). The corotational plate
// is not linear and keeps iterating.
TEST(CoupledTime, LinearPlateTakesOneNewtonStepPerImplicitStage) {
  const std::string imex = "method = imex\ntable = ARKODE_ARK436L2SA_DIRK_6_3_4\nlinear_solver = klu\n"
                           "rtol = 1e-10\natol = 1e-13\ndt = 5e-5";
  const CaseResult lin = run(box_case(imex));
  const CaseResult full = run(box_case(imex), {"integrator.linearly_implicit=off"});
  EXPECT_EQ(lin.stats.newton_iters, 5 * lin.stats.steps);
  EXPECT_EQ(lin.stats.jac_evals, 1);
  EXPECT_GT(full.stats.newton_iters, lin.stats.newton_iters);
  const Blocks& b = blocks();
  EXPECT_LT(rel(lin, full, b.structure, nullptr), 1e-8);
  EXPECT_LT(rel(lin, full, b.fluid, &b.y0), 1e-8);
  EXPECT_NE(lin.integrator.find("linearly implicit"), std::string::npos) << lin.integrator;
  EXPECT_EQ(full.integrator.find("linearly implicit"), std::string::npos) << full.integrator;
  const CaseResult corot = run(box_case(imex), {"plate_fe.structure=corotational"});
  EXPECT_EQ(corot.integrator.find("linearly implicit"), std::string::npos) << corot.integrator;
}

// The hint is min(fluid, structure); omega_max is the top of the spectrum (a wrong factor in
// the power iteration or the unit would move it well off the dense eigenvalue).
TEST(CoupledTime, StableStepHintCombinesFluidAndStructure) {
  std::vector<double> y;
  const auto m = box_model(y);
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
  std::vector<double> y;
  const auto m = box_model(y);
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
  // Deflected into the fluid by the overpressure, ~0.00406 dp a^4 / D = 5.0e-4 m under a
  // uniform dp = 0.01 p_inf = 9.9e4 Pa (D = 8.0e5 N m); the flow's own steady pressure changes
  // it by some per cent.
  EXPECT_GT(probe.front(), 4e-4);
  EXPECT_LT(probe.front(), 6e-4);
  for (double w : probe) EXPECT_NEAR(w, probe.front(), 1e-6 * probe.front());
  EXPECT_LT(std::abs(s.at("E_tot") - r.history.column(r.history.find("E_tot")).front()), 1e-6 * s.at("E_tot"));
}

// Local pseudo-time steps (dt_i / min dt on the rate of each fluid dof's W) precondition the
// march; the fixed point is the same: the same deflection to the residual tolerance, in no
// more steps.
TEST(CoupledTime, SteadyStartWithLocalStepsReachesTheSameState) {
  const std::string integ = "method = erk\ntable = ARKODE_DORMAND_PRINCE_7_4_5\ndt = 0\nrtol = 1e-10\natol = 1e-14";
  const std::vector<std::string> base = {"coupled.start=steady", "coupled.lower_pressure=1.01", "plate_fe.initial=rest",
                                         "coupled.steady_tolerance=1e-8", "run.t_end=1e-5"};
  auto with = [](std::vector<std::string> o, const std::string& extra) {
    o.push_back(extra);
    return o;
  };
  const CaseResult global = run(box_case(integ), with(base, "coupled.steady_local_steps=false"));
  const CaseResult local = run(box_case(integ), with(base, "coupled.steady_local_steps=true"));
  const auto& g = global.summary;
  const auto& l = local.summary;
  std::printf("steady: %g steps global, %g local; probe %.9e / %.9e m\n", g.at("steady_steps"), l.at("steady_steps"),
              g.at("probe_uz"), l.at("probe_uz"));
  EXPECT_LT(l.at("steady_fluid_residual"), 1e-8);
  EXPECT_LT(l.at("steady_structure_residual"), 1e-8);
  EXPECT_LE(l.at("steady_steps"), g.at("steady_steps"));
  // both within the structure tolerance of the one fixed point
  EXPECT_NEAR(l.at("probe_uz"), g.at("probe_uz"), 1e-7 * std::abs(g.at("probe_uz")));
}

// steady_structure = rigid: the plate stays flat and at rest; only the fluid residual has to
// fall, and the structure's static residual under the loads is reported (with a 1 % cavity
// overpressure the flat plate is far from its equilibrium: ~1), with the probe's deflection
// under them. The flat wall in the freestream is steady from the start: its change per CFL-1
// step is round-off (below kSteadyRoundoff), reported as such, and the march stops at once.
// (The M6 plate wing at alpha = 0 is the real use: validation/coupled_onera_m6/README.md.)
TEST(CoupledTime, SteadyStartRigidHoldsTheStructureFlat) {
  const CaseResult r = run(box_case("method = erk\ntable = ARKODE_DORMAND_PRINCE_7_4_5\ndt = 0\nrtol = 1e-10\natol = 1e-14"),
                           {"coupled.start=steady", "coupled.lower_pressure=1.01", "plate_fe.initial=rest",
                            "coupled.steady_tolerance=1e-8", "coupled.steady_structure=rigid", "run.t_end=1e-5"});
  const auto& s = r.summary;
  EXPECT_LT(s.at("steady_fluid_residual"), 1e-14);
  EXPECT_EQ(s.at("steady_steps"), 0);
  EXPECT_GT(s.at("steady_structure_residual"), 0.5);
  // the relaxed start of the same overpressure deflects the probe by 4.94e-4 m (test above);
  // the linear static response to the flat plate's loads is of that size
  EXPECT_GT(s.at("steady_static_probe_uz"), 4e-4);
  EXPECT_LT(s.at("steady_static_probe_uz"), 6e-4);
  EXPECT_EQ(r.history.column(r.history.find("probe_uz")).front(), 0.0);
  EXPECT_EQ(r.history.column(r.history.find("T [J]")).front(), 0.0);
}

// steady_structure = static: the structure without inertia, relaxed through K0^-1 (F - f(q))
// at the fluid's step. The same fixed point as the relaxed start (the cavity overpressure's
// deflection), for the linear and the corotational plate; the march and the state do not
// depend on the structure's mass (its density x 1e-4 moves omega_max up 100x, which would cut
// the relaxed start's step 100x); the state is a fixed point of the coupled system itself.
TEST(CoupledTime, SteadyStartStaticReachesTheRelaxedStateAtTheFluidsStep) {
  const std::string integ = "method = erk\ntable = ARKODE_DORMAND_PRINCE_7_4_5\ndt = 0\nrtol = 1e-10\natol = 1e-14";
  const std::vector<std::string> base = {"coupled.start=steady", "coupled.lower_pressure=1.01", "plate_fe.initial=rest",
                                         "coupled.steady_tolerance=1e-8", "coupled.steady_local_steps=true",
                                         "run.t_end=1e-5", "run.output_dt=1e-6"};
  auto with = [](std::vector<std::string> o, std::initializer_list<std::string> extra) {
    o.insert(o.end(), extra);
    return o;
  };
  const CaseResult relax = run(box_case(integ), base);
  const CaseResult quasi = run(box_case(integ), with(base, {"coupled.steady_structure=static"}));
  const CaseResult light = run(box_case(integ), with(base, {"coupled.steady_structure=static", "plate_fe.rho=0.27"}));
  const CaseResult corot = run(box_case(integ), with(base, {"coupled.steady_structure=static",
                                                            "plate_fe.structure=corotational"}));
  const auto& r = relax.summary;
  const auto& q = quasi.summary;
  const auto& l = light.summary;
  const auto& c = corot.summary;
  std::printf("steady: relax %g steps, static %g (plate density / 1e4: %g), corotational %g; probe %.9e / %.9e / "
              "%.9e / %.9e m\n",
              r.at("steady_steps"), q.at("steady_steps"), l.at("steady_steps"), c.at("steady_steps"), r.at("probe_uz"),
              q.at("probe_uz"), l.at("probe_uz"), c.at("probe_uz"));
  for (const auto* s : {&q, &l, &c}) {
    EXPECT_LT(s->at("steady_fluid_residual"), 1e-8);
    EXPECT_LT(s->at("steady_structure_residual"), 1e-8);
  }
  // the one fixed point, to the residual tolerance
  EXPECT_NEAR(q.at("probe_uz"), r.at("probe_uz"), 1e-7 * std::abs(r.at("probe_uz")));
  // no inertia: the same march whatever the mass (the loads and K0 are the same)
  // (the steady states; the summaries' probe_uz is at t_end, after the plates of different mass
  // have answered the residual imbalance left at the tolerance)
  EXPECT_EQ(l.at("steady_steps"), q.at("steady_steps"));
  const double q0 = quasi.history.column(quasi.history.find("probe_uz")).front();
  EXPECT_EQ(light.history.column(light.history.find("probe_uz")).front(), q0);
  // the summary's static deflection is the steady state's, the one the run started from
  EXPECT_EQ(q.at("steady_static_probe_uz"), q0);
  EXPECT_EQ(r.at("steady_static_probe_uz"), relax.history.column(relax.history.find("probe_uz")).front());
  // 5e-4 m is 1 % of the plate's thickness: the corotational plate's static state is the linear
  // one to a multiple of (w / h)^2 ~ 1e-4 (membrane stiffening; measured 1.3e-4)
  EXPECT_NEAR(c.at("probe_uz"), q.at("probe_uz"), 1e-3 * std::abs(q.at("probe_uz")));
  // a fixed point of the coupled system: the plate, started at rest from it, stays
  for (const auto* res : {&quasi, &corot}) {
    const auto probe = res->history.column(res->history.find("probe_uz"));
    for (double w : probe) EXPECT_NEAR(w, probe.front(), 1e-6 * std::abs(probe.front()));
  }
}

}  // namespace
}  // namespace dela
