#include "distributed_run.hpp"

#ifdef DELA_MPI
#include "parallel/collective.hpp"
#include "parallel/world.hpp"
#endif

namespace dela {

#ifdef DELA_MPI
bool output_rank() {
  const auto* w = parallel::launched_world();
  return !w || w->rank() == 0;
}

std::vector<std::string> distributed_run_problems(const Config& cfg, const AnalysisInfo& analysis,
                                                  const RunOptions& options, const Model* model) {
  const auto* w = parallel::launched_world();
  if (!w) return {};
  const std::string ranks = "mpirun with " + std::to_string(w->size()) + " ranks: ";
  std::vector<std::string> p;
  if (analysis.name != "transient" && analysis.name != "euler.transient")
    p.push_back(cfg.origin("case.analysis") + ": case.analysis: " + ranks + "analysis '" + analysis.name +
                "' is not distributed (allowed: transient, euler.transient); run it without mpirun");
  else if (model && !model->distribution())
    p.push_back(cfg.origin("case.model") + ": case.model: " + ranks + "model '" + cfg.text("case.model") +
                "' is not distributed (distributed: euler); run it without mpirun");
  if (!options.restart_file.empty() || options.resume)
    p.push_back("command line: --restart: " + ranks + "restarts of a distributed run are not implemented yet");
  if (analysis.uses_integrator && cfg.real("run.checkpoint_dt") > 0)
    p.push_back(cfg.origin("run.checkpoint_dt") + ": run.checkpoint_dt: " + ranks +
                "per-rank checkpoints are not implemented yet; give 0");
  return p;
}

void on_all_ranks(const std::function<void()>& f) {
  if (const auto* w = parallel::launched_world())
    parallel::all_or_none(*w, f);
  else
    f();
}
#else
bool output_rank() { return true; }
std::vector<std::string> distributed_run_problems(const Config&, const AnalysisInfo&, const RunOptions&,
                                                  const Model*) {
  return {};
}
void on_all_ranks(const std::function<void()>& f) { f(); }
#endif

}  // namespace dela
