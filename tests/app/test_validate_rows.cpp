// The row kinds of reference.csv (src/app/tool_validate_rows.hpp): their parsing, the refusal of
// bad forms, and their values on a run whose history is known.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "core/plot.hpp"
#include "tool_validate_rows.hpp"
#include "tools.hpp"

namespace {

using namespace dela::tools::rows;

// A run whose history is x = 0.5 + e^{2t} sin(40 t) (t = 0..1 by 1e-3) and E = 3 + t^2.
dela::CaseResult run() {
  dela::CaseResult r;
  r.history.columns = {"t [s]", "point_uz [m]", "E_tot [J]", "E_tot - W_e [J]"};
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 1e-3;
    r.history.add_row({t, 0.5 + std::exp(2 * t) * std::sin(40 * t), 3 + t * t, 0});
  }
  r.summary["sigma"] = 1.5;
  return r;
}

TEST(ValidateRows, ParsesEveryKind) {
  const RowSpec s = parse("sigma", "a.b=1;c.d=2", "w");
  EXPECT_FALSE(s.ratio || s.neutral);
  EXPECT_EQ(s.q.kind, Kind::summary);
  EXPECT_EQ(join(s.a), "a.b=1;c.d=2");
  const RowSpec r = parse("ratio:max_abs:point_uz:0.058", "x.s=corotational; run.t_end=0.06 | x.s=linear;run.t_end=0.06", "w");
  EXPECT_TRUE(r.ratio);
  EXPECT_EQ(r.q.kind, Kind::max_abs);
  EXPECT_EQ(r.q.key, "point_uz");
  EXPECT_DOUBLE_EQ(r.q.t, 0.058);
  EXPECT_EQ(join(r.a), "x.s=corotational;run.t_end=0.06");
  EXPECT_EQ(join(r.b), "x.s=linear;run.t_end=0.06");
  const RowSpec n = parse("neutral_point",
                          "neutral.parameter=w.h; neutral.bracket=0.02:0.03; neutral.history=point_uz;"
                          "neutral.fit=pencil; neutral.settle=0.03; neutral.max_iter=6; c.rho=7",
                          "w");
  EXPECT_TRUE(n.neutral);
  EXPECT_EQ(n.search.parameter, "w.h");
  EXPECT_DOUBLE_EQ(n.search.lo, 0.02);
  EXPECT_DOUBLE_EQ(n.search.hi, 0.03);
  EXPECT_EQ(n.search.fit, "pencil");
  EXPECT_EQ(n.search.max_iter, 6);
  EXPECT_EQ(join(n.search.overrides), "c.rho=7");  // the rest goes to the case
}

TEST(ValidateRows, RefusesBadForms) {
  EXPECT_THROW(parse("max_abs:point_uz", "", "w"), dela::InputError);          // no T
  EXPECT_THROW(parse("mean:point_uz:1", "", "w"), dela::InputError);           // unknown
  EXPECT_THROW(parse("max_abs:point_uz:soon", "", "w"), dela::InputError);     // T not a number
  EXPECT_THROW(parse("ratio:sigma", "a.b=1", "w"), dela::InputError);          // one run only
  EXPECT_THROW(parse("sigma", "a.b=1 | a.b=2", "w"), dela::InputError);        // two runs, no ratio
  EXPECT_THROW(parse("neutral_point", "neutral.parameter=a.b", "w"), dela::InputError);  // no bracket
  EXPECT_THROW(parse("neutral_point", "neutral.parameter=a.b;neutral.bracket=1:2;neutral.history=x;neutral.tol=1", "w"),
               dela::InputError);
}

TEST(ValidateRows, ValuesOnAKnownHistory) {
  const dela::CaseResult r = run();
  std::string why;
  EXPECT_DOUBLE_EQ(value(parse("sigma", "", "w").q, r, "", why), 1.5);
  // max |x| up to T = 0.5: the last peak before 0.5 (sin(40 t) = 1 at t = 5 pi / 80 = 0.3927)
  // or the value near 0.5, whichever is larger; sampled, so to the O((40 dt)^2) of a peak.
  double expect = 0;
  for (int i = 0; i <= 500; ++i) expect = std::max(expect, std::abs(0.5 + std::exp(2e-3 * i) * std::sin(40e-3 * i)));
  EXPECT_DOUBLE_EQ(value(parse("max_abs:point_uz:0.5", "", "w").q, r, "", why), expect);
  EXPECT_NEAR(value(parse("rise:E_tot [:0.5", "", "w").q, r, "", why), 0.25, 1e-12);  // E rises monotonically
  EXPECT_NEAR(value(parse("pencil_sigma:point_uz:0.1", "", "w").q, r, "", why), 2.0, 1e-6);
  EXPECT_TRUE(why.empty()) << why;
  // A history that stops before T gives no number, and says why.
  EXPECT_TRUE(std::isnan(value(parse("max_abs:point_uz:2", "", "w").q, r, "run failed: x", why)));
  EXPECT_NE(why.find("ends at t = 1"), std::string::npos) << why;
  EXPECT_TRUE(std::isnan(value(parse("sigma", "", "w").q, r, "run failed: x", why)));
  EXPECT_EQ(why, "run failed: x");
  EXPECT_TRUE(std::isnan(value(parse("max_abs:probe_uz:0.5", "", "w").q, r, "", why)));
}

