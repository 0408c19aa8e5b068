// build/bin/dela — the command-line layer over run_case and the research tools.
//
//   dela run CASE.cfg [--output DIR] [--restart FILE] [--quiet] [--section.key=value ...]
//   dela help [CASE.cfg]
//   dela tables
//   dela compare-integrators CASE.cfg --tables A,B,... (--dt LIST | --rtol LIST)
//                            [--reference "k=v;k=v"] [--reuse-reference] [--max-wall S]
//                            [--quantity q1,q2] [--history COL,...] [--atol-ratio R] [--output DIR]
//                            [--section.key=value ...]
//   dela convergence CASE.cfg --param KEY --values v1,v2,... [--quantity q1,q2]
//                    [--output DIR] [--section.key=value ...]
//   dela stable-step CASE.cfg --tables A,B,... [--steps N] [--growth G] [--rel-tol R]
//                    [--dt-start H] [--output DIR] [--section.key=value ...]
//   dela spectrum CASE.cfg [--restart FILE] [--part whole|explicit] [--krylov M] [--restarts K]
//                 [--count N] [--tables A,B,...] [--output DIR] [--section.key=value ...]
//   dela work-precision CASE.cfg --tables A,B,...[@key=value] [--levels N] [--refine R]
//                       [--history COL,...] [--quantity q,...] [--targets E,...] [--stable-steps N]
//                       [--reference "k=v;k=v"] [--reuse-reference] [--max-wall S]
//                       [--output DIR] [--section.key=value ...]
//   dela neutral-point CASE.cfg --parameter section.key --bracket LO,HI --history COL
//                      [--cycles N] [--settle T] [--rel-tol R] [--max-iter N] [--fit extrema|pencil]
//                      [--order N] [--output DIR]
//                      [--section.key=value ...]
//   dela validate [NAME|all] [--slow] [--resume] [--output DIR] [--root DIR]
//   dela regression [NAME|all] [--update] [--root DIR]
//
// Exit codes: 0 success; 1 bad input (nothing written; also an output folder that cannot be
// written, or a case too large for memory); 2 solver failure (what was computed is written),
// failed validation/regression rows, or an internal error (a bug: the message says so);
// 128 + signal after SIGINT/SIGTERM (what was computed is written). Nothing else.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <iostream>
#include <functional>
#include <map>
#include <set>

#include "core/case_runner.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/plot.hpp"
#include "tools.hpp"

namespace {

using namespace dela;

constexpr const char* kUsage =
    "usage:\n"
    "  dela run CASE.cfg [--output DIR] [--restart FILE] [--quiet] [--help] [--section.key=value ...]\n"
    "  dela help [CASE.cfg]           options of the modules a case uses (all without CASE)\n"
    "  dela tables                    Butcher tables with order and stage count\n"
    "  dela compare-integrators CASE.cfg --tables A,B,... (--dt LIST | --rtol LIST)\n"
    "       [--reference \"section.key=v;...\"] [--reuse-reference] [--max-wall SECONDS]\n"
    "       [--quantity q,...] [--history COL,...] [--atol-ratio R] [--output DIR] [--section.key=value ...]\n"
    "  dela convergence CASE.cfg --param section.key --values v1,v2,... [--quantity q,...]\n"
    "       [--output DIR] [--section.key=value ...]\n"
    "  dela stable-step CASE.cfg --tables A,B,...[@key=value] [--steps N] [--growth G]\n"
    "       [--rel-tol R] [--dt-start H] [--output DIR] [--section.key=value ...]\n"
    "  dela spectrum CASE.cfg [--restart FILE] [--part whole|explicit] [--krylov M] [--restarts K]\n"
    "       [--count N] [--tables A,B,...] [--output DIR] [--section.key=value ...]\n"
    "  dela work-precision CASE.cfg --tables A,B,...[@key=value] [--levels N] [--refine R]\n"
    "       [--history COL,...] [--quantity q,...] [--targets E,...] [--stable-steps N]\n"
    "       [--reference \"section.key=v;...\"] [--reuse-reference] [--max-wall SECONDS]\n"
    "       [--output DIR] [--section.key=value ...]\n"
    "  dela neutral-point CASE.cfg --parameter section.key --bracket LO,HI --history COL\n"
    "       [--cycles N] [--settle T] [--rel-tol R] [--max-iter N] [--fit extrema|pencil] [--order N]\n"
    "       [--output DIR] [--section.key=value ...]\n"
    "  dela validate [NAME|all] [--slow] [--resume] [--output DIR] [--root DIR]\n"
    "  dela regression [NAME|all] [--update] [--root DIR]\n"
    "  --no-plots (any command): draw no PNG plots; [output] plots = false does it per case\n";

// Splits argv into positional arguments, known flags (with values) and overrides.
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> flags;
  std::vector<std::string> overrides;
};

