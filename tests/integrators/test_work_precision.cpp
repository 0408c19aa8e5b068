// `dela work-precision` on a problem whose error is known exactly: the damped oscillator
// y1' = y2 - sigma y1, y2' = -omega^2 y1 - sigma y2, y(0) = (1, 0) (models/verification).
// With v = (1, i omega) and lambda = -sigma + i omega, y(0) = Re v and
//   y(t) = Re(e^{lambda t} v),   y_n = Re(R(h lambda)^n v)   (n fixed steps of size h),
// where R is the scheme's stability function computed from its Butcher table
// (stability_function.hpp, the dissipation -sigma y frozen after stage F as the native scheme
// does). So each run's error against the (tight) reference is predicted without running it:
//   final state: ||y_N - y(T)|| / ||y(T)||;   history y1: max_k |Re R^{n_k} - y1(t_k)| / max_k |y1(t_k)|.
// The tool must reproduce these numbers, hence each table's observed order (4 for classical
// RK4 and for the seed paper's scheme evaluated in every stage, 3 for Knoth-Wolke, 1 for the
// paper's scheme with the dissipation frozen after stage 2), and the
// cost bookkeeping (stable-step start, steps on the output grid, cost at a target accuracy).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>

#include "integrators/butcher_tables.hpp"
#include "stability_function.hpp"
#include "test_case_file.hpp"
#include "tools.hpp"

