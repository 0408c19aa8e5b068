// dela validate and dela regression: published tables (validation/<case>/reference.csv) and
// stored results (tests/regression/<case>/expected.json); see tools.hpp.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>

#include "core/case_runner.hpp"
#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "core/plot.hpp"
#include "git_revision.hpp"
#include "tool_common.hpp"
#include "tool_report.hpp"
#include "tool_validate_rows.hpp"
#include "tools.hpp"

namespace dela::tools {

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream is(path);
  if (!is) throw InputError(path.string(), "(file)", "cannot open");
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(is, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> row;
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted) {
        if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') field += '"', ++i;
        else if (c == '"') quoted = false;
        else field += c;
      } else if (c == '"') {
        quoted = true;
      } else if (c == ',') {
        row.push_back(field), field.clear();
      } else if (c != '\r') {
        field += c;
      }
    }
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

namespace {

std::vector<std::string> folders(const std::filesystem::path& root, const std::string& marker) {
  std::vector<std::string> names;
  if (!std::filesystem::exists(root)) return names;
  for (const auto& e : std::filesystem::directory_iterator(root))
    if (e.is_directory() && std::filesystem::exists(e.path() / marker))
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

using report::CaseReport;
using report::Row;

std::vector<Row> read_reference(const std::filesystem::path& file) {
  const auto rows = read_csv(file);
  static const std::vector<std::string> header = {
      "quantity", "case", "overrides", "published", "units", "tolerance", "tolerance_type",
      "source", "citation", "reason"};
  // An optional 11th column `status` marks a row as `known_discrepancy`: a published number the
  // model is known not to reproduce, for a reason stated in the folder's README. Such a row is
  // reported as KNOWN while it fails and makes the validation fail if it starts to pass (the
  // mark must then be removed), so it can fail both ways.
  std::vector<std::string> with_status = header;
  with_status.push_back("status");
  if (rows.empty() || (rows[0] != header && rows[0] != with_status))
    throw InputError(file.string(), "(header)",
                     "reference.csv must start with the header "
                     "quantity,case,overrides,published,units,tolerance,tolerance_type,source,"
                     "citation,reason[,status]");
  const std::size_t ncol = rows[0].size();
  std::vector<Row> out;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const std::string where = file.string() + " row " + std::to_string(i);
    if (r.size() != ncol && !(ncol == 11 && r.size() == 10))
      throw InputError(where, "(columns)", "expected " + std::to_string(ncol) + " fields, found " +
                                               std::to_string(r.size()));
    Row x;
    x.quantity = r[0], x.case_file = r[1], x.overrides = r[2], x.units = r[4];
    x.tolerance_type = r[6], x.source = r[7], x.citation = r[8], x.reason = r[9];
    if (r.size() == 11 && !r[10].empty()) {
      if (r[10] != "known_discrepancy")
        throw InputError(where, "status", "must be empty or known_discrepancy, not '" + r[10] + "'");
      x.known_discrepancy = true;
    }
    try {
      x.published = std::stod(r[3]);
      x.tolerance = std::stod(r[5]);
    } catch (...) {
      throw InputError(where, "published/tolerance", "must be numbers");
    }
    if (x.tolerance_type != "rel" && x.tolerance_type != "abs")
      throw InputError(where, "tolerance_type", "must be rel or abs");
    (void)rows::parse(x.quantity, x.overrides, where);  // the row kind's form (tool_validate_rows.hpp)
    out.push_back(x);
  }
  return out;
}

// Extra runs a figure needs beyond the rows (e.g. a mesh sequence): figure_runs.csv in the case
// folder, header `case,overrides`, one run per line.
std::vector<std::pair<std::string, std::string>> read_figure_runs(const std::filesystem::path& file) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!std::filesystem::exists(file)) return out;
  const auto rows = read_csv(file);
  if (rows.empty() || rows[0] != std::vector<std::string>{"case", "overrides"})
    throw InputError(file.string(), "(header)", "figure_runs.csv must start with the header case,overrides");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].size() != 2)
      throw InputError(file.string() + " row " + std::to_string(i), "(columns)", "expected 2 fields");
    out.push_back({rows[i][0], rows[i][1]});
  }
  return out;
}

