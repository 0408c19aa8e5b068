// Issue 12 fixes that need more than one command or a crafted file: checkpoints from another
// case, crafted checkpoint headers, restart times, checkpoints that must not change the answer,
// SIGINT/SIGTERM, progress without output rows, a model typo reported alone, a huge title,
// quoted '#' in values.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "cli_spawn.hpp"
#include "core/case_runner.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/transient.hpp"

namespace {

namespace fs = std::filesystem;
using dela::testing::run_dela;

fs::path tmp() { return fs::temp_directory_path() / ("dela_hard_" + dela::testing::test_id()); }

const std::string kOde = std::string(DELA_SOURCE_DIR) + "/input/verification_ode_nonlinear.cfg";

fs::path fresh(const std::string& name) {
  const fs::path p = tmp() / name;
  fs::remove_all(p);
  return p;
}

std::vector<std::string> dir_entries(const fs::path& d) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(d)) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

// Item 7: a checkpoint carries the physics; another case's is refused naming what differs.
TEST(Restart, CheckpointOfAnotherCaseIsRefusedNamingTheDifference) {
  const fs::path a = fresh("a"), b = fresh("b");
  auto r = run_dela({"run", kOde, "--output", a.string(), "--no-plots", "--quiet",
                     "--run.checkpoint_dt=0.5", "--verification_ode.sigma=0.5"},
                    tmp() / "run_a");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(a / "checkpoint.bin"));
  fs::create_directories(b);
  r = run_dela({"run", kOde, "--output", b.string(), "--no-plots", "--restart",
                (a / "checkpoint.bin").string(), "--verification_ode.sigma=0.8"},
               tmp() / "run_b");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("checkpoint was written by another case: verification_ode.sigma = 0.5 in "
                       "the checkpoint, 0.80000000000000004 here"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(dir_entries(b).empty());
  // The same case resumes; a changed integrator or output interval is not physics.
  r = run_dela({"run", kOde, "--output", b.string(), "--no-plots", "--restart",
                (a / "checkpoint.bin").string(), "--verification_ode.sigma=0.5",
                "--run.output_dt=0.2"},
               tmp() / "run_c");
  EXPECT_EQ(r.code, 0) << r.err;
}

// Item 5 (restart part) and item 11: restart time checks and crafted headers, before writing.
TEST(Restart, TimeChecksAndCraftedHeadersAreInputErrors) {
  const fs::path a = fresh("a");
  auto r = run_dela({"run", kOde, "--output", a.string(), "--no-plots", "--quiet",
                     "--run.checkpoint_dt=1.5"},
                    tmp() / "run_a");
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path ck = a / "checkpoint.bin";
  const fs::path b = fresh("b");
  fs::create_directories(b);
  r = run_dela({"run", kOde, "--output", b.string(), "--restart", ck.string(), "--run.t_end=1"},
               tmp() / "run_b");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("run.t_end: checkpoint time 1.5 is not before t_end = 1"), std::string::npos)
      << r.err;
  EXPECT_TRUE(dir_entries(b).empty());

  // nrow = 2^40 in an otherwise valid checkpoint: refused at once, nothing allocated.
  std::string bytes = dela::read_file(ck);
  const dela::Checkpoint c = dela::Checkpoint::parse(bytes, "ck", 2);
  const std::size_t nrow_at = 8 + 16 + 8 + 2 * 8 + 8 + [&] {
    std::size_t s = 0;
    for (const auto& col : c.history.columns) s += 8 + col.size();
    return s;
  }();
  std::uint64_t nrow = 0;
  std::memcpy(&nrow, bytes.data() + nrow_at, 8);
  ASSERT_EQ(nrow, c.history.rows.size());
  nrow = std::uint64_t(1) << 40;
  std::memcpy(bytes.data() + nrow_at, &nrow, 8);
  const fs::path crafted = tmp() / "crafted.bin";
  dela::write_file_atomic(crafted, bytes);
  const auto t0 = std::chrono::steady_clock::now();
  r = run_dela({"run", kOde, "--output", b.string(), "--restart", crafted.string()}, tmp() / "run_c");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("truncated or corrupt checkpoint file (row count beyond the end)"),
            std::string::npos)
      << r.err;
  // Every truncation of a valid checkpoint is refused as an input error.
  const std::string good = dela::read_file(ck);
  for (std::size_t n = 0; n < good.size(); n += 7)
    EXPECT_THROW((void)dela::Checkpoint::parse(good.substr(0, n), "ck", 2), dela::InputError) << n;
}