// A validation folder DELA_BINARY_DIR/NAME/validation/strip with the two-mode strip case
// (tests/app/neutral_strip.cfg, its runs' own plots off: they cost a Python each) and the given
// reference.csv rows under the header; returns NAME's folder (the --root of the validation).
std::filesystem::path strip_case(const std::string& name, const std::string& rows) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(DELA_BINARY_DIR) / name;
  fs::remove_all(root);
  fs::create_directories(root / "validation/strip");
  fs::copy_file(fs::path(DELA_SOURCE_DIR) / "tests/app/neutral_strip.cfg", root / "validation/strip/strip.cfg");
  std::ofstream(root / "validation/strip/strip.cfg", std::ios::app) << "\n[output]\nplots = false\n";
  std::ofstream(root / "validation/strip/reference.csv")
      << "quantity,case,overrides,published,units,tolerance,tolerance_type,source,citation,reason,status\n" << rows;
  return root;
}

// Every kind through `dela validate` on the strip of tests/app/neutral_strip.cfg, whose growth rate
// and flutter onset have closed forms (tests/app/test_neutral_point.cpp): sigma(290) = 1.682823,
// lambda_F = 279.84663 at mu/M = 0.1. Rows that must pass and one that must fail (a ratio
// against the wrong value), so the test can fail both ways. Sampled every 0.01 (22 samples a
// period): the pencil's SVD grows as the samples cubed.
TEST(ValidateRows, EveryKindThroughValidate) {
  const std::filesystem::path root = strip_case("test_validate_rows",
      "pencil_sigma:W:1.5,strip.cfg,modal_vk.lambda=290;run.output_dt=0.01,1.682823,1/s,1e-3,abs,closed form,test,pencil,\n"
      // the same rate at 290 against 270 (both decay at -g/2 = -2.598 there): one run each
      "ratio:pencil_sigma:W:1.5,strip.cfg,modal_vk.lambda=290;run.output_dt=0.01 | modal_vk.lambda=270;run.output_dt=0.01,-0.647719,-,2e-3,abs,closed form,test,ratio,\n"
      "ratio:max_abs:W:4,strip.cfg,modal_vk.lambda=290 | modal_vk.lambda=270,1,-,1e-3,abs,wrong,test,must fail,known_discrepancy\n"
      "neutral_point,strip.cfg,neutral.parameter=modal_vk.lambda;neutral.bracket=270:290;neutral.history=W;"
      "neutral.settle=1.5;neutral.fit=pencil;neutral.rel_tol=1e-6;run.output_dt=0.01,279.84663,-,1e-3,abs,closed form,test,root,\n");
  const dela::PlotSuppressor no_plots;
  EXPECT_EQ(dela::tools::validate("strip", root, root / "out", false), 0);
  std::ifstream rows(root / "out/rows.csv");
  const std::string text((std::istreambuf_iterator<char>(rows)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("KNOWN"), std::string::npos) << text;
}

// dela validate --resume: a finished run of the same configuration in the output folder is read
// back, not run again. Shown by swapping the histories of two finished runs (a growing and a
// decaying strip): with resume both rows then fail (the swapped files were judged), without it
// both are run again and pass.
TEST(ValidateRows, ResumeReadsBackFinishedRunsOnlyWhenAsked) {
  namespace fs = std::filesystem;
  const fs::path root = strip_case("test_validate_resume",
      "pencil_sigma:W:1.5,strip.cfg,modal_vk.lambda=290;run.output_dt=0.01,1.682823,1/s,1e-3,abs,closed form,test,grows,\n"
      "pencil_sigma:W:1.5,strip.cfg,modal_vk.lambda=270;run.output_dt=0.01,-2.598076,1/s,1e-3,abs,closed form,test,decays,\n");
  const dela::PlotSuppressor no_plots;
  const fs::path out = root / "out";
  ASSERT_EQ(dela::tools::validate("strip", root, out, false), 0);
  const fs::path a = out / "runs/0/history.csv", b = out / "runs/1/history.csv", tmp = root / "swap.csv";
  fs::rename(a, tmp);
  fs::rename(b, a);
  fs::rename(tmp, b);
  EXPECT_EQ(dela::tools::validate("strip", root, out, false, true), 2);
  EXPECT_EQ(dela::tools::validate("strip", root, out, false, false), 0);
}

}  // namespace