// The runs behind the rows: every distinct (case, overrides) of the rows (both runs of a ratio
// row) and of figure_runs.csv, run in parallel into out/runs/<k>; a neutral_point row's search
// runs after them, one run at a time, into out/runs/<k>/ (its runs in out/runs/<k>/runs/).
// With `resume` (dela validate --resume), a run folder that already holds a finished run
// (status ok) of the same resolved configuration is read back instead of run again
// (RunOptions::resume): an interrupted validation resumes, and a report is regenerated without
// the runs. Off by default: a folder of an earlier build's runs would otherwise be judged
// instead of this build's (a neutral-point search always reads its own runs back).
struct RowRuns {
  std::vector<CaseResult> results;
  std::vector<std::size_t> second;                // per row: run B of a ratio row (npos: none)
  std::vector<NeutralPointResult> searches;       // per row (empty rows for the others)
};

RowRuns run_all(CaseReport& c, bool resume) {
  constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::map<std::string, std::size_t> index;
  std::vector<bool> search(0);
  auto add = [&](const std::string& file, const std::string& overrides, bool is_search) {
    const std::string key = file + "|" + overrides + (is_search ? "|search" : "");
    if (!index.count(key)) index[key] = c.runs.size(), c.runs.push_back({file, overrides, ""}), search.push_back(is_search);
    return index[key];
  };
  RowRuns rr;
  rr.second.assign(c.rows.size(), npos);
  rr.searches.resize(c.rows.size());
  std::vector<rows::RowSpec> specs;
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    Row& r = c.rows[i];
    specs.push_back(rows::parse(r.quantity, r.overrides, r.case_file));
    const auto& sp = specs.back();
    r.run = add(r.case_file, sp.neutral ? r.overrides : rows::join(sp.a), sp.neutral);
    if (sp.ratio) rr.second[i] = add(r.case_file, rows::join(sp.b), false);
  }
  const std::size_t row_runs = c.runs.size();  // the runs after these only feed figures
  for (const auto& [file, overrides] : read_figure_runs(c.dir / "figure_runs.csv")) add(file, overrides, false);
  rr.results.resize(c.runs.size());
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  parallel_for(c.runs.size(), [&](std::size_t k) {
    if (search[k]) return;
    RunOptions o;
    o.progress = false;
    o.resume = resume;
    o.output_dir = c.out / "runs" / std::to_string(k);
    const PlotSuppressor no_run_plots(k >= row_runs);  // figure runs: data, not pictures
    try {
      rr.results[k] = run_case(c.dir / c.runs[k].case_file, split_list(c.runs[k].overrides, ';'), o);
      if (rr.results[k].failed) c.runs[k].error = "run failed: " + rr.results[k].failure;
    } catch (const std::exception& e) {
      c.runs[k].error = e.what();
    }
    const std::lock_guard<std::mutex> lock(progress_mutex);
    std::fprintf(stderr, "[dela] validate %s: %zu/%zu runs done\n", c.name.c_str(), ++done,
                 c.runs.size());
  });
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    if (!specs[i].neutral) continue;
    const std::size_t k = c.rows[i].run;
    if (!rr.searches[i].rows.empty() || !c.runs[k].error.empty()) continue;
    NeutralPointSpec s = specs[i].search;
    s.case_file = c.dir / c.rows[i].case_file;
    s.output_dir = c.out / "runs" / std::to_string(k);
    try {
      rr.searches[i] = neutral_point(s);
      if (!std::isfinite(rr.searches[i].root)) c.runs[k].error = "neutral-point: " + rr.searches[i].status;
    } catch (const std::exception& e) {
      c.runs[k].error = e.what();
    }
    for (std::size_t j = i + 1; j < c.rows.size(); ++j)  // the same search for another row
      if (c.rows[j].run == k) rr.searches[j] = rr.searches[i];
  }
  return rr;
}

