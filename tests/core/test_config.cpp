// Configuration: unknown keys with suggestions, types, enums, ranges, collected errors,
// overrides that win, the resolved file.
#include <sstream>

#include <gtest/gtest.h>

#include "core/case_runner.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/transient.hpp"

namespace dela {
namespace {

Schema demo_schema() {
  Schema s;
  s.section("plate", "demo")
      .real("thickness", 0.01, "plate thickness [m]", Range::positive())
      .real("nu", 0.3, "Poisson ratio", Range::open(-1.0, 0.5))
      .integer("modes", 4, "number of modes", Range::at_least(1))
      .choice("edges", "simply_supported", {"simply_supported", "clamped"}, "edge condition")
      .flag("cavity", false, "air cavity behind the plate")
      .reals("lambdas", "100, 200", "sweep values", Range::non_negative());
  return s;
}

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    RawConfig raw = RawConfig::from_text(text, "demo.cfg");
    raw.apply_overrides(overrides);
    Config c(raw, demo_schema());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsAndTypedValues) {
  Config c(RawConfig::from_text("[plate]\nmodes = 6\nedges = clamped\ncavity = yes\n", "demo.cfg"),
           demo_schema());
  EXPECT_EQ(c.integer("plate.modes"), 6);
  EXPECT_EQ(c.text("plate.edges"), "clamped");
  EXPECT_TRUE(c.flag("plate.cavity"));
  EXPECT_DOUBLE_EQ(c.real("plate.nu"), 0.3);
  EXPECT_EQ(c.reals("plate.lambdas"), (std::vector<double>{100, 200}));
  EXPECT_TRUE(c.given("plate.modes"));
  EXPECT_FALSE(c.given("plate.nu"));
}

TEST(Config, UnknownKeySuggestsClosest) {
  const std::string e = error_of("[plate]\nthickeness = 0.1\n");
  EXPECT_NE(e.find("demo.cfg: plate.thickeness: unknown key; did you mean 'plate.thickness'?"),
            std::string::npos) << e;
}

TEST(Config, WrongTypeNamesKeyAndAllowedValues) {
  const std::string e = error_of("[plate]\nmodes = four\n");
  EXPECT_NE(e.find("demo.cfg: plate.modes: invalid value 'four'; expected an integer in [1, inf]"),
            std::string::npos) << e;
}

TEST(Config, RangeIsChecked) {
  const std::string e = error_of("[plate]\nnu = 0.5\n");
  EXPECT_NE(e.find("plate.nu"), std::string::npos);
  EXPECT_NE(e.find("(-1, 0.5)"), std::string::npos) << e;
}

TEST(Config, EnumListsChoicesAndSuggests) {
  const std::string e = error_of("[plate]\nedges = clampd\n");
  EXPECT_NE(e.find("one of {simply_supported, clamped}; did you mean 'clamped'?"), std::string::npos) << e;
}

TEST(Config, AllErrorsReportedTogetherOneLineEach) {
  const std::string e = error_of("[plate]\nnu = 2\nmodes = 0\nfoo = 1\n");
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 2) << e;  // three lines
  EXPECT_NE(e.find("plate.nu"), std::string::npos);
  EXPECT_NE(e.find("plate.modes"), std::string::npos);
  EXPECT_NE(e.find("plate.foo"), std::string::npos);
}

TEST(Config, OverridesWinAndAreNamedAsCommandLine) {
  Config c(
      [] {
        RawConfig r = RawConfig::from_text("[plate]\nmodes = 6\n", "demo.cfg");
        r.apply_overrides({"--plate.modes=8"});
        return r;
      }(),
      demo_schema());
  EXPECT_EQ(c.integer("plate.modes"), 8);
  EXPECT_EQ(c.origin("plate.modes"), "command line");
  const std::string e = error_of("[plate]\n", {"plate.modes=-1"});
  EXPECT_NE(e.find("command line: plate.modes"), std::string::npos) << e;
}

TEST(Config, ResolvedIniHoldsEveryOptionAndReadsBack) {
  Config c(RawConfig::from_text("[plate]\nmodes = 6   # inline comment\n", "demo.cfg"), demo_schema());
  EXPECT_EQ(c.integer("plate.modes"), 6);
  const std::string ini = c.resolved_ini();
  const Schema schema = demo_schema();
  for (const auto& o : schema.options())
    EXPECT_NE(ini.find(o.key.substr(6) + " = "), std::string::npos) << o.key;
  Config again(RawConfig::from_text(ini, "case_used.cfg"), demo_schema());
  EXPECT_EQ(again.integer("plate.modes"), 6);
  EXPECT_EQ(again.text("plate.edges"), "simply_supported");
}

TEST(Config, MissingFileAndBadSyntax) {
  try {
    RawConfig::from_file("/nonexistent/case.cfg");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/case.cfg"), std::string::npos);
  }
  EXPECT_THROW(RawConfig::from_text("modes = 3\n", "x.cfg"), InputError);  // no section
  EXPECT_THROW(RawConfig::from_text("[plate]\nmodes = 3\nmodes = 4\n", "x.cfg"), InputError);
}

