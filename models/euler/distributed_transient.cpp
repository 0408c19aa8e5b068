// euler.transient of a distributed model (issue 15; euler_transient.cpp dispatches here): the
// transient driver (history.csv of the global totals and forces, rank 0 writing), the summary
// of the final state, and the flow files of the serial run: the final state is gathered on
// rank 0, which builds the serial model of the same case for them (flow.vtu, wall_cp.csv, the
// cp cuts), so they are the serial writers' files; with [euler] vtu = pieces the ranks write
// flow.pvtu and its pieces instead of flow.vtu (distributed_output.hpp).
#include "core/errors.hpp"
#include "core/transient.hpp"
#include "euler/euler_analyses.hpp"
#include "euler/euler_config.hpp"
#include "euler/euler_output.hpp"
#ifdef DELA_MPI
#include "euler/distributed_model.hpp"
#include "euler/distributed_steady.hpp"
#endif

namespace dela::euler {

void run_distributed_transient(AnalysisContext& ctx, Model& m) {
#ifdef DELA_MPI
  auto& d = dynamic_cast<DistributedEulerModel&>(m);
  const TransientResult r = ctx.transient(d);
  ctx.result.summary["steps"] = double(r.stats.steps);
  ctx.result.summary["rhs_evals"] = double(r.stats.rhs_evals);
  if (!r.y.empty()) {
    if (!r.failed) d.summarize(r.t_reached, r.y, ctx.result.summary);
    with_global_state(ctx.cfg, d, r.t_reached, r.y, ctx.out,
                      [&](const EulerModel& e, std::span<const double> y, bool flow_vtu) {
                        if (!ctx.out.enabled()) return;
                        if (!r.failed)
                          write_cp_cuts(e, r.t_reached, y, ctx.cfg, ctx.out, ctx.result.summary);
                        if (flow_vtu) write_flow_vtu(e, r.t_reached, y, ctx.out, "flow.vtu");
                        if (e.has_walls())
                          ctx.out.write("wall_cp.csv", wall_cp_csv(e, r.t_reached, y));
                      });
  }
  plot_history(ctx, r.history, d.has_walls());
  if (r.failed) throw SolverError(r.failure, r.t_reached);
#else
  (void)ctx, (void)m;
  throw std::logic_error("a distributed Euler model in a build without MPI");
#endif
}

}  // namespace dela::euler