Args parse(int argc, char** argv, int first, const std::vector<std::string>& with_value,
           const std::vector<std::string>& switches) {
  Args a;
  for (int i = first; i < argc; ++i) {
    std::string s = argv[i];
    if (s.rfind("--", 0) != 0) {
      a.positional.push_back(s);
      continue;
    }
    std::string name = s.substr(2), value;
    const auto eq = name.find('=');
    if (eq != std::string::npos) value = name.substr(eq + 1), name = name.substr(0, eq);
    if (std::find(with_value.begin(), with_value.end(), name) != with_value.end()) {
      if (eq == std::string::npos) {
        if (i + 1 >= argc) throw InputError("command line", "--" + name, "needs a value");
        value = argv[++i];
      }
      a.flags[name] = value;
    } else if (std::find(switches.begin(), switches.end(), name) != switches.end()) {
      a.flags[name] = "1";
    } else if (name.find('.') != std::string::npos && eq != std::string::npos) {
      a.overrides.push_back(name + "=" + value);
    } else {
      std::string allowed;
      for (const auto& f : with_value) allowed += " --" + f;
      for (const auto& f : switches) allowed += " --" + f;
      throw InputError("command line", s,
                       "unknown option; allowed:" + allowed + " and --section.key=value");
    }
  }
  return a;
}

std::string need_case(const Args& a, const char* cmd) {
  if (a.positional.size() != 1)
    throw InputError("command line", "CASE.cfg", std::string("dela ") + cmd + " needs one case file");
  return a.positional.front();
}

std::filesystem::path source_root(const Args& a) {
  return a.flags.count("root") ? std::filesystem::path(a.flags.at("root"))
                               : std::filesystem::path(DELA_SOURCE_DIR);
}

std::vector<double> reals_flag(const Args& a, const std::string& name) {
  if (!a.flags.count(name)) return {};
  try {
    return parse_reals(a.flags.at(name));
  } catch (const std::exception&) {
    throw InputError("command line", "--" + name,
                     "must be a comma-separated list of positive numbers (e.g. 1e-4,1e-6), not '" +
                         a.flags.at(name) + "'");
  }
}

// One number > 0 (or >= 0 with allow_zero); InputError naming the flag otherwise.
std::optional<double> real_flag(const Args& a, const std::string& name, bool allow_zero) {
  if (!a.flags.count(name)) return std::nullopt;
  const std::string& text = a.flags.at(name);
  std::vector<double> v;
  try {
    v = parse_reals(text);
  } catch (const std::exception&) {
  }
  if (v.size() != 1 || !std::isfinite(v[0]) || v[0] < 0 || (!allow_zero && v[0] == 0))
    throw InputError("command line", "--" + name,
                     std::string("must be one number ") + (allow_zero ? ">= 0" : "> 0") +
                         ", not '" + text + "'");
  return v[0];
}

