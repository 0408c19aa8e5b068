// euler.steady: steady state by local time stepping. The pseudo-time system
//   dŪ_i/dtau = dt_i g_i(Ū),   dt_i = V_i / sum_{edges of i} lambda_e   (CFL 1 per node)
// has the steady states of the model and is advanced by the case's integrator with step
// [integrator] cfl (the native 4-stage scheme with frozen dissipation by default), so every
// node moves at its own stability limit. Stops when the density residual
//   R = sqrt(mean_i (g_rho,i / V_i)^2)
// has dropped by `residual_drop` from its first value, or when CL, CD and CM changed by less
// than `force_tol` over the last `force_window` iterations (walls only), or at
// `max_iterations` (a SolverError: exit 2 with the state reached written).
// Optional implicit residual smoothing (`irs_epsilon` > 0, `irs_sweeps` Jacobi sweeps;
// residual_smoothing.hpp) smooths the per-iteration change of W, dt_i g_i / V_i, and steps
// V_i times the smoothed change: same steady state, a larger stable CFL number.
// `freeze_switch_after = N` keeps the pressure switch nu of iteration N (a limit cycle of the
// switch stalls the M6 run); the state reached then solves R(W; nu(W_N)) = 0. With
// `refreeze_switch = K`, each time the residual has dropped the switch is recomputed from the
// converged state and the run goes on to the same residual level, K times at most, so the
// fixed point nu_{k+1} = nu(W(nu_k)) is approached: switch_refreeze.csv lists per stage the
// change max |nu_{k+1} - nu_k|, CL, CD, CM and the section loads c_n of the cuts.
// `checkpoint_every = N` writes steady_checkpoint.bin every N iterations and `restart_from`
// continues from one, bit for bit (steady_checkpoint.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <type_traits>

#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/options.hpp"
#include "core/plot.hpp"
#include "euler/distributed_steady.hpp"
#include "euler/euler_analyses.hpp"
#include "euler/euler_output.hpp"
#include "euler/gas.hpp"
#include "euler/residual_smoothing.hpp"
#include "euler/steady_checkpoint.hpp"
#include "euler/symmetry.hpp"
#include "fem/p1_geometry.hpp"

namespace dela::euler {

namespace {

// The model's rhs scaled by the local time steps (a function of the state: no hidden history).
// M: EulerModel, or DistributedEulerModel on MPI ranks (distributed_steady.hpp).
template <class M>
class LocalTimeStepping final : public Model {
 public:
  LocalTimeStepping(M& m, double irs_eps, int irs_sweeps)
      : m_(m), irs_eps_(irs_eps), irs_sweeps_(irs_sweeps) {}
  std::optional<StateDistribution> distribution() const override { return m_.distribution(); }
  // Strong symmetry: the rate of the momentum normal to the symmetry plane is removed at its
  // dofs (unit normals per dof, zero elsewhere), so a tangent state stays tangent.
  void set_projection(std::vector<double> nhat) { nhat_ = std::move(nhat); }
  const StateLayout& layout() const override { return m_.layout(); }
  void initial_state(std::span<double> y0) const override { m_.initial_state(y0); }
  void rhs(double t, std::span<const double> y, std::span<double> f) override {
    rhs_staged(t, y, f, FreezeMode::evaluate);
  }
  bool has_freezable_part() const override { return m_.has_freezable_part(); }
  void rhs_staged(double t, std::span<const double> y, std::span<double> f, FreezeMode mode) override {
    m_.rhs_staged(t, y, f, mode);
    steps_after_rhs(m_, t, y, dt_);
    const auto b = m_.fluid_block();
    const std::size_t nv = b.components;
    for (std::size_t i = 0; i < b.count; ++i)
      for (std::size_t k = 0; k < nv; ++k) f[b.index(i, k)] *= dt_[i];
    if (!nhat_.empty()) project_normal_momentum(f);
    if (irs_eps_ > 0) {
      // Smooth the change of W (dt_i g_i / V_i), not of the mass-weighted unknowns: nodes of
      // different volume (boundaries, graded meshes) must not exchange increments of V W.
      const auto V = m_.volume_block().view(y);
      for (std::size_t i = 0; i < b.count; ++i)
        for (std::size_t k = 0; k < nv; ++k) f[b.index(i, k)] /= V[i];
      smooth_change(m_, int(nv), irs_eps_, irs_sweeps_, b.view(f), irs_work_);
      for (std::size_t i = 0; i < b.count; ++i)
        for (std::size_t k = 0; k < nv; ++k) f[b.index(i, k)] *= V[i];
    }
  }
  double stable_step(double, std::span<const double>) const override { return 1.0; }
  void project_normal_momentum(std::span<double> f) const { remove_normal_momentum(m_.fluid_block(), nhat_, f); }