// Computed value, error, ratio and verdict of every row.
void judge(CaseReport& c, const RowRuns& rr) {
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    Row& r = c.rows[i];
    r.computed = std::numeric_limits<double>::quiet_NaN();
    const rows::RowSpec sp = rows::parse(r.quantity, r.overrides, r.case_file);
    const std::string& err = c.runs[r.run].error;
    if (sp.neutral) {
      if (!err.empty()) r.why = err;
      else r.computed = rr.searches[i].root;
    } else {
      // A history quantity is judged on the history a failed run wrote, if it reaches T.
      r.computed = rows::value(sp.q, rr.results[r.run], err, r.why);
      if (sp.ratio) {
        std::string why_b;
        const double b = rows::value(sp.q, rr.results[rr.second[i]], c.runs[rr.second[i]].error, why_b);
        if (!why_b.empty()) r.why += (r.why.empty() ? "" : "; ") + std::string("run B: ") + why_b;
        r.computed = r.computed / b;
      }
    }
    r.error = r.tolerance_type == "rel" ? std::abs(r.computed - r.published) / std::abs(r.published)
                                        : std::abs(r.computed - r.published);
    // An exact row (tolerance 0, e.g. a flag) that hits has ratio 0, one that misses infinity.
    r.ratio = r.tolerance > 0 ? r.error / r.tolerance
                              : (r.error == 0 ? 0.0 : std::numeric_limits<double>::infinity());
    if (!std::isfinite(r.computed)) r.ratio = std::numeric_limits<double>::quiet_NaN();
    const bool pass = std::isfinite(r.error) && r.error <= r.tolerance;
    if (r.known_discrepancy) {
      r.verdict = pass ? "UNEXPECTED PASS" : "KNOWN";
      if (pass) r.why = "marked known_discrepancy but within tolerance: remove the mark";
    } else {
      r.verdict = pass ? "PASS" : "FAIL";
      c.worst_ratio = std::max(c.worst_ratio, std::isfinite(r.ratio) ? r.ratio : HUGE_VAL);
    }
    if (pass == r.known_discrepancy) ++c.failed;
    else if (r.known_discrepancy) ++c.known;
    else ++c.passed;
  }
}

void print_table(const CaseReport& c) {
  // The quantity column fits the longest key (keys such as
  // amplitude_point_von_karman_global_extrapolated would otherwise run into their values).
  std::size_t qw = 28;
  for (const Row& r : c.rows) qw = std::max(qw, r.quantity.size() + 2);
  const int qwidth = static_cast<int>(qw);
  std::ostringstream txt;
  txt << "validation " << c.name << "\n"
      << std::left << std::setw(4) << "#" << std::setw(qwidth) << "quantity" << std::setw(14)
      << "computed" << " | " << std::setw(12) << "published" << " | " << std::setw(11) << "error"
      << " | " << std::setw(11) << "tolerance" << " | verdict\n";
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    const Row& r = c.rows[i];
    const std::string tol = fmt(r.tolerance, 3) + (r.tolerance_type == "rel" ? " rel" : " abs");
    txt << std::left << std::setw(4) << i + 1 << std::setw(qwidth) << r.quantity << std::setw(14)
        << fmt(r.computed, 7) << " | " << std::setw(12) << fmt(r.published, 7) << " | "
        << std::setw(11) << fmt(r.error, 3) << " | " << std::setw(11) << tol << " | " << r.verdict
        << (r.why.empty() ? "" : "  (" + r.why + ")") << "\n";
  }
  std::cout << txt.str() << c.name << ": " << c.passed << " passed, " << c.failed << " failed, "
            << c.known << " known discrepancies";
  if (!c.figures_problem.empty()) std::cout << "; FIGURES FAILED: " << c.figures_problem;
  std::cout << "; report: " << (c.out / "report.md").string() << "\n";
}

CaseReport validate_one(const std::filesystem::path& dir, const std::filesystem::path& out, bool resume) {
  CaseReport c;
  c.name = dir.filename().string();
  c.dir = dir;
  c.out = out;
  c.rows = read_reference(dir / "reference.csv");
  const RowRuns rr = run_all(c, resume);
  judge(c, rr);
  std::filesystem::create_directories(out);
  report::write_tables(c);
  report::draw_figures(c, dir.parent_path());
  report::write_report(c);
  print_table(c);
  return c;
}

}  // namespace