int cmd_run(int argc, char** argv) {
  const Args a = parse(argc, argv, 2, {"output", "restart"}, {"quiet", "help"});
  const std::filesystem::path file = need_case(a, "run");
  if (a.flags.count("help")) {
    std::cout << "options of " << file.string() << ":\n\n"
              << case_schema(RawConfig::from_file(file)).help_text();
    return 0;
  }
  RunOptions o;
  if (a.flags.count("output") && a.flags.at("output").empty())
    throw InputError("command line", "--output", "is empty; give a folder name");
  o.output_dir = a.flags.count("output") ? std::filesystem::path(a.flags.at("output"))
                                         : std::filesystem::path("dela_out") / file.stem();
  if (a.flags.count("restart")) o.restart_file = a.flags.at("restart");
  o.progress = !a.flags.count("quiet");
  const CaseResult r = run_case(file, a.overrides, o);
  std::cout << std::setprecision(8);
  std::cout << format_summary(r.summary);
  std::cout << "results in " << o.output_dir.string() << "\n";
  if (r.interrupt_signal) {
    std::cerr << "dela: " << r.failure << " at t = " << r.t_reached
              << "; what was computed is written to " << o.output_dir.string() << "\n";
    return 128 + r.interrupt_signal;
  }
  if (r.failed) {
    std::cerr << "dela: solver failure at t = " << r.t_reached << ": " << r.failure
              << " (results so far written to " << o.output_dir.string() << ")\n";
    return 2;
  }
  return 0;
}

int cmd_help(int argc, char** argv) {
  const Args a = parse(argc, argv, 2, {}, {});
  const Registry& reg = registry();
  if (a.positional.empty()) {
    std::cout << kUsage << "\nmodels:\n";
    for (const auto& [n, m] : reg.models()) std::cout << "  " << std::left << std::setw(26) << n << m.help << "\n";
    std::cout << "\nanalyses ([case] analysis = ...):\n";
    for (const auto& [n, an] : reg.analyses())
      std::cout << "  " << std::left << std::setw(26) << n << an.help << "\n";
    // Every module's sections, once each (no section belongs to two modules: a test checks).
    std::string text;
    for (const auto& [module, schema] : module_schemas(reg)) {
      text += "--- module " + module + " ---\n";
      for (const auto& [section, help] : schema.section_help()) text += schema.section_help_text(section);
    }
    std::cout << "\noptions of every module:\n\n" << text;
    return 0;
  }
  const RawConfig raw = RawConfig::from_file(need_case(a, "help"));
  std::cout << "options of " << a.positional.front() << ":\n\n" << case_schema(raw).help_text();
  return 0;
}

int cmd_tables() {
  const auto rows = registry().integrators().tables();
  std::cout << std::left << std::setw(34) << "name" << std::setw(12) << "kind" << std::setw(7)
            << "order" << std::setw(10) << "embedded" << std::setw(8) << "stages" << "note\n";
  for (const auto& r : rows)
    std::cout << std::left << std::setw(34) << r.name << std::setw(12) << r.kind << std::setw(7)
              << r.order << std::setw(10) << (r.embedded_order ? std::to_string(r.embedded_order) : "-")
              << std::setw(8) << r.stages << r.note << "\n";
  std::cout << "methods: erk (explicit tables), multistage (explicit tables, native), dirk, imex "
               "(tables marked imex), cvode-bdf, cvode-adams (no table)\n";
  return 0;
}

// The flags compare-integrators and work-precision share: case, tables, reference, budget,
// compared quantities and history columns, overrides, output folder (default dela_out/STEM+suffix).
tools::CompareSpec compare_spec(const Args& a, const char* cmd, const std::string& suffix) {
  tools::CompareSpec s;
  s.case_file = need_case(a, cmd);
  if (!std::filesystem::exists(s.case_file))
    throw InputError(s.case_file.string(), "(file)", "cannot open case file (does it exist?)");
  s.tables = split_list(a.flags.count("tables") ? a.flags.at("tables") : "");
  s.max_wall_s = real_flag(a, "max-wall", true).value_or(0.0);
  s.reuse_reference = a.flags.count("reuse-reference") > 0;
  if (a.flags.count("quantity")) s.quantities = split_list(a.flags.at("quantity"));
  if (a.flags.count("history")) s.histories = split_list(a.flags.at("history"));
  if (a.flags.count("reference")) s.reference = split_list(a.flags.at("reference"), ';');
  s.overrides = a.overrides;
  s.output_dir = a.flags.count("output") ? std::filesystem::path(a.flags.at("output"))
                                         : std::filesystem::path("dela_out") / (s.case_file.stem().string() + suffix);
  return s;
}

