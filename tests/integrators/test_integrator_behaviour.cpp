// Integrator behaviour that is not about order: restart equals an uninterrupted run, failure
// handling (non-finite state, non-physical state, fatal model errors), statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/case_runner.hpp"
#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/state_layout.hpp"
#include "integrators/arkode_integrator.hpp"

namespace dela {
namespace {

namespace fs = std::filesystem;

const char* kOde = R"(
[case]
model = verification_ode
[run]
t_end = 4.0
output_dt = 0.25
checkpoint_dt = 1.0
progress_s = 0
[integrator]
method = erk
table = ARKODE_DORMAND_PRINCE_7_4_5
dt = 0
rtol = 1e-6
atol = 1e-9
)";

// A folder of its own for each test (CTest runs tests in parallel).
fs::path fresh_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string id = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : id)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  const fs::path d = fs::temp_directory_path() / ("dela_test_" + name + "_" + id);
  fs::remove_all(d);
  return d;
}

class Restart : public ::testing::TestWithParam<std::vector<std::string>> {};

TEST_P(Restart, EqualsUninterruptedRun) {
  const auto dir = fresh_dir("restart");
  RunOptions o;
  o.progress = false;
  o.output_dir = dir / "full";
  const CaseResult full = run_case_text(kOde, "t", GetParam(), o);
  ASSERT_FALSE(full.failed);
  // The checkpoint of the full run holds the state at t = 3 (the last one before t_end).
  ASSERT_TRUE(fs::exists(dir / "full" / "checkpoint.bin"));
  fs::copy_file(dir / "full" / "checkpoint.bin", dir / "ckpt.bin");
  const Checkpoint c = Checkpoint::load(dir / "ckpt.bin", 2);
  EXPECT_DOUBLE_EQ(c.t, 3.0);
  RunOptions r = o;
  r.output_dir = dir / "restarted";
  r.restart_file = dir / "ckpt.bin";
  const CaseResult again = run_case_text(kOde, "t", GetParam(), r);
  ASSERT_EQ(full.final_state.size(), again.final_state.size());
  for (std::size_t i = 0; i < full.final_state.size(); ++i)
    EXPECT_EQ(full.final_state[i], again.final_state[i]) << "component " << i;  // bitwise
  EXPECT_EQ(read_file(dir / "full" / "history.csv"), read_file(dir / "restarted" / "history.csv"));
  EXPECT_EQ(full.stats.steps, again.stats.steps);
}

INSTANTIATE_TEST_SUITE_P(
    Integrators, Restart,
    ::testing::Values(std::vector<std::string>{},
                      std::vector<std::string>{"integrator.method=cvode-bdf"},
                      std::vector<std::string>{"integrator.method=multistage",
                                               "integrator.table=SEBER_BENDIKSEN_4STAGE",
                                               "integrator.dt=0.01"},
                      std::vector<std::string>{"integrator.method=dirk",
                                               "integrator.table=ARKODE_SDIRK_5_3_4"}));

const char* kBlowup = R"(
[case]
model = blowup
[run]
t_end = 2.0
output_dt = 0.1
progress_s = 0
[integrator]
method = erk
table = ARKODE_HEUN_EULER_2_1_2
dt = 0.01
)";

TEST(Failure, NonFiniteStateStopsWithTimeReachedAndKeepsHistory) {
  const auto dir = fresh_dir("blowup");
  RunOptions o;
  o.progress = false;
  o.output_dir = dir;
  const CaseResult r = run_case_text(kBlowup, "t", {}, o);
  EXPECT_TRUE(r.failed);
  EXPECT_GT(r.t_reached, 0.9);  // the exact solution is finite up to t = 1
  EXPECT_LT(r.t_reached, 1.6);
  EXPECT_TRUE(fs::exists(dir / "history.csv"));
  EXPECT_NE(read_file(dir / "run_info.json").find("\"status\": \"failed\""), std::string::npos);
  EXPECT_NE(read_file(dir / "history.csv").find("\n0.9,"), std::string::npos);
}

TEST(Failure, RecoverableStateMakesAdaptiveStepsRetryThenFail) {
  RunOptions o;
  o.progress = false;
  const CaseResult r = run_case_text(kBlowup, "t", {"blowup.limit=50", "integrator.dt=0"}, o);
  EXPECT_TRUE(r.failed);
  EXPECT_NE(r.failure.find("exceeds the limit"), std::string::npos) << r.failure;
  EXPECT_GT(r.t_reached, 0.95);  // y = 50 at t = 0.98
}

TEST(Failure, FatalModelErrorIsRethrownWithItsMessage) {
  RunOptions o;
  o.progress = false;
  try {
    run_case_text(kBlowup, "t", {"blowup.fatal_after=0.5", "integrator.method=cvode-adams", "integrator.dt=0"}, o);
    FAIL() << "expected the model's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("deliberate fatal error"), std::string::npos) << e.what();
    EXPECT_EQ(dynamic_cast<const SolverError*>(&e), nullptr) << "must be the model's own exception";
  }
}

// integrator.cfl on adaptive ARKODE: every step at most cfl x the model's stable-step hint
// (ARKODE's stability function; a given first step bounded by the hint at t0). heat1d (n = 49, kappa = 1): hint h^2 / (2 kappa) = 2e-4 for
// the whole rhs, which Dormand-Prince would exceed 1.6x (its real-axis limit 3.3 / lambda_max);
// IMEX takes the explicit part's hint (the reaction's, about 2 here), which never binds.
const char* kHeat = R"(
[case]
model = heat1d
[run]
t_end = 0.05
output_dt = 0.05
progress_s = 0
[integrator]
method = erk
rtol = 1e-6
atol = 1e-9
)";

