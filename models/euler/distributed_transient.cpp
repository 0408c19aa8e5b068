// euler.transient of a distributed model (issue 15; euler_transient.cpp dispatches here): the
// transient driver (history.csv of the global totals and forces, rank 0 writing), the summary
// of the final state, the history plot. Not yet: flow.vtu, wall_cp.csv and the cp cuts, which
// need the state gathered on rank 0 (README, issue 15).
#include "core/errors.hpp"
#include "core/plot.hpp"
#include "core/transient.hpp"
#include "euler/euler_analyses.hpp"

namespace dela::euler {

void run_distributed_transient(AnalysisContext& ctx, Model& m) {
  const TransientResult r = ctx.transient(m);
  if (!r.failed) m.summarize(r.t_reached, r.y, ctx.result.summary);
  ctx.result.summary["steps"] = double(r.stats.steps);
  ctx.result.summary["rhs_evals"] = double(r.stats.rhs_evals);
  if (ctx.out.enabled() && r.history.rows.size() > 1) {
    PlotSpec spec;
    spec.title = ctx.cfg.text("case.title");
    spec.xlabel = r.history.columns[0];
    const auto t = r.history.column(0);
    for (std::size_t j = 1; j < r.history.columns.size(); ++j)
      spec.series.push_back({r.history.columns[j], t, r.history.column(j), "-"});
    plot_png(ctx.out.file("history.png"), spec);
  }
  if (r.failed) throw SolverError(r.failure, r.t_reached);
}

}  // namespace dela::euler