int cmd_compare(int argc, char** argv) {
  const Args a = parse(argc, argv, 2,
                       {"tables", "dt", "rtol", "reference", "output", "atol-ratio", "quantity", "history",
                        "max-wall"},
                       {"reuse-reference"});
  tools::CompareSpec s = compare_spec(a, "compare-integrators", "_compare");
  s.dts = reals_flag(a, "dt");
  s.rtols = reals_flag(a, "rtol");
  s.atol_ratio = real_flag(a, "atol-ratio", false).value_or(s.atol_ratio);
  const auto rows = tools::compare_integrators(s).rows;
  // The first column is as wide as the longest spec (a table@option spec can be long), so a
  // value never runs into its neighbour.
  std::size_t w = std::string("table").size();
  for (const auto& r : rows) w = std::max(w, r.table.size());
  const int tw = static_cast<int>(w + 2);
  std::cout << std::left << std::setw(tw) << "table" << std::setw(12) << "dt/rtol" << std::setw(14)
            << "error" << std::setw(12) << "rhs_evals" << std::setw(10) << "steps" << "wall_s\n";
  for (const auto& r : rows)
    if (r.skipped)
      std::cout << std::left << std::setw(tw) << r.table << std::setw(12) << r.step_or_tol
                << "skipped (--max-wall)\n";
    else
      std::cout << std::left << std::setw(tw) << r.table << std::setw(12) << r.step_or_tol << std::setw(14)
                << r.error << std::setw(12) << r.rhs_evals << std::setw(10) << r.steps << r.wall_s << "\n";
  std::cout << "wrote " << (s.output_dir / "work_precision.csv").string() << " and .png\n";
  return 0;
}

int cmd_convergence(int argc, char** argv) {
  const Args a = parse(argc, argv, 2, {"param", "values", "quantity", "output"}, {});
  tools::ConvergenceSpec s;
  s.case_file = need_case(a, "convergence");
  if (!std::filesystem::exists(s.case_file))
    throw InputError(s.case_file.string(), "(file)", "cannot open case file (does it exist?)");
  if (!a.flags.count("param")) throw InputError("command line", "--param", "required (section.key)");
  s.param = a.flags.at("param");
  s.values = reals_flag(a, "values");
  if (a.flags.count("quantity")) s.quantities = split_list(a.flags.at("quantity"));
  s.overrides = a.overrides;
  s.output_dir = a.flags.count("output") ? std::filesystem::path(a.flags.at("output"))
                                         : std::filesystem::path("dela_out") / (s.case_file.stem().string() + "_convergence");
  const auto rows = tools::convergence(s);
  std::cout << std::left << std::setw(14) << "value" << std::setw(28) << "quantity" << std::setw(14)
            << "error" << std::setw(16) << "observed_order" << "status (reference)\n";
  for (const auto& r : rows)
    std::cout << std::left << std::setw(14) << r.value << std::setw(28) << r.quantity << std::setw(14)
              << r.error << std::setw(16) << r.observed_order << r.status << " (" << r.reference << ")\n";
  std::cout << "wrote " << (s.output_dir / "convergence.csv").string() << " and .png\n";
  return 0;
}