TEST(StabilityCap, ErkStepsNeverExceedCflTimesTheHint) {
  RunOptions o;
  o.progress = false;
  const double hint = 1.0 / (50.0 * 50.0) / 2.0, t_end = 0.05;
  for (const char* backend : {"arkstep", "erkstep"}) {
    SCOPED_TRACE(backend);
    const std::string b = std::string("integrator.backend=") + backend;
    const CaseResult free = run_case_text(kHeat, "t", {b}, o);
    ASSERT_FALSE(free.failed) << free.failure;
    EXPECT_EQ(free.stats.stability_limited_steps, 0);
    EXPECT_LT(double(free.stats.steps), t_end / hint);  // the cap below binds
    // A first step given (10x the cap) is capped too; ARKODE's own estimate would not be.
    const CaseResult capped = run_case_text(kHeat, "t", {b, "integrator.cfl=0.5", "integrator.initial_dt=1e-3"}, o);
    ASSERT_FALSE(capped.failed) << capped.failure;
    EXPECT_GE(double(capped.stats.steps), t_end / (0.5 * hint) * (1 - 1e-12));
    EXPECT_GT(capped.stats.stability_limited_steps, capped.stats.steps / 2);
    EXPECT_NE(capped.integrator.find("step <= 0.5 x stable-step hint"), std::string::npos) << capped.integrator;
  }
  // IMEX: the explicit part's hint; the whole rhs's would force 500 steps.
  const CaseResult imex = run_case_text(kHeat, "t", {"integrator.method=imex", "integrator.cfl=0.5"}, o);
  ASSERT_FALSE(imex.failed) << imex.failure;
  EXPECT_EQ(imex.stats.stability_limited_steps, 0);
  EXPECT_LT(double(imex.stats.steps), 0.1 * t_end / (0.5 * hint));
}

// integrator.step_hold = 1 lets the step follow the controller: a cap 1.37x the step in hand,
// inside ARKODE's default hold band [1, 1.5], would otherwise keep the smaller step forever.
TEST(StabilityCap, StepHoldOneLetsTheStepGrowToTheCap) {
  RunOptions o;
  o.progress = false;
  const std::vector<std::string> capped = {"integrator.cfl=0.5", "integrator.initial_dt=7.3e-5"};
  const CaseResult held = run_case_text(kHeat, "t", capped, o);
  std::vector<std::string> hold_one = capped;
  hold_one.push_back("integrator.step_hold=1");
  const CaseResult free = run_case_text(kHeat, "t", hold_one, o);
  ASSERT_FALSE(held.failed || free.failed);
  const double cap = 0.5 * 1.0 / (50.0 * 50.0) / 2.0;
  EXPECT_GE(double(held.stats.steps), 0.05 / 7.3e-5 * (1 - 1e-12));  // held at the first step
  // at the cap from the second step on: the first (7.3e-5), then steps of the cap to t_end
  EXPECT_LE(double(free.stats.steps), 1 + std::ceil((0.05 - 7.3e-5) / cap * (1 - 1e-12)));
}

// y' = -100 y with a counting stable-step hint 1e-3 (of the whole rhs): integrator.cfl_every = k
// takes the hint at t0 (the given first step's bound) and then after every k-th accepted step.
class CountedHint final : public Model {
 public:
  CountedHint() { layout_.add("y", 1); }
  const StateLayout& layout() const override { return layout_; }
  void initial_state(std::span<double> y0) const override { y0[0] = 1.0; }
  void rhs(double, std::span<const double> y, std::span<double> f) override { f[0] = -100.0 * y[0]; }
  double stable_step(double, std::span<const double>) const override { return ++calls, 1e-3; }
  mutable long calls = 0;

 private:
  StateLayout layout_;
};

TEST(StabilityCap, HintIsTakenEveryCflEverySteps) {
  for (const long every : {1L, 10L}) {
    integ::Options opt;
    opt.method = "erk";
    opt.table = "ARKODE_DORMAND_PRINCE_7_4_5";
    opt.explicit_table = butcher::load_arkode(opt.table);
    opt.rtol = 1e-3;
    opt.atol = 1e-8;
    opt.cfl = 1.0;
    opt.cfl_every = every;
    opt.initial_dt = 1e-3;
    CountedHint m;
    integ::ArkodeIntegrator I(opt);
    std::vector<double> y{1.0};
    I.init(m, 0.0, y, 0.0);
    I.set_stop_time(0.2);
    I.advance(0.2, y);
    const IntegratorStats s = I.stats();
    EXPECT_GE(s.steps, 200);  // the cap 1e-3 binds: the error alone would allow 10x
    // The bound of the first step, then ARKODE's call after each accepted step: calls 0..steps,
    // of which every every-th evaluates the hint.
    EXPECT_EQ(m.calls, 1 + s.steps / every) << "every " << every << ", steps " << s.steps;
  }
}

TEST(Statistics, CountsAreConsistent) {
  RunOptions o;
  o.progress = false;
  const CaseResult r = run_case_text(kOde, "t", {"integrator.dt=0.1", "integrator.table=CLASSICAL_RK4_4"}, o);
  EXPECT_EQ(r.stats.steps, 40);
  EXPECT_EQ(r.stats.rhs_evals, 4 * 40 + 4);  // 4 stages a step; +1 per segment start (4 segments)
}

}  // namespace
}  // namespace dela