 private:
  M& m_;
  double irs_eps_;
  int irs_sweeps_;
  std::vector<double> dt_, irs_work_, nhat_;
};

// The `count` dofs of largest |g_rho / V| (the stall's location): residual_nodes.csv.
std::string worst_nodes_csv(EulerModel& m, std::span<const double> y, std::vector<double>& f, long count) {
  f.resize(y.size());
  m.rhs(0.0, y, f);
  const auto b = m.fluid_block();
  const auto V = m.volume_block().view(y);
  std::vector<std::pair<double, long>> r;
  for (std::size_t i = 0; i < b.count; ++i) r.push_back({std::abs(f[b.index(i, 0)] / V[i]), long(i)});
  const std::size_t k = std::min<std::size_t>(std::size_t(count), r.size());
  std::partial_sort(r.begin(), r.begin() + long(k), r.end(), std::greater<>());
  std::vector<int> node(b.count, -1);
  for (std::size_t n = 0; n < m.mesh().num_nodes(); ++n) node[std::size_t(m.mesh().dof[n])] = int(n);
  std::vector<double> W;
  m.recover(0.0, y, W);
  const int d = m.dim(), nv = d + 2;
  std::string s = "# the dofs of largest density residual |g_rho / V| (euler.steady worst_nodes)\nresidual,boundary";
  for (int r2 = 0; r2 < d; ++r2) s += std::string(",") + char('x' + r2);
  s += ",rho,p\n";
  char buf[64];
  for (std::size_t j = 0; j < k; ++j) {
    const long i = r[j].second;
    std::snprintf(buf, sizeof buf, "%.6e,%d", r[j].first, m.graph().bdof_index[std::size_t(i)] >= 0 ? 1 : 0);
    s += buf;
    for (int r2 = 0; r2 < d; ++r2) {
      std::snprintf(buf, sizeof buf, ",%.6f", m.mesh().x[std::size_t(node[std::size_t(i)] * d + r2)]);
      s += buf;
    }
    std::snprintf(buf, sizeof buf, ",%.6f,%.6f\n", W[std::size_t(i * nv)], pressure(d, m.setup().gamma, &W[std::size_t(i * nv)]));
    s += buf;
  }
  return s;
}

template <class M>
double density_residual(M& m, std::span<const double> y, std::vector<double>& f) {
  f.resize(y.size());
  m.rhs(0.0, y, f);
  const auto b = m.fluid_block();
  const auto V = m.volume_block().view(y);
  double s = 0.0;
  for (std::size_t i = 0; i < b.count; ++i) {
    const double r = f[b.index(i, 0)] / V[i];
    s += r * r;
  }
  return std::sqrt(global_sum(m, s) / global_sum(m, double(b.count)));
}

}  // namespace

// [euler_steady]
struct SteadyOptions {
  long max_iterations = 20000;
  double residual_drop = 1e-8, force_tol = 0.0;
  long force_window = 200, check_every = 10;
  double irs_epsilon = 0.0;
  int irs_sweeps = 2;
  long worst_nodes = 0, freeze_switch_after = 0, refreeze_switch = 0, checkpoint_every = 0;
  bool strong_symmetry = false;
  std::string restart_from;

