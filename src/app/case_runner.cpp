#include "core/case_runner.hpp"

#include <Eigen/Core>
#include <boost/version.hpp>
#include <chrono>
#include <ctime>
#include <set>
#include <unistd.h>

#include "core/errors.hpp"
#include "core/field_series.hpp"
#include "core/interrupt.hpp"
#include "git_revision.hpp"
#include "core/plot.hpp"
#include "distributed_run.hpp"

namespace dela {

namespace {

using Clock = std::chrono::steady_clock;

std::string analysis_name(const RawConfig& raw) {
  return raw.get("case.analysis").value_or("transient");
}

// Which analysis a raw config names; InputError if unknown.
const AnalysisInfo& find_analysis(const RawConfig& raw) {
  const auto& entries = raw.entries();
  const auto it = entries.find("case.analysis");
  const std::string where = it != entries.end() ? it->second.origin : raw.origin();
  return registry().analysis(analysis_name(raw), where, "case.analysis");
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

JsonObject stats_json(const IntegratorStats& s) {
  JsonObject j;
  j.set("steps", s.steps)
      .set("step_attempts", s.attempts)
      .set("failed_steps", s.failed_steps)
      .set("rhs_evals", s.rhs_evals)
      .set("rhs_evals_implicit", s.rhs_evals_implicit)
      .set("newton_iters", s.newton_iters)
      .set("linear_iters", s.linear_iters)
      .set("jac_evals", s.jac_evals)
      .set("stability_limited_steps", s.stability_limited_steps)
      .set("integrator_wall_s", s.wall_s);
  return j;
}

void write_results(const OutputDir& out, const Config& cfg, const CaseResult& r,
                   const std::vector<std::string>& overrides, const std::string& started) {
  if (!out.enabled()) return;
  out.write("summary.json", summary_json(r.summary).str() + "\n");

  char host[256] = "unknown";
  ::gethostname(host, sizeof host - 1);
  std::string ov;
  for (const auto& o : overrides) ov += (ov.empty() ? "" : " ") + o;
  JsonObject info;
  info.set("status", r.interrupt_signal ? "interrupted" : r.failed ? "failed" : "ok")
      .set("failure", r.failure)
      .set("t_reached", r.t_reached)
      .set("case_file", cfg.raw().origin())
      .set("overrides", ov)
      .set("model", cfg.schema().find("case.model") ? cfg.text("case.model") : "")
      .set("analysis", cfg.text("case.analysis"))
      .set("integrator", r.integrator)
      .set("started_utc", started)
      .set("wall_s", r.wall_s)
      .set("git_revision", DELA_GIT_REVISION)
      .set("compiler", DELA_CXX_COMPILER)
      .set("build_type", DELA_BUILD_TYPE)
      .set("libraries", registry().integrators().versions + ", Eigen " +
                            std::to_string(EIGEN_WORLD_VERSION) + "." +
                            std::to_string(EIGEN_MAJOR_VERSION) + "." +
                            std::to_string(EIGEN_MINOR_VERSION) + ", Boost " +
                            BOOST_LIB_VERSION)
      .set("host", std::string(host))
      .set("integrator_stats", stats_json(r.stats));
  out.write("run_info.json", info.str() + "\n");
}

// A finished run of the same resolved configuration in `dir` (resumed sweeps), read back.
std::optional<CaseResult> finished_run(const std::filesystem::path& dir, const Config& cfg) {
  namespace fs = std::filesystem;
  if (!fs::exists(dir / "case_used.cfg") || !fs::exists(dir / "summary.json") ||
      !fs::exists(dir / "run_info.json"))
    return std::nullopt;
  if (read_file(dir / "case_used.cfg") != cfg.resolved_ini()) return std::nullopt;
  if (read_file(dir / "run_info.json").find("\"status\": \"ok\"") == std::string::npos)
    return std::nullopt;
  CaseResult r;
  r.summary = read_summary_json(dir / "summary.json");
  if (fs::exists(dir / "history.csv")) r.history = read_table_csv(dir / "history.csv");
  r.output_dir = dir;
  return r;
}

// The checkpoint an interrupted run of the same physics left in `dir`, or "" (start afresh).
std::filesystem::path resumable_checkpoint(const std::filesystem::path& dir, const Config& cfg,
                                           const Model* model) {
  if (!model) return {};
  const auto file = checkpoint_piece(dir / "checkpoint.bin", *model);  // a rank's own piece
  if (!std::filesystem::exists(file)) return {};
  try {
    const Checkpoint c = Checkpoint::load(file, *model);
    check_restart(c, cfg, TransientOptions::from(cfg), file.string());
    return file;
  } catch (const InputError&) {
    return {};  // another configuration's checkpoint: the run starts from its initial state
  }
}

constexpr std::size_t kMaxTitle = 200;  // characters; a title is a plot heading, not a file

// Cross-field checks of every module, run even if an earlier one failed so that all problems
// are reported together; builds the model into ctx.prebuilt_model on the way.
std::vector<std::string> check_case(const Config& cfg, const AnalysisInfo& analysis,
                                    const RunOptions& options, AnalysisContext& ctx) {
  std::vector<std::string> problems;
  auto check = [&](const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      problems.push_back(e.what());
    }
  };
  if (cfg.text("case.title").size() > kMaxTitle)
    problems.push_back(cfg.origin("case.title") + ": case.title: " +
                       std::to_string(cfg.text("case.title").size()) + " characters (at most " +
                       std::to_string(kMaxTitle) + "); a title is one line of a plot heading");
  if (analysis.uses_model) check([&] { ctx.prebuilt_model = ctx.make_model(); });
  if (analysis.uses_integrator) {
    check([&] { (void)ctx.make_integrator(); });
    check([&] { (void)TransientOptions::from(cfg); });
  }
  if (analysis.validate) check([&] { analysis.validate(cfg); });
  if (!options.restart_file.empty()) {
    if (!analysis.uses_integrator)
      problems.push_back("command line: --restart: analysis '" + analysis.name +
                         "' does not integrate in time, so there is nothing to resume; run it "
                         "without --restart");
    else if (ctx.prebuilt_model)
      check([&] {
        const Checkpoint c = Checkpoint::load(options.restart_file, *ctx.prebuilt_model);
        check_restart(c, cfg, TransientOptions::from(cfg), options.restart_file.string());
      });
  }
  return problems;
}

CaseResult run_raw(RawConfig raw, const std::vector<std::string>& overrides,
                   const RunOptions& given) {
  const auto wall0 = Clock::now();
  const std::string started = utc_now();
  (void)output_rank();  // an MPI launch starts MPI here: rank 0 alone prints from now on
  raw.apply_overrides(overrides);
  const Config cfg = load_case(raw);
  const AnalysisInfo& analysis = find_analysis(raw);
  RunOptions options = given;  // an MPI launch restarts each rank from its own piece
  options.restart_file = rank_restart_file(given.restart_file);

  // Everything that can reject the input runs before anything is written.
  CaseResult result;
  const OutputDir none;
  AnalysisContext ctx{cfg, registry(), none, options, result, {}, {}};
  std::vector<std::string> problems = check_case(cfg, analysis, options, ctx);
  for (auto& p : distributed_run_problems(cfg, analysis, options, ctx.prebuilt_model.get())) problems.push_back(p);
  on_all_ranks([&] {  // a piece that fails to load on one rank stops all of them
    if (!problems.empty()) throw InputError(problems);
  });
  // Last, as it may create the (empty) output folder; an MPI launch writes from rank 0 only.
  on_all_ranks([&] {
    if (output_rank() && !options.output_dir.empty()) check_output_dir(options.output_dir);
  });
  RunOptions run_options = options;
  if (options.resume && !options.output_dir.empty()) {
    if (std::optional<CaseResult> done = finished_run(options.output_dir, cfg)) return *done;
    run_options.restart_file = resumable_checkpoint(options.output_dir, cfg, ctx.prebuilt_model.get());
    if (!on_every_rank(!run_options.restart_file.empty())) run_options.restart_file.clear();
  }

  // `raw` already holds this run's overrides; a sub-case adds its own on top. An interrupted
  // sub-case stops its parent too.
  ctx.subcase = [raw](const std::vector<std::string>& extra, const RunOptions& sub) {
    CaseResult r = run_raw(raw, extra, sub);
    if (r.interrupt_signal) throw Interrupted(r.interrupt_signal, r.t_reached);
    return r;
  };

  // Results are staged and moved into the output folder at the end (OutputDir): a check that
  // fails inside the analysis (InputError) leaves the folder as it was.
  const OutputDir out(output_rank() ? options.output_dir : std::filesystem::path{});
  AnalysisContext run_ctx{cfg, registry(), out, run_options, result, ctx.subcase,
                          std::move(ctx.prebuilt_model)};
  result.output_dir = options.output_dir;
  const PlotSuppressor no_plots(!cfg.flag("output.plots"));
  out.write("case_used.cfg", cfg.resolved_ini());
  try {
    analysis.run(run_ctx);
    throw_if_interrupted(result.t_reached);  // an analysis that does not integrate
  } catch (const SolverError& e) {
    result.failed = true;
    result.failure = e.what();
    result.t_reached = e.t_reached();
  } catch (const Interrupted& e) {
    result.failed = true;
    result.interrupt_signal = e.signal();
    result.failure = std::string("interrupted by ") + signal_name(e.signal());
    result.t_reached = std::max(result.t_reached, e.t_reached());
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  write_results(out, cfg, result, overrides, started);
  out.commit();
  return result;
}

// --- The built-in transient analysis ----------------------------------------------------

void run_transient(AnalysisContext& ctx) {
  auto model = ctx.make_model();
  const TransientOptions opt = TransientOptions::from(ctx.cfg);
  FieldSeries fields(ctx.out, opt.t0, opt.fields_dt);
  const TransientResult r =
      ctx.transient(*model, [&](double t, std::span<const double> y) { fields.observe(*model, t, y); });
  if (!r.y.empty()) fields.final(*model, r.t_reached, r.y);  // the last good state after a failure
  if (fields.frames() > 0) {
    ctx.result.summary["field_frames"] = double(fields.frames());
    ctx.result.summary.declare("field_frames", SummaryKind::counter);
  }
  if (!r.failed) {
    model->summarize(r.t_reached, r.y, ctx.result.summary);
    model->summarize_history(r.history, ctx.result.summary);
  }
  ctx.result.summary["steps"] = static_cast<double>(r.stats.steps);
  ctx.result.summary["rhs_evals"] = static_cast<double>(r.stats.rhs_evals + r.stats.rhs_evals_implicit);
  ctx.result.summary.declare({"steps", "rhs_evals"}, SummaryKind::counter);
  if (ctx.out.enabled() && r.history.columns.size() > 1 && r.history.rows.size() > 1) {
    PlotSpec spec;
    spec.title = ctx.cfg.text("case.title");
    spec.xlabel = r.history.columns[0];
    const auto t = r.history.column(0);
    for (std::size_t j = 1; j < std::min<std::size_t>(r.history.columns.size(), 5); ++j)
      spec.series.push_back({r.history.columns[j], t, r.history.column(j), "-"});
    plot_png(ctx.out.file("history.png"), spec);
  }
}

}  // namespace

void register_builtin_analyses(Registry& r) {
  r.add_analysis({"transient",
                  "integrate the model over [run] t0..t_end; history.csv of its diagnostics, "
                  "summary of its final-state scalars",
                  true, true, {}, run_transient});
}

Config load_case(const RawConfig& raw) { return Config(raw, case_schema(raw)); }

Schema case_schema(const RawConfig& raw) {
  const Registry& reg = registry();
  const AnalysisInfo& analysis = find_analysis(raw);
  Schema schema;
  auto sec = schema.section("case", "what to run");
  sec.choice("analysis", "transient", reg.analysis_names(),
             "analysis to perform (see `dela help`)")
      .text("title", "", "free text, shown in plots and reports");
  schema.section("output", "what a run writes besides its CSV/JSON results")
      .flag("plots", true,
            "draw PNG plots with matplotlib (about one CPU-second each); results never depend on "
            "them, and `dela --no-plots` turns them off for a whole command");
  // A case file may carry the sections of every analysis of its modules (the analysis's and
  // the model's), so `--case.analysis=...` switches analysis on the same file (issue 9).
  std::set<std::string> modules = {analysis.module};
  if (analysis.uses_model) {
    sec.required(OptionKind::choice, "model", "physical model (see `dela help`)", Range::any(),
                 reg.model_names());
    if (const auto name = raw.get("case.model")) {
      // An unknown model is reported alone: the keys of its sections would all look unknown.
      const ModelInfo& model = reg.model(*name, raw.entries().at("case.model").origin, "case.model");
      if (model.declare) model.declare(schema);
      modules.insert(model.module);
    }
  }
  std::vector<const AnalysisInfo*> declared = {&analysis};
  for (const auto& [name, a] : reg.analyses())
    if (&a != &analysis && a.module != "core" && modules.count(a.module)) declared.push_back(&a);
  bool integrates = false;
  for (const AnalysisInfo* a : declared) integrates = integrates || a->uses_integrator;
  if (integrates) {
    reg.integrators().declare(schema);
    TransientOptions::declare(schema);
  }
  for (const AnalysisInfo* a : declared)
    if (a->declare) a->declare(schema);
  return schema;
}

CaseResult run_case(const std::filesystem::path& case_file, const std::vector<std::string>& overrides,
                    const RunOptions& options) {
  return run_raw(RawConfig::from_file(case_file), overrides, options);
}

CaseResult run_case_text(const std::string& text, const std::string& origin,
                         const std::vector<std::string>& overrides, const RunOptions& options) {
  return run_raw(RawConfig::from_text(text, origin), overrides, options);
}

}  // namespace dela