TEST(Config, RunCaseRejectsUnknownModelTableAndCrossFieldErrors) {
  auto msg = [](const std::string& text, std::vector<std::string> ov = {}) -> std::string {
    try {
      run_case_text(text, "case.cfg", ov, {});
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string base = "[case]\nmodel = verification_ode\n[integrator]\ndt = 0.1\n";
  EXPECT_NE(msg("[case]\nmodel = verification_od\n").find("did you mean 'verification_ode'"), std::string::npos);
  const std::string t = msg(base, {"integrator.table=ARKODE_DORMAND_PRINCE"});
  EXPECT_NE(t.find("integrator.table: unknown explicit table 'ARKODE_DORMAND_PRINCE'"), std::string::npos) << t;
  EXPECT_NE(t.find("did you mean 'ARKODE_DORMAND_PRINCE_7_4_5'"), std::string::npos) << t;
  EXPECT_NE(msg(base, {"run.t_end=-1"}).find("run.t_end: must be greater than run.t0"), std::string::npos);
  EXPECT_NE(msg(base, {"integrator.method=multistage", "integrator.dt=0"}).find("integrator.dt"), std::string::npos);
  EXPECT_NE(msg(base, {"integrator.table=user", "integrator.butcher_b=0.5,0.5", "integrator.butcher_c=0"})
                .find("integrator.butcher_c: needs 2 entries"),
            std::string::npos);
}

TEST(Config, CrossFieldErrorsOfAllModulesReportedTogether) {
  try {
    run_case_text("[case]\nmodel = verification_ode\n", "case.cfg",
                  {"integrator.method=cvode-bdf", "integrator.dt=0.1", "run.t_end=-1"}, {});
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("integrator.dt: CVODE is adaptive only"), std::string::npos) << m;
    EXPECT_NE(m.find("\ncommand line: run.t_end: must be greater than run.t0"), std::string::npos) << m;
  }
}

TEST(Config, UserButcherTableRuns) {
  // Heun's method entered by hand equals ARKODE_HEUN_EULER_2_1_2 at a fixed step.
  const std::string base = "[case]\nmodel = verification_ode\n[run]\nprogress_s = 0\n[integrator]\ndt = 0.1\n";
  const auto u = run_case_text(base, "c", {"integrator.table=user", "integrator.butcher_A=0,0,1,0",
                                           "integrator.butcher_b=0.5,0.5", "integrator.butcher_c=0,1",
                                           "integrator.butcher_order=2"}, {});
  const auto h = run_case_text(base, "c", {"integrator.table=ARKODE_HEUN_EULER_2_1_2"}, {});
  EXPECT_NEAR(u.final_state[0], h.final_state[0], 1e-14);
  EXPECT_NEAR(u.final_state[1], h.final_state[1], 1e-14);
}


// A checkpoint written before an option existed, or with another thread count, restarts; one
// whose physics differs in a real value is refused naming it.
TEST(Restart, OptionsAddedLaterAtTheirDefaultAndThreadCountsAreNotADifference) {
  Schema s = demo_schema();
  s.section("solver", "demo").integer("threads", 1, "worker threads", Range::non_negative());
  TransientOptions::declare(s);
  const Config cfg(RawConfig::from_text("[plate]\nmodes = 6\n[solver]\nthreads = 2\n", "demo.cfg"), s);
  const TransientOptions opt = TransientOptions::from(cfg);
  EXPECT_EQ(physics_fingerprint(cfg).find("threads"), std::string::npos);

  Checkpoint c;
  c.t = 0.5 * (opt.t0 + opt.t_end);
  const std::string mine = physics_fingerprint(cfg);
  // An older dela: no plate.cavity line (its default, false, here) and a thread count.
  std::string older;
  std::istringstream is(mine);
  for (std::string line; std::getline(is, line);)
    if (line.rfind("plate.cavity", 0) != 0) older += line + "\n";
  c.physics = older + "solver.threads = 3\n";
  EXPECT_NO_THROW(check_restart(c, cfg, opt, "c.bin"));

  // The same missing key is a difference when the case sets it away from its default.
  const Config cavity(RawConfig::from_text("[plate]\nmodes = 6\ncavity = yes\n", "demo.cfg"), s);
  try {
    check_restart(c, cavity, opt, "c.bin");
    ADD_FAILURE() << "a non-default value absent from the checkpoint was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plate.cavity = (absent) in the checkpoint, true here"),
              std::string::npos) << e.what();
  }
  c.physics = older;  // and a changed value is always one
  const Config modes(RawConfig::from_text("[plate]\nmodes = 7\n", "demo.cfg"), s);
  EXPECT_THROW(check_restart(c, modes, opt, "c.bin"), InputError);
}

}  // namespace
}  // namespace dela