// A version-3 checkpoint (the statistics without stability_limited_steps) is still read, with
// the same state and statistics; the version-4 one round-trips its new counter.
TEST(Restart, ReadsVersion3Checkpoints) {
  const fs::path a = fresh("a");
  const auto r = run_dela({"run", kOde, "--output", a.string(), "--no-plots", "--quiet", "--run.checkpoint_dt=1.5"},
                          tmp() / "run_a");
  ASSERT_EQ(r.code, 0) << r.err;
  std::string v4 = dela::read_file(a / "checkpoint.bin");
  dela::Checkpoint c = dela::Checkpoint::parse(v4, "ck", 2);
  ASSERT_GT(c.stats.steps, 0);
  c.stats.stability_limited_steps = 17;
  c.save(tmp() / "v4.bin");
  EXPECT_EQ(dela::Checkpoint::parse(dela::read_file(tmp() / "v4.bin"), "ck", 2).stats.stability_limited_steps, 17);
  // Version 3: magic ...P3 and no counter after wall_s (the 8 bytes before physics and layout).
  std::string v3 = v4;
  v3[7] = '3';
  const std::size_t tail = 8 + c.physics.size() + 8 + c.layout.size();
  v3.erase(v3.size() - tail - 8, 8);
  const dela::Checkpoint old = dela::Checkpoint::parse(v3, "ck", 2);
  EXPECT_EQ(old.y, c.y);
  EXPECT_EQ(old.t, c.t);
  EXPECT_EQ(old.stats.steps, c.stats.steps);
  EXPECT_EQ(old.stats.rhs_evals, c.stats.rhs_evals);
  EXPECT_EQ(old.stats.wall_s, c.stats.wall_s);
  EXPECT_EQ(old.stats.stability_limited_steps, 0);
  EXPECT_EQ(old.physics, c.physics);
  // The version-3 bytes under the version-4 magic are one counter short: refused.
  std::string wrong = v3;
  wrong[7] = '4';
  EXPECT_THROW((void)dela::Checkpoint::parse(wrong, "ck", 2), dela::InputError);
}

// Item 8: checkpoints do not change the step sequence of a fixed-step run, and keep an
// adaptive one within its tolerance.
TEST(Checkpoints, DoNotChangeTheAnswer) {
  auto run = [&](const std::vector<std::string>& ov) {
    dela::RunOptions o;
    o.output_dir = fresh("out");
    o.progress = false;
    return dela::run_case(kOde, ov, o);
  };
  const auto plain = run({"output.plots=false"});
  const auto ck = run({"output.plots=false", "run.checkpoint_dt=0.07"});
  EXPECT_EQ(plain.summary.at("steps"), 40.0);
  EXPECT_EQ(ck.summary.at("steps"), plain.summary.at("steps"));
  EXPECT_NEAR(ck.summary.at("l2_error"), plain.summary.at("l2_error"),
              1e-12 * plain.summary.at("l2_error") + 1e-15);
  const auto ad = run({"output.plots=false", "integrator.dt=0", "integrator.rtol=1e-8",
                       "integrator.atol=1e-10"});
  const auto ad_ck = run({"output.plots=false", "integrator.dt=0", "integrator.rtol=1e-8",
                          "integrator.atol=1e-10", "run.checkpoint_dt=0.07"});
  // Tolerance-proportional: both errors are of the order of rtol.
  EXPECT_LT(ad.summary.at("l2_error"), 1e-7);
  EXPECT_LT(ad_ck.summary.at("l2_error"), 1e-7);
}

// Item 10: SIGINT/SIGTERM stop at the next step; everything written is complete; 128 + signal.
TEST(Signals, StopCleanlyWriteWhatExistsAndExit128PlusSignal) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path out = fresh("out" + std::to_string(sig));
    const pid_t pid = dela::testing::spawn_dela(
        {"run", kOde, "--output", out.string(), "--no-plots", "--run.t_end=1e6",
         "--integrator.dt=1e-4", "--run.output_dt=10", "--run.progress_s=0"},
        tmp() / ("run" + std::to_string(sig)));
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    kill(pid, sig);
    const int code = dela::testing::wait_code(pid);
    EXPECT_EQ(code, 128 + sig);
    const std::string err = dela::read_file(tmp() / ("run" + std::to_string(sig)) / "stderr");
    EXPECT_NE(err.find(std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM")),
              std::string::npos)
        << err;
    EXPECT_NE(err.find("what was computed is written to " + out.string()), std::string::npos) << err;
    EXPECT_EQ(dir_entries(out),
              (std::vector<std::string>{"case_used.cfg", "history.csv", "run_info.json",
                                        "summary.json"}));
    EXPECT_NE(dela::read_file(out / "run_info.json").find("\"status\": \"interrupted\""),
              std::string::npos);
    const std::string summary = dela::read_file(out / "summary.json");
    EXPECT_EQ(summary.back(), '\n');
    EXPECT_NE(summary.find("t_reached"), std::string::npos);
    const std::string hist = dela::read_file(out / "history.csv");
    EXPECT_EQ(hist.back(), '\n');
  }
}