namespace dela {
namespace {

namespace fs = std::filesystem;
using cplx = std::complex<double>;

constexpr double kSigma = 0.5, kT = 10.0, kOut = 0.5;

const char* kCase = R"(
[case]
model = verification_ode
analysis = transient
[run]
t_end = 10
output_dt = 0.5
progress_s = 0
[integrator]
method = erk
[verification_ode]
problem = linear_oscillator
omega = 1
sigma = 0.5
)";

struct Predicted {
  double final_error, history_error;
};

// The errors of n = T/h steps of the scheme (table t, frozen after stage F) at step h.
Predicted predict(const butcher::Table& t, int F, double h) {
  const cplx R = test::stability_function(t, F, 1.0, kSigma, h), lambda(-kSigma, 1.0);
  const cplx v1 = 1.0, v2(0.0, 1.0);
  double num = 0, den = 0;
  const int per_out = static_cast<int>(std::lround(kOut / h));
  for (int k = 0; k <= static_cast<int>(std::lround(kT / kOut)); ++k) {
    const double tk = k * kOut;
    const double exact = std::real(std::exp(lambda * tk) * v1);
    num = std::max(num, std::abs(std::real(std::pow(R, k * per_out) * v1) - exact));
    den = std::max(den, std::abs(exact));
  }
  const int N = static_cast<int>(std::lround(kT / h));
  const cplx RN = std::pow(R, N), E = std::exp(lambda * kT);
  const double d1 = std::real((RN - E) * v1), d2 = std::real((RN - E) * v2);
  const double e1 = std::real(E * v1), e2 = std::real(E * v2);
  return {std::hypot(d1, d2) / std::hypot(e1, e2), num / den};
}

fs::path write_case() { return test::write_test_case("work_precision", kCase); }

tools::WorkPrecisionSpec spec(const std::vector<std::string>& tables, const fs::path& out = {}) {
  tools::WorkPrecisionSpec w;
  w.compare.case_file = write_case();
  w.compare.tables = tables;
  w.compare.histories = {"y1"};
  w.compare.output_dir = out;
  w.compare.plots = false;
  w.levels = 4;
  w.stable_steps = 200;
  w.targets = {0.5, 1e-4, 1e-12};
  return w;
}

struct Scheme {
  std::string spec;
  butcher::Table table;
  int F;
  double order;  // of the scheme on this linear problem
};

TEST(WorkPrecision, ErrorsAreThoseOfTheStabilityFunction) {
  const std::vector<Scheme> schemes = {
      {"CLASSICAL_RK4_4", butcher::dela_table("CLASSICAL_RK4_4"), 0, 4},
      {"ARKODE_KNOTH_WOLKE_3_3", butcher::load_arkode("ARKODE_KNOTH_WOLKE_3_3"), 0, 3},
      {"multistage:SEBER_BENDIKSEN_4STAGE@freeze_after_stage=0",
       butcher::dela_table("SEBER_BENDIKSEN_4STAGE"), 0, 4},
      // Dissipation frozen after stage 2: the -sigma y part is taken at the second stage's state
      // (t + h/4) in stages 3 and 4, a first-order error in that part.
      {"multistage:SEBER_BENDIKSEN_4STAGE", butcher::dela_table("SEBER_BENDIKSEN_4STAGE"), 2, 1}};
  std::vector<std::string> tables;
  for (const auto& s : schemes) tables.push_back(s.spec);
  const tools::WorkPrecisionResult res = tools::work_precision(spec(tables));
  ASSERT_EQ(res.rows.size(), schemes.size());
  ASSERT_EQ(res.compare.histories, std::vector<std::string>{"y1 [-]"});
  for (std::size_t i = 0; i < schemes.size(); ++i) {
    const Scheme& s = schemes[i];
    const auto& row = res.rows[i];
    EXPECT_EQ(row.table, s.spec);
    // The stable steps of this problem (|lambda| = 1.12) exceed output_dt: the sequence starts
    // at the output interval itself and halves.
    ASSERT_GT(row.stable_dt, kOut) << s.spec;
    std::vector<double> pred_hist;
    std::vector<double> hs;
    for (const auto& r : res.compare.rows) {
      if (r.table != s.spec) continue;
      hs.push_back(r.step_or_tol);
      const Predicted p = predict(s.table, s.F, r.step_or_tol);
      pred_hist.push_back(p.history_error);
      // The reference (Verner 8(5)6 at a quarter of the finest step) is off by ~1e-12.
      EXPECT_NEAR(r.error, p.final_error, 1e-6 * p.final_error + 1e-12) << s.spec << " h " << r.step_or_tol;
      EXPECT_NEAR(r.history_errors.at(0), p.history_error, 1e-6 * p.history_error + 1e-12)
          << s.spec << " h " << r.step_or_tol;
      EXPECT_GT(p.history_error, 1e-7) << "the sequence should stay above the reference's error";
    }
    ASSERT_EQ(hs.size(), 4u);
    EXPECT_DOUBLE_EQ(hs[0], kOut);
    EXPECT_DOUBLE_EQ(hs[3], kOut / 8);
    const double predicted_order = std::log(pred_hist[2] / pred_hist[3]) / std::log(2.0);
    EXPECT_NEAR(row.order, predicted_order, 1e-5) << s.spec;
    if (s.order > 0) {
      EXPECT_NEAR(row.order, s.order, 0.15) << s.spec;
    }
  }
}

TEST(WorkPrecision, CostAtTargetAccuracy) {
  const fs::path out = fs::temp_directory_path() / "dela_work_precision_out";
  fs::remove_all(out);
  const auto res = tools::work_precision(spec({"CLASSICAL_RK4_4", "ARKODE_KNOTH_WOLKE_3_3"}, out));
  ASSERT_EQ(res.rows.size(), 2u);
  for (const auto& row : res.rows) {
    ASSERT_EQ(row.targets.size(), 3u);
    std::vector<const tools::CompareRow*> rs;
    for (const auto& r : res.compare.rows)
      if (r.table == row.table) rs.push_back(&r);
    // 0.5: already the coarsest (stability-allowed) step is that accurate.
    EXPECT_TRUE(row.targets[0].stability_limited) << row.table;
    EXPECT_EQ(row.targets[0].evals, static_cast<double>(rs.front()->rhs_evals));
    // 1e-4: between two rows, so between their costs.
    const auto& t = row.targets[1];
    EXPECT_FALSE(t.stability_limited);
    ASSERT_TRUE(std::isfinite(t.evals)) << row.table;
    bool bracketed = false;
    for (std::size_t k = 1; k < rs.size(); ++k)
      if (rs[k - 1]->history_errors[0] >= 1e-4 && rs[k]->history_errors[0] <= 1e-4)
        bracketed = t.evals >= rs[k - 1]->rhs_evals && t.evals <= rs[k]->rhs_evals;
    EXPECT_TRUE(bracketed) << row.table;
    // 1e-12: no row gets there.
    EXPECT_TRUE(std::isnan(row.targets[2].evals));
  }
  // Four evaluations per step (plus ARKODE's initial one) for RK4, about 4 for Knoth-Wolke
  // through ARKStep (tools.hpp, stable-step): RK4 reaches 1e-4 with fewer.
  EXPECT_TRUE(res.rows[0].targets[1].cheapest_evals);
  EXPECT_FALSE(res.rows[1].targets[1].cheapest_evals);
  for (const char* f : {"work_precision.csv", "work_precision_summary.csv", "stable_step/stable_step.csv",
                        "reference_history.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream is(out / "work_precision.csv");
  const std::string text((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(",err_hist_y1"), std::string::npos);
}

}  // namespace
}  // namespace dela