int cmd_stable_step(int argc, char** argv) {
  const Args a = parse(argc, argv, 2, {"tables", "steps", "growth", "rel-tol", "dt-start", "output"}, {});
  tools::StableStepSpec s;
  s.case_file = need_case(a, "stable-step");
  if (!std::filesystem::exists(s.case_file))
    throw InputError(s.case_file.string(), "(file)", "cannot open case file (does it exist?)");
  s.tables = split_list(a.flags.count("tables") ? a.flags.at("tables") : "");
  if (const auto n = real_flag(a, "steps", false)) {
    if (*n != std::floor(*n) || *n > 1e9)
      throw InputError("command line", "--steps", "must be a positive integer, not " + a.flags.at("steps"));
    s.steps = static_cast<long>(*n);
  }
  s.growth = real_flag(a, "growth", false).value_or(s.growth);
  s.rel_tol = real_flag(a, "rel-tol", false).value_or(s.rel_tol);
  s.dt_start = real_flag(a, "dt-start", false).value_or(0.0);
  s.overrides = a.overrides;
  s.output_dir = a.flags.count("output") ? std::filesystem::path(a.flags.at("output"))
                                         : std::filesystem::path("dela_out") / (s.case_file.stem().string() + "_stable_step");
  const auto res = tools::stable_step(s);
  std::size_t w = 8;
  for (const auto& r : res.rows) w = std::max(w, r.table.size() + 2);
  const int tw = static_cast<int>(w);
  std::cout << "hint: " << res.hint_how << "\n"
            << std::left << std::setw(tw) << "table" << std::setw(14) << "dt" << std::setw(12) << "cfl"
            << std::setw(12) << "evals/step" << std::setw(14) << "evals/time" << "status\n";
  for (const auto& r : res.rows)
    std::cout << std::left << std::setw(tw) << r.table << std::setw(14) << r.dt << std::setw(12) << r.cfl
              << std::setw(12) << r.evals_per_step << std::setw(14) << r.evals_per_time << r.status << "\n";
  std::cout << "wrote " << (s.output_dir / "stable_step.csv").string() << " and .png\n";
  return 0;
}

int cmd_spectrum(int argc, char** argv) {
  const Args a = parse(argc, argv, 2, {"restart", "part", "krylov", "restarts", "count", "tables", "output"}, {});
  tools::SpectrumSpec s;
  s.case_file = need_case(a, "spectrum");
  if (!std::filesystem::exists(s.case_file))
    throw InputError(s.case_file.string(), "(file)", "cannot open case file (does it exist?)");
  if (a.flags.count("restart")) s.restart = a.flags.at("restart");
  if (a.flags.count("part")) s.part = a.flags.at("part");
  auto count = [&](const std::string& name, int& out) {
    if (const auto n = real_flag(a, name, false)) {
      if (*n != std::floor(*n) || *n > 1e6)
        throw InputError("command line", "--" + name, "must be a positive integer, not " + a.flags.at(name));
      out = static_cast<int>(*n);
    }
  };
  count("krylov", s.krylov);
  count("restarts", s.restarts);
  count("count", s.count);
  if (a.flags.count("tables")) s.tables = split_list(a.flags.at("tables"));
  s.overrides = a.overrides;
  s.output_dir = a.flags.count("output") ? std::filesystem::path(a.flags.at("output"))
                                         : std::filesystem::path("dela_out") / (s.case_file.stem().string() + "_spectrum");
  const auto res = tools::spectrum(s);
  std::cout << "t = " << res.t << ", hint: " << res.hint_how << ", " << res.rhs_evals << " evaluations\n"
            << std::left << std::setw(6) << "rank" << std::setw(15) << "re" << std::setw(15) << "im" << std::setw(12)
            << "|l| x hint" << std::setw(13) << "residual" << "where (share)\n";
  for (std::size_t k = 0; k < res.eigen.size(); ++k) {
    const auto& e = res.eigen[k];
    std::cout << std::left << std::setw(6) << k << std::setw(15) << e.re << std::setw(15) << e.im << std::setw(12)
              << (res.hint > 0 ? std::hypot(e.re, e.im) * res.hint : std::nan("")) << std::setw(13) << e.residual
              << e.block << " " << e.entity << " (" << e.share << ")\n";
  }
  for (const auto& l : res.limits)
    std::cout << l.table << ": h_max " << l.h_max << " (cfl " << l.cfl << ", " << l.cfl / l.stages
              << " per stage), set by rank " << l.limiting << "\n";
  std::cout << "wrote " << (s.output_dir / "spectrum.csv").string() << ", stability_limits.csv"
            << (plots_enabled() && !s.tables.empty() ? " and spectrum.png" : "") << "\n";
  return 0;
}

