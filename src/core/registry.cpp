#include "core/registry.hpp"

#include "core/errors.hpp"

namespace dela {

IntegratorStats& IntegratorStats::operator+=(const IntegratorStats& o) {
  for (const auto c : kStatCounters) this->*c += o.*c;
  wall_s += o.wall_s;
  return *this;
}

namespace {

template <class Map>
std::vector<std::string> keys(const Map& m) {
  std::vector<std::string> k;
  for (const auto& [name, _] : m) k.push_back(name);
  return k;
}

template <class Map>
const typename Map::mapped_type& lookup(const Map& m, const std::string& name,
                                        const std::string& what, const std::string& where,
                                        const std::string& key) {
  auto it = m.find(name);
  if (it != m.end()) return it->second;
  const auto names = keys(m);
  std::string msg = "unknown " + what + " '" + name + "'; allowed: {";
  for (std::size_t i = 0; i < names.size(); ++i) msg += (i ? ", " : "") + names[i];
  msg += "}";
  const std::string near = closest_match(name, names);
  if (!near.empty()) msg += "; did you mean '" + near + "'?";
  throw InputError(where, key, msg);
}

}  // namespace

void Registry::add_model(ModelInfo info) {
  if (models_.count(info.name)) throw std::logic_error("model registered twice: " + info.name);
  info.module = module_;
  models_[info.name] = std::move(info);
}

void Registry::add_analysis(AnalysisInfo info) {
  if (analyses_.count(info.name))
    throw std::logic_error("analysis registered twice: " + info.name);
  info.module = module_;
  analyses_[info.name] = std::move(info);
}

void Registry::set_integrators(IntegratorFamily family) { integrators_ = std::move(family); }

void Registry::add_nonlinear_solver(const std::string& name,
                                    std::function<std::unique_ptr<NonlinearSolver>()> make) {
  nonlinear_[name] = std::move(make);
}

const ModelInfo& Registry::model(const std::string& name, const std::string& where,
                                 const std::string& key) const {
  return lookup(models_, name, "model", where, key);
}

const AnalysisInfo& Registry::analysis(const std::string& name, const std::string& where,
                                       const std::string& key) const {
  return lookup(analyses_, name, "analysis", where, key);
}

const IntegratorFamily& Registry::integrators() const {
  if (!integrators_) throw std::logic_error("no integrator module registered");
  return *integrators_;
}

std::unique_ptr<NonlinearSolver> Registry::nonlinear_solver(const std::string& name) const {
  auto it = nonlinear_.find(name);
  if (it == nonlinear_.end()) throw std::logic_error("no nonlinear solver '" + name + "'");
  return it->second();
}

std::vector<std::string> Registry::model_names() const { return keys(models_); }
std::vector<std::string> Registry::analysis_names() const { return keys(analyses_); }

// --- AnalysisContext ------------------------------------------------------------------

std::unique_ptr<Model> AnalysisContext::make_model() const {
  if (prebuilt_model) return std::move(prebuilt_model);
  const std::string& name = cfg.text("case.model");
  return registry.model(name, cfg.origin("case.model"), "case.model").make(cfg);
}

std::unique_ptr<Integrator> AnalysisContext::make_integrator() const {
  return registry.integrators().make(cfg);
}

std::unique_ptr<NonlinearSolver> AnalysisContext::make_nonlinear_solver(
    const std::string& name) const {
  return registry.nonlinear_solver(name);
}

TransientResult AnalysisContext::transient(Model& model, const OutputObserver& observer) const {
  TransientOptions opt = TransientOptions::from(cfg);
  if (!run.progress) opt.progress_s = 0.0;
  opt.progress_prefix = run.progress_prefix;
  // Every rank of a distributed model writes its own piece; the output folder is rank 0's.
  if (opt.checkpoint_dt > 0.0 && (out.enabled() || (model.distribution() && !run.output_dir.empty())))
    opt.checkpoint_file = checkpoint_piece(
        out.enabled() ? out.durable_file("checkpoint.bin") : run.output_dir / "checkpoint.bin", model);
  std::optional<Checkpoint> restart;
  if (!run.restart_file.empty()) {  // a distributed run's: this rank's piece (app/distributed_run)
    restart = Checkpoint::load(run.restart_file, model);
    check_restart(*restart, cfg, opt, run.restart_file.string());
  }
  auto integrator = make_integrator();
  TransientResult r = integrate(model, *integrator, opt, restart, observer);
  result.integrator = integrator->describe();
  if (out.enabled()) out.write("history.csv", r.history.csv());
  result.final_state = r.y;
  result.history = r.history;
  result.stats = r.stats;
  result.t_reached = r.t_reached;
  result.failed = r.failed;
  result.failure = r.failure;
  result.summary["t_reached"] = r.t_reached;
  result.summary.declare("t_reached", SummaryKind::diagnostic);
  if (r.interrupt_signal) throw Interrupted(r.interrupt_signal, r.t_reached);
  return r;
}

std::map<std::string, Schema> module_schemas(const Registry& reg) {
  std::map<std::string, Schema> out;
  reg.integrators().declare(out["core"]);
  TransientOptions::declare(out["core"]);
  for (const auto& [name, m] : reg.models())
    if (m.declare) m.declare(out[m.module]);
  for (const auto& [name, a] : reg.analyses())
    if (a.declare) a.declare(out[a.module]);
  return out;
}

}  // namespace dela