// Item 9: progress shows for a run without output rows (one advance to t_end).
TEST(Progress, ShownWithoutOutputRows) {
  const auto r = run_dela({"run", kOde, "--output", fresh("out").string(), "--no-plots",
                           "--run.progress_s=1e-9", "--run.output_dt=0"},
                          tmp() / "run");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("[dela] step "), std::string::npos) << r.err;
}

// Item 17: a model typo is the only line; item 18: a huge title is refused.
TEST(Messages, ModelTypoAloneAndHugeTitleRefused) {
  const std::string lco = std::string(DELA_SOURCE_DIR) + "/input/modal_vk_lco_square.cfg";
  auto r = run_dela({"run", lco, "--output", fresh("o1").string(), "--case.model=modal_vkk"},
                    tmp() / "r1");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("did you mean 'modal_vk'?"), std::string::npos) << r.err;

  const fs::path big = tmp() / "big_title.cfg";
  fs::create_directories(tmp());
  std::ofstream(big) << "[case]\nmodel = verification_ode\ntitle = " << std::string(2000000, 'x')
                     << "\n[integrator]\ndt = 0.1\n";
  const auto t0 = std::chrono::steady_clock::now();
  r = run_dela({"run", big.string(), "--output", fresh("o2").string()}, tmp() / "r2");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("case.title: 2000000 characters (at most 200)"), std::string::npos)
      << r.err.substr(0, 300);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
}

// Item 4: '#' survives in quoted values, and case_used.cfg quotes free text so that the
// round trip keeps it.
TEST(CaseFile, QuotedHashIsKeptAndRoundTrips) {
  const std::string text =
      "[case]\nmodel = verification_ode\ntitle = \"run #3 of 5\"   # a comment\n"
      "[integrator]\ndt = 0.1   # seconds\n";
  const dela::Config c = dela::load_case(dela::RawConfig::from_text(text, "t.cfg"));
  EXPECT_EQ(c.text("case.title"), "run #3 of 5");
  EXPECT_DOUBLE_EQ(c.real("integrator.dt"), 0.1);
  const dela::Config again =
      dela::load_case(dela::RawConfig::from_text(c.resolved_ini(), "case_used.cfg"));
  EXPECT_EQ(again.text("case.title"), "run #3 of 5");
  EXPECT_THROW((void)dela::RawConfig::from_text("[case]\ntitle = \"open\n", "t.cfg"),
               dela::InputError);
  EXPECT_THROW((void)dela::RawConfig::from_text("[case]\ntitle = \"a\" b\n", "t.cfg"),
               dela::InputError);
  try {
    (void)dela::RawConfig::from_text("[case]\nmodel = x\njunk line\n", "t.cfg");
    ADD_FAILURE();
  } catch (const dela::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.cfg:3: (syntax)"), std::string::npos) << e.what();
  }
}

// Item 2: the checked accessor refuses values outside the module's type.
TEST(Config, IntegerAsRefusesValuesOutsideTheType) {
  dela::Schema s;
  s.section("m", "demo").integer("n", 1, "count", dela::Range::at_least(1));
  const dela::Config big(dela::RawConfig::from_text("[m]\nn = 4294967297\n", "d.cfg"), s);
  EXPECT_EQ(big.integer("m.n"), 4294967297L);
  try {
    (void)big.integer_as<int>("m.n");
    ADD_FAILURE();
  } catch (const dela::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("d.cfg: m.n: invalid value '4294967297'; this option "
                                         "holds integers in [-2147483648, 2147483647]"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(big.integer_as<long>("m.n"), 4294967297L);
  const dela::Config ok(dela::RawConfig::from_text("[m]\nn = 7\n", "d.cfg"), s);
  EXPECT_EQ(ok.integer_as<int>("m.n"), 7);
  EXPECT_EQ(ok.integer_as<unsigned char>("m.n"), 7);
}

}  // namespace