int cmd_work_precision(int argc, char** argv) {
  const Args a = parse(argc, argv, 2,
                       {"tables", "levels", "refine", "history", "quantity", "targets", "stable-steps",
                        "reference", "max-wall", "output"},
                       {"reuse-reference"});
  tools::WorkPrecisionSpec w;
  w.compare = compare_spec(a, "work-precision", "_work_precision");
  const tools::CompareSpec& s = w.compare;
  // A count flag in 1..max (checked here, so the narrowing below cannot lose anything).
  auto count_flag = [&](const std::string& name, int max) -> std::optional<int> {
    const auto n = real_flag(a, name, false);
    if (!n) return std::nullopt;
    if (*n != std::floor(*n) || *n < 1 || *n > max)
      throw InputError("command line", "--" + name, "must be an integer 1.." + std::to_string(max) +
                                                        ", not " + a.flags.at(name));
    return static_cast<int>(*n);
  };
  w.levels = count_flag("levels", 20).value_or(w.levels);
  w.stable_steps = count_flag("stable-steps", 1000000000).value_or(w.stable_steps);
  w.refine = real_flag(a, "refine", false).value_or(w.refine);
  if (a.flags.count("targets")) w.targets = reals_flag(a, "targets");
  const auto res = tools::work_precision(w);
  std::size_t tw = 8;
  for (const auto& r : res.rows) tw = std::max(tw, r.table.size() + 2);
  std::cout << "error: " << res.error_name << "; cost to reach it in rhs evaluations "
            << "(s: stability-limited, *: cheapest)\n"
            << std::left << std::setw(static_cast<int>(tw)) << "table" << std::setw(14) << "stable_dt"
            << std::setw(8) << "order";
  for (double e : w.targets) std::cout << std::setw(16) << ("E=" + format_real(e, 3));
  std::cout << "\n";
  for (const auto& r : res.rows) {
    std::cout << std::left << std::setw(static_cast<int>(tw)) << r.table << std::setw(14) << r.stable_dt
              << std::setw(8) << format_real(r.order, 3);
    for (const auto& t : r.targets)
      std::cout << std::setw(16)
                << (format_real(t.evals, 4) + (t.stability_limited ? " s" : "") + (t.cheapest_evals ? " *" : ""));
    std::cout << "\n";
  }
  std::cout << "wrote " << (s.output_dir / "work_precision_summary.csv").string()
            << ", work_precision.csv and the PNGs\n";
  return 0;
}

int cmd_neutral_point(int argc, char** argv) {
  const Args a = parse(argc, argv, 2,
                       {"parameter", "bracket", "history", "cycles", "settle", "rel-tol", "max-iter", "fit", "order", "output"}, {});
  tools::NeutralPointSpec s;
  s.case_file = need_case(a, "neutral-point");
  if (!std::filesystem::exists(s.case_file))
    throw InputError(s.case_file.string(), "(file)", "cannot open case file (does it exist?)");
  for (const char* f : {"parameter", "bracket", "history"})
    if (!a.flags.count(f)) throw InputError("command line", std::string("--") + f, "required");
  s.parameter = a.flags.at("parameter");
  s.history = a.flags.at("history");
  std::vector<double> b;
  try {
    b = parse_reals(a.flags.at("bracket"));
  } catch (const std::exception&) {
  }
  if (b.size() != 2) throw InputError("command line", "--bracket", "must be LO,HI, not '" + a.flags.at("bracket") + "'");
  s.lo = b[0], s.hi = b[1];
  auto count = [&](const char* name, int& v) {
    if (const auto n = real_flag(a, name, false)) {
      if (*n != std::floor(*n) || *n > 1000)
        throw InputError("command line", std::string("--") + name, "must be an integer 1..1000");
      v = static_cast<int>(*n);
    }
  };
  count("cycles", s.cycles);
  count("max-iter", s.max_iter);
  count("order", s.order);
  if (a.flags.count("fit")) s.fit = a.flags.at("fit");
  s.settle = real_flag(a, "settle", true).value_or(0.0);
  s.rel_tol = real_flag(a, "rel-tol", false).value_or(s.rel_tol);
  s.overrides = a.overrides;
  s.output_dir = a.flags.count("output") ? std::filesystem::path(a.flags.at("output"))
                                         : std::filesystem::path("dela_out") / (s.case_file.stem().string() + "_neutral_point");
  const auto res = tools::neutral_point(s);
  std::cout << std::setprecision(8) << std::left << std::setw(16) << s.parameter << std::setw(16) << "sigma"
            << std::setw(14) << "omega" << "status\n";
  for (const auto& r : res.rows)
    std::cout << std::left << std::setw(16) << r.value << std::setw(16) << r.sigma << std::setw(14) << r.omega
              << r.status << "\n";
  std::cout << "neutral point " << s.parameter << " = " << res.root << " (" << res.status << ", bracket ["
            << res.lo << ", " << res.hi << "])\nwrote " << (s.output_dir / "neutral_point.csv").string() << " and .png\n";
  return std::isfinite(res.root) ? 0 : 2;
}

