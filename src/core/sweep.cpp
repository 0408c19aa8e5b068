#include "core/sweep.hpp"

#include <chrono>
#include <cctype>
#include <cstdio>
#include <cstdint>
#include <mutex>

#include <unistd.h>

#include "core/config.hpp"
#include "core/parallel.hpp"
#include "core/transient.hpp"

namespace dela {

namespace {

// A folder name from a point name: letters, digits, '.', '-' and '_' kept, others '_'.
std::string folder_name(const std::string& name) {
  std::string f;
  for (char c : name)
    f += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return f.empty() ? "point" : f;
}

// The start of a continuation point: its state y at the sub-case's t0 as a checkpoint with the
// physics, layout and history columns the sub-case's restart checks expect (core/transient.hpp).
void write_start(const AnalysisContext& ctx, const std::vector<std::string>& overrides,
                 const std::vector<double>& y, const std::filesystem::path& file) {
  RawConfig raw = ctx.cfg.raw();
  raw.apply_overrides(overrides);
  const Config sub(raw, ctx.cfg.schema());
  const auto model =
      ctx.registry.model(sub.text("case.model"), sub.origin("case.model"), "case.model").make(sub);
  Checkpoint c;
  c.t = TransientOptions::from(sub).t0;
  c.y = y;
  c.history.columns.push_back(model->time_label());
  for (const auto& d : model->diagnostic_names()) c.history.columns.push_back(d);
  c.physics = physics_fingerprint(sub);
  c.layout = model->layout().describe();
  c.save(file);
}

}  // namespace

std::vector<CaseResult> run_continuation(const AnalysisContext& ctx,
                                         const std::vector<SweepPoint>& points,
                                         const SweepOptions& opt) {
  namespace fs = std::filesystem;
  const bool keep = opt.keep_runs && ctx.out.enabled();
  const fs::path tmp = fs::temp_directory_path() /
                       ("dela_continuation_" + std::to_string(::getpid()) + "_" +
                        std::to_string(reinterpret_cast<std::uintptr_t>(&points)) + ".bin");
  std::vector<CaseResult> out(points.size());
  std::string stopped;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!stopped.empty()) {
      out[i].failed = true;
      out[i].failure = "continuation stopped at " + stopped;
      continue;
    }
    RunOptions sub;
    sub.progress = ctx.run.progress && opt.sub_progress;
    sub.progress_prefix = points[i].name + ": ";
    std::vector<std::string> ov = points[i].overrides;
    if (keep) {
      sub.output_dir = ctx.out.path() / "runs" / folder_name(points[i].name);
      ov.push_back("output.plots=false");
    }
    if (i > 0) {
      const fs::path start = keep ? sub.output_dir / "start.bin" : tmp;
      if (keep) fs::create_directories(sub.output_dir);
      write_start(ctx, ov, out[i - 1].final_state, start);
      sub.restart_file = start;
    }
    if (ctx.run.progress)
      std::fprintf(stderr, "[dela] %s %zu/%zu start: %s%s\n", opt.what.c_str(), i + 1,
                   points.size(), points[i].name.c_str(),
                   i > 0 ? (" (from " + points[i - 1].name + ")").c_str() : "");
    out[i] = ctx.subcase(ov, sub);
    if (out[i].failed || out[i].final_state.empty()) stopped = points[i].name;
    if (opt.on_done) opt.on_done(i, out[i]);
  }
  std::error_code ec;
  fs::remove(tmp, ec);
  return out;
}

std::vector<CaseResult> run_sweep(const AnalysisContext& ctx, const std::vector<SweepPoint>& points,
                                  const SweepOptions& opt) {
  return run_sweep(ctx.subcase, points, opt, ctx.out.enabled() ? ctx.out.path() : std::filesystem::path{},
                   ctx.run.progress);
}

std::vector<CaseResult> run_sweep(const SubcaseRunner& run, const std::vector<SweepPoint>& points,
                                  const SweepOptions& opt, const std::filesystem::path& keep_dir,
                                  bool progress) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  std::vector<CaseResult> out(points.size());
  std::mutex lock;
  std::size_t done = 0;
  const bool keep = opt.keep_runs && !keep_dir.empty();
  parallel_for(
      points.size(),
      [&](std::size_t i) {
        RunOptions sub;
        sub.progress = progress && opt.sub_progress;
        sub.progress_prefix = points[i].name + ": ";
        if (keep) {
          sub.output_dir = keep_dir / "runs" / folder_name(points[i].name);
          sub.resume = true;
        }
        std::vector<std::string> ov = points[i].overrides;
        if (keep) ov.push_back("output.plots=false");  // never one plot per sub-run
        if (progress && opt.sub_progress) {
          const std::lock_guard<std::mutex> guard(lock);
          std::fprintf(stderr, "[dela] %s %zu/%zu start: %s\n", opt.what.c_str(), i + 1,
                       points.size(), points[i].name.c_str());
        }
        const auto start = Clock::now();
        CaseResult r = run(ov, sub);
        const std::lock_guard<std::mutex> guard(lock);
        out[i] = std::move(r);
        ++done;
        if (progress) {
          const double el = std::chrono::duration<double>(Clock::now() - t0).count();
          const double own = std::chrono::duration<double>(Clock::now() - start).count();
          std::fprintf(stderr, "[dela] %s %zu/%zu done: %s%s (%.1f s, ETA %s)\n",
                       opt.what.c_str(), done, points.size(), points[i].name.c_str(),
                       out[i].failed ? " FAILED" : "", own,
                       format_hms(el * double(points.size() - done) / double(done)).c_str());
        }
        if (opt.on_done) opt.on_done(i, out[i]);
      },
      opt.threads);
  return out;
}

}  // namespace dela
