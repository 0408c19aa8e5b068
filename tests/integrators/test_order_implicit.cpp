// The implicit paths on a stiff method-of-lines problem with an exact solution (heat1d with the
// discrete manufactured source: the nodal values of e^{-t} sin(pi x) solve the semi-discrete
// system exactly, so the error is the time integrator's alone). Stiffness: the largest
// eigenvalue of kappa L is about -4 kappa/h^2 = -1e4 for n = 49, so explicit methods would need
// dt < 2e-4; the steps used here are 100-1000x larger.
#include <gtest/gtest.h>

#include "core/registry.hpp"
#include "order_helpers.hpp"

namespace dela {
namespace {

const char* kHeat = R"(
[case]
model = heat1d
analysis = transient
[run]
t_end = 1.0
progress_s = 0
[integrator]
method = dirk
linear_solver = klu
[heat1d]
n = 49
kappa = 1.0
reaction = 0.5
source = discrete
)";

struct Case {
  std::string method, table;
  int order;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.method << " " << c.table; }

class ImplicitOrder : public ::testing::TestWithParam<Case> {};

TEST_P(ImplicitOrder, ReachesOrderWithKlu) {
  const Case& c = GetParam();
  // DIRK (fully implicit) on the linear heat equation: the exact solution stays in the slow
  // eigenmode sin(pi x), the stiff modes are present but never excited, so no order reduction is
  // expected and the nominal order must show. IMEX keeps the nonlinear reaction as its explicit
  // part (it couples the modes): the 3rd- and 4th-order ARK pairs keep their order there. The
  // 5th-order pair ARK5(4)8L shows order reduction on the coupled problem (observed 4.7-4.8
  // for dt = 0.05 ... 0.003125, stage order 2), so it is checked on the linear problem, where
  // the explicit part is the source alone.
  std::vector<std::string> ov = {"integrator.method=" + c.method, "integrator.table=" + c.table};
  if (c.method == "dirk" || c.order >= 5) ov.push_back("heat1d.reaction=0");
  const auto r = test::observed_order(kHeat, ov, {0.1, 0.05, 0.025, 0.0125, 0.00625, 0.003125}, 1e-11);
  EXPECT_GT(r.order, c.order - 0.2) << c.method << " " << c.table << ": " << r.text;
}

std::vector<Case> cases() {
  return {{"dirk", "ARKODE_SDIRK_2_1_2", 2},          {"dirk", "ARKODE_BILLINGTON_3_3_2", 2},
          {"dirk", "ARKODE_TRBDF2_3_3_2", 2},         {"dirk", "ARKODE_KVAERNO_4_2_3", 3},
          {"dirk", "ARKODE_ARK324L2SA_DIRK_4_2_3", 3}, {"dirk", "ARKODE_SDIRK_5_3_4", 4},
          {"imex", "ARKODE_ARK324L2SA_DIRK_4_2_3", 3}, {"imex", "ARKODE_ARK436L2SA_DIRK_6_3_4", 4},
          {"imex", "ARKODE_ARK548L2SA_DIRK_8_4_5", 5}};
}

std::string name(const ::testing::TestParamInfo<Case>& i) { return i.param.method + "_" + i.param.table; }

INSTANTIATE_TEST_SUITE_P(Tables, ImplicitOrder, ::testing::ValuesIn(cases()), name);

TEST(ImplicitPath, KluAndDenseAgree) {
  RunOptions quiet;
  quiet.progress = false;
  const auto klu = run_case_text(kHeat, "t", {"integrator.dt=0.05"}, quiet);
  const auto dense = run_case_text(kHeat, "t", {"integrator.dt=0.05", "integrator.linear_solver=dense"}, quiet);
  ASSERT_EQ(klu.final_state.size(), dense.final_state.size());
  for (std::size_t i = 0; i < klu.final_state.size(); ++i)
    EXPECT_NEAR(klu.final_state[i], dense.final_state[i], 1e-9);
  EXPECT_GT(klu.stats.newton_iters, 0);
  EXPECT_GT(klu.stats.jac_evals, 0);
}

TEST(ImplicitPath, JacobianEveryAndPredictorReachTheNewtonIteration) {
  // integrator.jacobian_every = 1 asks ARKODE for a Jacobian every step (its default reuses one
  // for up to 51 steps); predictor = 1 starts each stage from the maximum-order interpolant.
  // Neither may change the solution beyond the Newton tolerance: ARKODE stops Newton at a WRMS
  // correction of 0.1 with weights 1/(rtol |y| + atol), i.e. about 3e-12 here per stage, so 100
  // stages stay far inside 1e-9.
  RunOptions quiet;
  quiet.progress = false;
  const std::vector<std::string> base = {"integrator.dt=0.05", "integrator.rtol=1e-10",
                                         "integrator.atol=1e-12"};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), base.begin(), base.end());
    return run_case_text(kHeat, "t", extra, quiet);
  };
  const auto ref = with({});
  const auto every = with({"integrator.jacobian_every=1"});
  const auto pred = with({"integrator.predictor=1"});
  ASSERT_EQ(every.stats.steps, 20);
  EXPECT_LT(ref.stats.jac_evals, ref.stats.steps);
  EXPECT_GE(every.stats.jac_evals, every.stats.steps);
  // The predictor reaches ARKODE: a different first guess takes a different Newton path.
  EXPECT_NE(pred.stats.newton_iters, ref.stats.newton_iters);
  for (std::size_t i = 0; i < ref.final_state.size(); ++i) {
    EXPECT_NEAR(every.final_state[i], ref.final_state[i], 1e-9);
    EXPECT_NEAR(pred.final_state[i], ref.final_state[i], 1e-9);
  }
}