int cmd_validate(int argc, char** argv) {
  const Args a = parse(argc, argv, 2, {"output", "root"}, {"slow", "resume"});
  const std::string name = a.positional.empty() ? "all" : a.positional.front();
  const std::filesystem::path out = a.flags.count("output")
                                        ? std::filesystem::path(a.flags.at("output"))
                                        : std::filesystem::path("dela_out") / "validation" / name;
  const int failed = tools::validate(name, source_root(a), out, a.flags.count("slow") > 0, a.flags.count("resume") > 0);
  return failed ? 2 : 0;
}

int cmd_regression(int argc, char** argv) {
  const Args a = parse(argc, argv, 2, {"root"}, {"update"});
  const std::string name = a.positional.empty() ? "all" : a.positional.front();
  const int failed = tools::regression(name, source_root(a), a.flags.count("update") > 0);
  return failed ? 2 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  // `--no-plots` anywhere on the command line: no PNG is drawn (no Python started) by any
  // command; CSV, JSON and VTU outputs are unchanged.
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && std::string(argv[i]) == "--no-plots") dela::set_plots_enabled(false);
    else args.push_back(argv[i]);
  }
  args.push_back(nullptr);
  argc = static_cast<int>(args.size()) - 1;
  argv = args.data();
  if (argc < 2) {
    std::cerr << kUsage;
    return 1;
  }
  const std::string cmd = argv[1];
  dela::install_interrupt_handlers();
  try {
    if (cmd == "run") return cmd_run(argc, argv);
    if (cmd == "help" || cmd == "--help" || cmd == "-h") return cmd_help(argc, argv);
    if (cmd == "tables") return cmd_tables();
    if (cmd == "compare-integrators") return cmd_compare(argc, argv);
    if (cmd == "convergence") return cmd_convergence(argc, argv);
    if (cmd == "stable-step") return cmd_stable_step(argc, argv);
    if (cmd == "spectrum") return cmd_spectrum(argc, argv);
    if (cmd == "work-precision") return cmd_work_precision(argc, argv);
    if (cmd == "neutral-point") return cmd_neutral_point(argc, argv);
    if (cmd == "validate") return cmd_validate(argc, argv);
    if (cmd == "regression") return cmd_regression(argc, argv);
    std::cerr << "dela: unknown command '" << cmd << "'\n" << kUsage;
    return 1;
  } catch (const dela::InputError& e) {
    std::cerr << "dela: error: " << e.what() << "\n";
    return 1;
  } catch (const dela::SolverError& e) {
    std::cerr << "dela: solver failure at t = " << e.t_reached() << ": " << e.what() << "\n";
    return 2;
  } catch (const dela::Interrupted& e) {
    std::cerr << "dela: interrupted by " << dela::signal_name(e.signal()) << "\n";
    return 128 + e.signal();
  } catch (const std::filesystem::filesystem_error& e) {
    // The file system refused (disk full, permissions changed during the run): not a bug.
    std::cerr << "dela: error: cannot use '" << e.path1().string() << "': "
              << e.code().message() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "dela: error: not enough memory for this case (make it smaller)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "dela: internal error (a bug in dela; please report it): " << e.what() << "\n";
    return 2;
  }
}