int validate(const std::string& name, const std::filesystem::path& root,
             const std::filesystem::path& output_dir, bool include_slow, bool resume) {
  const auto vroot = root / "validation";
  std::vector<std::string> names;
  if (name == "all") {
    const auto all = folders(vroot, "reference.csv");
    if (all.empty())
      throw InputError(vroot.string(), "--root",
                       "no validation cases here (folders with a reference.csv); --root must be "
                       "the dela source tree");
    for (const auto& n : all)
      if (include_slow || !std::filesystem::exists(vroot / n / "SLOW")) names.push_back(n);
  } else {
    if (!std::filesystem::exists(vroot / name / "reference.csv")) {
      const auto all = folders(vroot, "reference.csv");
      std::string msg = "no validation case '" + name + "'; allowed: {all";
      for (const auto& n : all) msg += ", " + n;
      throw InputError(vroot.string(), "NAME", msg + "}");
    }
    names.push_back(name);
  }
  // Every case's reference.csv and figure_runs.csv are read before anything runs.
  for (const auto& n : names) {
    (void)read_reference(vroot / n / "reference.csv");
    (void)read_figure_runs(vroot / n / "figure_runs.csv");
  }
  int failed = 0;
  std::vector<CaseReport> cases;
  for (const auto& n : names) {
    cases.push_back(validate_one(vroot / n, name == "all" ? output_dir / n : output_dir, resume));
    failed += static_cast<int>(cases.back().failed) + (cases.back().figures_problem.empty() ? 0 : 1);
  }
  if (name == "all") {
    report::write_index(cases, output_dir);
    std::cout << "index: " << (output_dir / "index.md").string() << "\n";
  }
  return failed;
}

// --------------------------------------------------------------------------------------------

namespace {

constexpr double kCounterTolerance = 0.10;

// tests/regression/<name>/case.ref: the case a regression test runs, as a committed example
// plus overrides, so that it cannot drift from the example it guards:
//   # comment
//   base = ../../../input/plate_fe_cantilever_dynamic.cfg    (relative to the folder)
//   run.t_end = 0.002                                          (as --run.t_end=0.002)
struct RegressionCase {
  std::filesystem::path base;
  std::vector<std::string> overrides;
};

RegressionCase read_regression_case(const std::filesystem::path& file) {
  std::ifstream is(file);
  if (!is) throw InputError(file.string(), "(file)", "cannot open");
  RegressionCase rc;
  std::string line;
  int n = 0;
  auto trim = [](std::string x) {
    const auto a = x.find_first_not_of(" \t\r"), b = x.find_last_not_of(" \t\r");
    return a == std::string::npos ? std::string() : x.substr(a, b - a + 1);
  };
  while (std::getline(is, line)) {
    ++n;
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    const auto eq = line.find('=');
    const std::string where = file.string() + ":" + std::to_string(n);
    if (eq == std::string::npos)
      throw InputError(where, line, "expected 'base = FILE' or 'section.key = value'");
    const std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    if (key == "base") {
      if (!rc.base.empty()) throw InputError(where, "base", "given twice");
      rc.base = file.parent_path() / value;
    } else if (key.find('.') == std::string::npos) {
      throw InputError(where, key, "an override is section.key = value (or base = FILE)");
    } else {
      rc.overrides.push_back(key + "=" + value);
    }
  }
  if (rc.base.empty()) throw InputError(file.string(), "base", "missing (base = ../../../input/X.cfg)");
  if (!std::filesystem::exists(rc.base))
    throw InputError(file.string(), "base", "no such file: " + rc.base.string());
  return rc;
}

std::string regression_json(const CaseResult& r, double tolerance, const std::string& name,
                            const RegressionCase& rc, const std::filesystem::path& root) {
  const std::time_t t = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  std::string overrides;
  for (const auto& o : rc.overrides) overrides += (overrides.empty() ? "" : "; ") + o;
  std::error_code ec;
  const auto base = std::filesystem::relative(rc.base, root, ec);
  JsonObject prov;
  prov.set("command", "build/bin/dela regression " + name + " --update")
      .set("date_utc", std::string(date))
      .set("git_revision", DELA_GIT_REVISION)
      .set("compiler", DELA_CXX_COMPILER)
      .set("integrator", r.integrator)
      .set("base", ec ? rc.base.string() : base.generic_string())
      .set("overrides", overrides);
  JsonObject root_json;
  root_json.set("provenance", prov)
      .set("tolerance", tolerance)
      .set("counter_tolerance", kCounterTolerance)
      .set("summary", summary_json(r.summary));
  return root_json.str() + "\n";
}

double json_number(const std::string& text, const std::string& key, double fallback) {
  const std::string k = "\"" + key + "\":";
  const auto pos = text.find(k);
  return pos == std::string::npos ? fallback : std::stod(text.substr(pos + k.size()));
}

// Compares a run with expected.json; returns the number of keys that differ. Counters (steps,
// RHS evaluations, Newton iterations: the keys either summary declares `counter`) may move by
// counter_tolerance (relative, 10 %: adaptive step counts change with rounding and compiler, as
// in SUNDIALS' own test runner); every other value by `tolerance` (relative, or absolute
// tolerance * 1e-6 near zero).
constexpr double kRoundOffLevel = 1e-9;

int compare_regression(const std::string& n, const CaseResult& r, const std::string& text) {
  const double tol = json_number(text, "tolerance", 1e-8);
  const double counter_tol = json_number(text, "counter_tolerance", kCounterTolerance);
  const auto spos = text.find("\"summary\":");
  if (spos == std::string::npos) throw InputError(n + "/expected.json", "summary", "missing");
  const Summary expected = parse_summary_json(text.substr(spos + 10));
  int bad = 0, counters = 0;
  for (const auto& [k, v] : expected) {
    auto it = r.summary.find(k);
    const double got = it == r.summary.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
    const double err = std::abs(got - v) / std::max(std::abs(v), 1e-300);
    const bool counter = expected.kind(k) == SummaryKind::counter || r.summary.kind(k) == SummaryKind::counter;
    counters += counter ? 1 : 0;
    // A diagnostic at round-off level (an energy-balance drift of 1e-12) measures rounding
    // itself: it holds when it stays at that level, not when it repeats its last digits.
    const bool round_off = expected.kind(k) == SummaryKind::diagnostic &&
                           std::abs(v) < kRoundOffLevel && std::abs(got) < kRoundOffLevel;
    const bool ok = std::isfinite(got) && (counter ? std::abs(got - v) <= counter_tol * std::abs(v)
                                                   : round_off || err <= tol ||
                                                         std::abs(got - v) <= tol * 1e-6);
    if (!ok) {
      ++bad;
      std::cout << n << ": " << k << " = " << fmt(got, 15) << ", expected " << fmt(v, 15)
                << " (rel. diff " << fmt(err, 3) << " > " << (counter ? counter_tol : tol)
                << (counter ? ", counter" : "") << ")\n";
    }
  }
  std::cout << n << ": " << expected.size() - bad << " passed (" << counters << " of them counters, compared within "
            << counter_tol * 100 << " %), " << bad << " failed\n";
  return bad;
}

}  // namespace

