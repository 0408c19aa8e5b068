// One way to run sub-cases (issue 9, item 4): sweeps, mesh studies, the LCO comparison and the
// convergence tool all hand a list of points — each a name and overrides of this case — to
// run_sweep, which runs them `threads` at a time and returns their CaseResults (summary, time
// history, final state, statistics) in point order.
//
// Progress: one line per finished point ("[dela] <what> 3/9 done: <name> (12.3 s, ETA 0:01:10)"),
// and with `sub_progress` the sub-runs' own progress lines, each prefixed by its point's name.
// Resume: with `keep_runs` every point writes its own output folder OUT/runs/<name>/ (summary,
// history, checkpoints if [run] checkpoint_dt is set). Running the same case again into the
// same OUT reads finished points back and restarts interrupted ones from their checkpoints, so
// a sweep of long runs can be stopped and continued like a single run.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/registry.hpp"

namespace dela {

struct SweepPoint {
  std::string name;                    // label in progress lines and folder name under runs/
  std::vector<std::string> overrides;  // "section.key=value" on top of this case
};

struct SweepOptions {
  std::string what = "sweep";  // progress label
  long threads = 1;            // points at a time (<= 0: one per core)
  bool sub_progress = false;   // show the sub-runs' own progress lines
  bool keep_runs = false;      // OUT/runs/<name>/ per point, resumable (needs an output folder)
  // Called (one at a time, in completion order) as each point ends, e.g. to write a partial
  // table; an exception stops the points not yet started and is re-thrown by run_sweep.
  std::function<void(std::size_t point, const CaseResult&)> on_done = {};
};

// Runs one sub-case: this case plus overrides, with the given run options.
using SubcaseRunner =
    std::function<CaseResult(const std::vector<std::string>& overrides, const RunOptions& run)>;

// Inside an analysis: sub-cases of the analysis's own case, kept under its output folder.
std::vector<CaseResult> run_sweep(const AnalysisContext& ctx, const std::vector<SweepPoint>& points,
                                  const SweepOptions& opt = {});
// Continuation (issue 18: following one LCO branch in a parameter, up and down): the points
// run one after another, and point i > 0 starts from the final state of point i - 1 instead of
// its own initial state. The start is a checkpoint at the sub-case's t0 with that state, no
// history and the sub-case's own physics, handed to it as RunOptions::restart_file
// (OUT/runs/<name>/start.bin with keep_runs, else a temporary file). Not resumable: every point
// runs (`threads` is not used). After a failed point the chain stops: the points after it are
// returned failed ("continuation stopped at ...") and not run.
std::vector<CaseResult> run_continuation(const AnalysisContext& ctx,
                                         const std::vector<SweepPoint>& points,
                                         const SweepOptions& opt = {});

// The general form (tools): `keep_dir` is where OUT/runs/ goes ("" for none); `progress` turns
// the per-point lines on.
std::vector<CaseResult> run_sweep(const SubcaseRunner& run, const std::vector<SweepPoint>& points,
                                  const SweepOptions& opt, const std::filesystem::path& keep_dir,
                                  bool progress);

}  // namespace dela