TEST(ImplicitPath, SpatialOrderTwoWithContinuousSource) {
  // Against the continuous exact solution the semi-discretization is second order in h.
  RunOptions quiet;
  quiet.progress = false;
  std::vector<double> err;
  const std::vector<long> ns = {9, 19, 39};
  for (long n : ns) {
    const auto r = run_case_text(kHeat, "t",
                                 {"heat1d.source=continuous", "heat1d.n=" + std::to_string(n),
                                  "integrator.method=cvode-bdf", "integrator.rtol=1e-10",
                                  "integrator.atol=1e-12", "integrator.linear_solver=klu"},
                                 quiet);
    err.push_back(r.summary.at("l2_error"));
  }
  for (std::size_t i = 1; i < ns.size(); ++i) {
    const double p = std::log(err[i - 1] / err[i]) / std::log(double(ns[i] + 1) / double(ns[i - 1] + 1));
    EXPECT_GT(p, 2 - 0.2) << "h ratio " << i << " errors " << err[i - 1] << " " << err[i];
  }
}

TEST(Cvode, MeetsRequestedTolerance) {
  // Global error of CVODE tracks the requested tolerance: it stays within a small multiple of
  // rtol and falls as rtol falls (tolerance proportionality), for BDF (dense and KLU) and Adams.
  RunOptions quiet;
  quiet.progress = false;
  const char* ode = R"(
[case]
model = verification_ode
[run]
t_end = 4.0
progress_s = 0
[integrator]
method = cvode-bdf
)";
  for (const std::string m : {"cvode-bdf", "cvode-adams"}) {
    for (const std::string ls : {"dense", "klu"}) {
      if (m == "cvode-adams" && ls == "klu") continue;
      double prev = 1.0;
      for (double rtol : {1e-5, 1e-7, 1e-9}) {
        char r[32], a[32];
        std::snprintf(r, sizeof r, "%g", rtol);
        std::snprintf(a, sizeof a, "%g", rtol * 1e-2);
        const auto res = run_case_text(ode, "t",
                                       {"integrator.method=" + m, "integrator.linear_solver=" + ls,
                                        std::string("integrator.rtol=") + r,
                                        std::string("integrator.atol=") + a},
                                       quiet);
        const double e = res.summary.at("l2_error");
        EXPECT_LT(e, 50 * rtol) << m << " " << ls << " rtol " << rtol;
        EXPECT_LT(e, prev) << m << " " << ls << " rtol " << rtol;
        prev = e;
      }
    }
  }
}

}  // namespace
}  // namespace dela