  template <class B>
  static void bind(B& b) {
    using O = SteadyOptions;
    b.section("euler_steady", "euler.steady: steady state by local time stepping")
        .integer("max_iterations", &O::max_iterations, "pseudo-time iterations at most", Range::at_least(1))
        .real("residual_drop", &O::residual_drop, "stop when the density residual fell by this factor", Range::open(0.0, 1.0))
        .real("force_tol", &O::force_tol, "stop when CL, CD, CM changed by less than this over force_window (0: off)",
              Range::non_negative())
        .integer("force_window", &O::force_window, "iterations over which forces must have settled", Range::at_least(2))
        .integer("check_every", &O::check_every, "iterations between residual evaluations", Range::at_least(1))
        .real("irs_epsilon", &O::irs_epsilon, "implicit residual smoothing coefficient eps of (1 - eps grad^2) R' = R (0: off)",
              Range::non_negative())
        .integer("irs_sweeps", &O::irs_sweeps, "Jacobi sweeps of the implicit residual smoothing", Range::closed(1, 100))
        .integer("freeze_switch_after", &O::freeze_switch_after,
                 "keep the pressure switch fixed after this many iterations (0: never; a diagnostic)",
                 Range::non_negative())
        .integer("refreeze_switch", &O::refreeze_switch,
                 "after each convergence with the frozen switch, recompute it from the state and converge "
                 "again, this many times at most (switch_refreeze.csv; needs freeze_switch_after)",
                 Range::non_negative())
        .flag("strong_symmetry", &O::strong_symmetry,
              "remove the momentum rate normal to symmetry planes at their dofs (the state starts tangent)")
        .integer("worst_nodes", &O::worst_nodes,
                 "write residual_nodes.csv with this many dofs of largest density residual (0: none)",
                 Range::non_negative())
        .integer("checkpoint_every", &O::checkpoint_every,
                 "write steady_checkpoint.bin every this many iterations (0: never; euler/steady_checkpoint.hpp)",
                 Range::non_negative())
        .text("restart_from", &O::restart_from, "continue from this steady_checkpoint.bin (empty: start afresh)");
  }
};

void declare_steady_options(Schema& s) {
  declare_options<SteadyOptions>(s);
  s.retire_section("euler.steady", "euler_steady");
}

// Before anything runs (nothing written): option combinations the run loop cannot honour.
void check_euler_steady(const Config& c) {
  check_euler_model(c);
  const auto o = read_options<SteadyOptions>(c);
  if (o.refreeze_switch > 0 && o.freeze_switch_after == 0)
    c.fail("euler_steady.refreeze_switch", "needs euler_steady.freeze_switch_after > 0");
  if (!o.restart_from.empty() && o.refreeze_switch > 0)
    c.fail("euler_steady.restart_from", "not with euler_steady.refreeze_switch (its stage table is not checkpointed)");
  if (!o.restart_from.empty() && !std::filesystem::is_regular_file(o.restart_from))
    c.fail("euler_steady.restart_from", "no such file: " + o.restart_from);
}

namespace {

// convergence.csv/.png, flow.vtu and wall_cp.csv of the state reached.
void write_steady_outputs(AnalysisContext& ctx, const EulerModel& e, std::span<const double> y, Table& hist,
                          const std::string& reason, bool flow_vtu) {
  if (ctx.out.enabled()) {
    hist.notes.push_back("stop: " + reason);
    ctx.out.write("convergence.csv", hist.csv());
    PlotSpec p;
    p.title = "euler.steady: " + ctx.cfg.text("case.title");
    p.xlabel = "iteration";
    p.ylabel = "log10 residual, CL, CD, CM";
    const auto itc = hist.column(0);
    for (std::size_t j = 1; j < 5; ++j)
      if (j == 1 || e.has_walls()) p.series.push_back({hist.columns[j], itc, hist.column(j), "-"});
    plot_png(ctx.out.file("convergence.png"), p);
    if (flow_vtu) write_flow_vtu(e, 0.0, y, ctx.out, "flow.vtu");
    if (e.has_walls()) ctx.out.write("wall_cp.csv", wall_cp_csv(e, 0.0, y));
  }
}

// One row of switch_refreeze.csv: the stage's converged state (forces and cut loads) and the
// change of the switch it was converged with.
void add_stage_row(Table& t, const EulerModel& e, std::span<const double> y, const Config& c, long stage, long it,
                   double dnu_max, double dnu_rms, double rel_after, double rel, const Forces& F) {
  const CutOptions co = cut_options(c);
  std::vector<CpCut> cuts;
  if (!co.eta.empty() && e.dim() == 3) cuts = wing_cp_cuts(e, 0.0, y, co);
  if (t.columns.empty()) {
    t.columns = {"refreeze [-]", "iteration [-]", "switch_change_max [-]", "switch_change_rms [-]",
                 "log10_residual_after_refreeze [-]", "log10_residual [-]", "CL [-]", "CD [-]", "CM [-]"};
    for (std::size_t k = 0; k < cuts.size(); ++k) t.columns.push_back("c_n_" + std::to_string(k + 1) + " [-]");
    t.notes = {"euler.steady refreeze_switch: per stage the converged state with the switch nu_k",
               "switch_change: |nu_k - nu_(k-1)| over the dofs (0 for the first freeze)",
               "log10_residual_after_refreeze: the residual of the previous stage's state with nu_k"};
  }
  std::vector<double> row = {double(stage), double(it), dnu_max, dnu_rms, stage > 0 ? std::log10(std::max(rel_after, 1e-300)) : 0.0,
                             std::log10(std::max(rel, 1e-300)), F.cl, F.cd, F.cm};
  for (const auto& cut : cuts) row.push_back(cut.c_n);
  t.add_row(row);
}

template <class M>
void run_steady(AnalysisContext& ctx, M& e) {
  const Config& c = ctx.cfg;
  const auto o = read_options<SteadyOptions>(c);
  check_distributed_smoothing(c, e, o.irs_epsilon, o.irs_sweeps);
  LocalTimeStepping<M> lts(e, o.irs_epsilon, o.irs_sweeps);
  const long max_it = o.max_iterations, window = o.force_window, every = o.check_every;
  const double drop = o.residual_drop, ftol = o.force_tol;
  // [integrator] belongs to the integrators (not visible to models): read by key.
  const double cfl = c.real("integrator.cfl") > 0 ? c.real("integrator.cfl") : c.real("integrator.dt");
  if (!(cfl > 0)) c.fail("integrator.cfl", "euler.steady needs a pseudo-time CFL number ([integrator] cfl or dt > 0)");

  std::vector<double> y(e.size()), f;
  e.initial_state(y);
  if constexpr (std::is_same_v<M, EulerModel>) {
    if (o.strong_symmetry) {
      lts.set_projection(symmetry_normals(e));
      lts.project_normal_momentum(e.fluid_block().view(std::span<double>(y)));
    }
  } else {
    // The symmetry normals, the switch freeze and the worst-node table read the serial mesh
    // and model (not yet written for the distributed one).
    auto refuse = [&](bool used, const char* key) {
      if (used) c.fail(key, "serial runs only: not available on MPI ranks yet");
    };
    refuse(o.strong_symmetry, "euler_steady.strong_symmetry");
    refuse(o.freeze_switch_after > 0, "euler_steady.freeze_switch_after");
    refuse(o.refreeze_switch > 0, "euler_steady.refreeze_switch");
    refuse(o.worst_nodes > 0, "euler_steady.worst_nodes");
    refuse(o.checkpoint_every > 0, "euler_steady.checkpoint_every");
    refuse(!o.restart_from.empty(), "euler_steady.restart_from");
  }
  auto integ = ctx.make_integrator();
  ctx.result.integrator = integ->describe();
  integ->init(lts, 0.0, y, cfl);
  Table hist;
  hist.columns = {"iteration [-]", "log10_residual [-]", "CL [-]", "CD [-]", "CM [-]", "wall [s]"};
  hist.notes = {"euler.steady convergence: density residual sqrt(mean (g_rho/V)^2) relative to the first",
                "CL, CD, CM from the wall pressure (0 without walls)",
                "wall: seconds since the first iteration started (the M6 time-to-CL figure of the README)"};
  double r0 = 0.0;
  long it_start = 1;
  std::optional<SteadyCheckpoint> restart;
  if constexpr (std::is_same_v<M, EulerModel>)
    if (!o.restart_from.empty()) restart = load_steady_checkpoint(o.restart_from, c, e);
  if (restart) {
    // The state, switch, r0 and history of the checkpoint (steady_checkpoint.hpp).
    std::copy(restart->y.begin(), restart->y.end(), y.begin());
    integ->init(lts, double(restart->iteration) * cfl, y, cfl);
    r0 = restart->r0, it_start = restart->iteration + 1;
  } else {
    r0 = density_residual(e, y, f);
  }
  auto forces = [&] {
    if (!e.has_walls()) return Forces{};
    return e.forces(0.0, y);
  };
  if (restart) {
    hist.rows = restart->history.rows;
    if constexpr (std::is_same_v<M, EulerModel>) {
      // Frozen at the checkpoint: keep its switch (a live one is recomputed in the next rhs).
      e.freeze_pressure_switch(o.freeze_switch_after > 0 && restart->iteration > o.freeze_switch_after);
      e.set_pressure_switch(restart->nu);
    }
  } else {
    const Forces F = forces();
    hist.add_row({0.0, 0.0, F.cl, F.cd, F.cm, 0.0});
  }
  std::vector<std::array<double, 3>> fh;
  Table stages;  // switch_refreeze.csv
  long refreezes = 0;
  double dnu_max = 0.0, dnu_rms = 0.0, rel_after = 0.0;
  bool converged = false;
  std::string reason = "max_iterations";
  long it = 0;
  double rel = 1.0;
  const auto w0 = std::chrono::steady_clock::now();
  auto last = w0;
  int stop_signal = 0;
  try {
    for (it = it_start; it <= max_it; ++it) {
      // SIGINT/SIGTERM: stop here, write what exists (on ranks: agreed by all, distributed_steady.hpp)
      if (const int sig = agreed_interrupt(e)) throw Interrupted(sig, double(it));
      if constexpr (std::is_same_v<M, EulerModel>)
        if (o.freeze_switch_after > 0) e.freeze_pressure_switch(it > o.freeze_switch_after);
      integ->advance(double(it) * cfl, y);
      const Forces F = forces();
      fh.push_back({F.cl, F.cd, F.cm});
      if (it % every == 0 || it == max_it) {
        rel = r0 > 0 ? density_residual(e, y, f) / r0 : 0.0;
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
        hist.add_row({double(it), std::log10(std::max(rel, 1e-300)), F.cl, F.cd, F.cm, wall});
        if (!std::isfinite(rel)) throw SolverError("euler.steady: residual not finite", double(it));
        if (rel <= drop) {
          if constexpr (std::is_same_v<M, EulerModel>) {
            if (o.refreeze_switch > 0) {
              add_stage_row(stages, e, y, c, refreezes, it, dnu_max, dnu_rms, rel_after, rel, F);
              if (refreezes < o.refreeze_switch && it > o.freeze_switch_after) {
                // Recompute nu at the converged state (one unfrozen evaluation), then keep it.
                const std::vector<double> nu_old = e.pressure_switch_values();
                e.freeze_pressure_switch(false);
                rel_after = density_residual(e, y, f) / r0;
                rel = rel_after;  // what the progress line shows until the next check
                e.freeze_pressure_switch(true);
                const auto& nu = e.pressure_switch_values();
                dnu_max = 0.0, dnu_rms = 0.0;
                for (std::size_t i = 0; i < nu.size(); ++i) {
                  const double d = std::abs(nu[i] - nu_old[i]);
                  dnu_max = std::max(dnu_max, d), dnu_rms += d * d;
                }
                dnu_rms = std::sqrt(dnu_rms / double(std::max<std::size_t>(nu.size(), 1)));
                ++refreezes;
                continue;
              }
            }
          }
          converged = true, reason = "residual_drop";
          break;
        }
        if (ftol > 0 && e.has_walls() && long(fh.size()) > window) {
          double dmax = 0.0;
          for (std::size_t j = fh.size() - std::size_t(window); j < fh.size(); ++j)
            for (int k = 0; k < 3; ++k) dmax = std::max(dmax, std::abs(fh[j][std::size_t(k)] - fh.back()[std::size_t(k)]));
          if (dmax < ftol) {
            converged = true, reason = "forces_settled";
            break;
          }
        }
      }
      const auto now = std::chrono::steady_clock::now();
      if (ctx.run.progress && std::chrono::duration<double>(now - last).count() > 2.0) {
        last = now;
        std::fprintf(stderr, "[dela] euler.steady iteration %ld  log10(residual) = %.2f  CL = %.5f  CD = %.5f\n", it,
                     std::log10(std::max(rel, 1e-300)), F.cl, F.cd);
      }
      if constexpr (std::is_same_v<M, EulerModel>)
        if (o.checkpoint_every > 0 && it % o.checkpoint_every == 0 && ctx.out.enabled())
          save_steady_checkpoint(ctx.out.durable_file("steady_checkpoint.bin"), c, e,
                                 SteadyCheckpoint{it, r0, y, e.pressure_switch_values(), hist});
    }
  } catch (const SolverError& err) {
    ctx.result.failed = true;
    ctx.result.failure = err.what();
  } catch (const RecoverableStateError& err) {  // no smaller step to retry in pseudo-time
    ctx.result.failed = true;
    ctx.result.failure = std::string("euler.steady: non-physical state: ") + err.what();
  } catch (const Interrupted& i) {
    stop_signal = i.signal();
  }
  ctx.result.stats = integ->stats();
  ctx.result.final_state = y;
  ctx.result.t_reached = double(std::min(it, max_it));
  Summary& s = ctx.result.summary;
  s["iterations"] = double(std::min(it, max_it));
  s["log10_residual"] = std::log10(std::max(rel, 1e-300));
  s["converged"] = converged ? 1.0 : 0.0;
  e.summarize(0.0, y, s);
  if constexpr (std::is_same_v<M, EulerModel>) {
    if (o.refreeze_switch > 0) {
      // A stage cut short (interrupt, max_iterations) is listed too: its residual says so.
      if (!converged && refreezes > 0 && !ctx.result.failed)
        add_stage_row(stages, e, y, c, refreezes, std::min(it, max_it), dnu_max, dnu_rms, rel_after, rel, forces());
      s["switch_refreezes"] = double(refreezes);
      s["switch_change_max"] = dnu_max;
      if (ctx.out.enabled() && !stages.rows.empty()) ctx.out.write("switch_refreeze.csv", stages.csv());
    }
    e.freeze_pressure_switch(false);
    if (o.worst_nodes > 0 && ctx.out.enabled() && !ctx.result.failed)
      ctx.out.write("residual_nodes.csv", worst_nodes_csv(e, y, f, o.worst_nodes));
  }
  const std::string stop = stop_signal ? "interrupted" : ctx.result.failed ? "failed" : reason;
  with_global_state(c, e, 0.0, y, ctx.out, [&](const EulerModel& se, std::span<const double> yg, bool flow_vtu) {
    write_cp_cuts(se, 0.0, yg, ctx.cfg, ctx.out, s);
    write_steady_outputs(ctx, se, yg, hist, stop, flow_vtu);
  });
  if (stop_signal) throw Interrupted(stop_signal, ctx.result.t_reached);
  if (ctx.result.failed) throw SolverError(ctx.result.failure, ctx.result.t_reached);
  if (!converged)
    throw SolverError("euler.steady: not converged in " + std::to_string(max_it) + " iterations (log10 residual " +
                          std::to_string(std::log10(std::max(rel, 1e-300))) + ")",
                      double(max_it));
}

}  // namespace

void run_euler_steady(AnalysisContext& ctx) {
  auto model = ctx.make_model();
#ifdef DELA_MPI
  if (model->distribution()) return run_steady(ctx, dynamic_cast<DistributedEulerModel&>(*model));
#endif
  run_steady(ctx, as_euler(*model));
}

}  // namespace dela::euler