int regression(const std::string& name, const std::filesystem::path& root, bool update) {
  const auto rroot = root / "tests" / "regression";
  std::vector<std::string> names = name == "all" ? folders(rroot, "case.ref") : std::vector<std::string>{name};
  if (names.empty())
    throw InputError(rroot.string(), "--root",
                     "no regression cases here (folders with a case.ref); --root must be the dela "
                     "source tree");
  std::vector<RegressionCase> cases;
  for (const auto& n : names) {
    if (!std::filesystem::exists(rroot / n / "case.ref"))
      throw InputError((rroot / n).string(), "NAME", "no regression case (needs case.ref)");
    cases.push_back(read_regression_case(rroot / n / "case.ref"));
  }
  int failed = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    RunOptions quiet;
    quiet.progress = false;
    const CaseResult r = run_case(cases[i].base, cases[i].overrides, quiet);
    if (r.failed) {
      std::cout << n << ": run failed: " << r.failure << "\n";
      ++failed;
      continue;
    }
    const auto expected_file = rroot / n / "expected.json";
    if (update) {
      const double tol = std::filesystem::exists(expected_file)
                             ? json_number(read_file(expected_file), "tolerance", 1e-8)
                             : 1e-8;
      write_file_atomic(expected_file, regression_json(r, tol, n, cases[i], root));
      std::cout << n << ": expected.json written (" << r.summary.size() << " values)\n";
      continue;
    }
    failed += compare_regression(n, r, read_file(expected_file));
  }
  return failed;
}

}  // namespace dela::tools
