// The Model <-> integrator contract (DESIGN.md, "The ODE contract").
//
//   y' = f(t, y),   f = rhs(t, y) = M^{-1} g(t, y)
//
// Any mass matrix is applied inside the model. Everything rhs needs is a function of (t, y):
// no history hidden in the model, so adaptive steps can be rejected and retried. A
// non-physical state throws RecoverableStateError (the integrator retries with a smaller
// step); any other exception is fatal and re-thrown after the solver returns.
//
// Optional capabilities, each announced by a query so integrators can refuse cleanly:
//   - IMEX split f = f_E + f_I (explicit fluid/mesh, implicit structure);
//   - a sparse Jacobian of the implicit part (or of the whole rhs) with a fixed pattern;
//   - a stable-step hint (CFL);
//   - named diagnostics (energies, probes) written to history.csv;
//   - scalar results at the end of a run (summary.json);
//   - a post-step monitor (may throw to stop the run);
//   - a "frozen" part of the rhs for the native multistage integrator: the seed paper
//     evaluates artificial dissipation only in the first two Runge-Kutta stages.
#pragma once

#include <cstdint>
#include <limits>
#include <initializer_list>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/sparse.hpp"
#include "core/state_layout.hpp"

namespace dela {

// What a summary value is, so that the research tools can tell physics from bookkeeping:
//   result     : a physical result of the run (default for an undeclared key);
//   counter    : a count (modes, evaluations, iterations), not something that converges;
//   flag       : 0/1 (found, divergence, converged);
//   diagnostic : a check on the run (energy drift, an error estimate, a duplicate of a result
//                in other units or a bracket of it).
enum class SummaryKind { result, counter, flag, diagnostic };
const char* to_string(SummaryKind k);
// nullopt if `name` is not one of result, counter, flag, diagnostic.
std::optional<SummaryKind> summary_kind_from(const std::string& name);

// Named scalar results of a run (summary.json). It behaves like std::map<std::string, double>
// (`s["key"] = value`, find, at, count, iteration in key order) and in addition carries, per
// key, its kind and the order at which it is expected to converge when a parameter is refined:
//   s["lambda_cr_lo"] = lo;  s.declare("lambda_cr_lo", SummaryKind::diagnostic);
//   s.expect_order("probe_uz", "plate_fe.n_span", 2.0);
//   s.declare_scale("W_probe", 1.0);
// Declarations may come before or after the value. Copies and merges keep them.
class Summary {
 public:
  using Values = std::map<std::string, double>;
  using iterator = Values::iterator;
  using const_iterator = Values::const_iterator;
  using value_type = Values::value_type;

  Summary() = default;
  Summary(std::initializer_list<value_type> init) : values_(init) {}

  double& operator[](const std::string& key) { return values_[key]; }
  double at(const std::string& key) const { return values_.at(key); }
  iterator find(const std::string& key) { return values_.find(key); }
  const_iterator find(const std::string& key) const { return values_.find(key); }
  std::size_t count(const std::string& key) const { return values_.count(key); }
  std::size_t erase(const std::string& key) { return values_.erase(key); }
  iterator begin() { return values_.begin(); }
  iterator end() { return values_.end(); }
  const_iterator begin() const { return values_.begin(); }
  const_iterator end() const { return values_.end(); }
  std::size_t size() const { return values_.size(); }
  bool empty() const { return values_.empty(); }
  const Values& values() const { return values_; }

  Summary& declare(const std::string& key, SummaryKind kind);
  // Declares every key in `keys` with the same kind.
  Summary& declare(std::initializer_list<const char*> keys, SummaryKind kind);
  SummaryKind kind(const std::string& key) const;  // result if undeclared
  const std::map<std::string, SummaryKind>& kinds() const { return kinds_; }

  // The size below which `key` is zero (a deflection scaled by the thickness: 1). Without a
  // declared scale the tools take the largest |value| of the runs compared.
  Summary& declare_scale(const std::string& key, double scale);
  std::optional<double> scale(const std::string& key) const;
  const std::map<std::string, double>& scales() const { return scales_; }

  // `key` is expected to converge at `order` when the option `param` (section.key) is refined.
  Summary& expect_order(const std::string& key, const std::string& param, double order);
  std::optional<double> expected_order(const std::string& key, const std::string& param) const;
  // (key, param) -> order
  const std::map<std::pair<std::string, std::string>, double>& expected_orders() const {
    return orders_;
  }

  // Values and declarations of `other` are added (other wins on equal keys).
  void merge(const Summary& other);

 private:
  Values values_;
  std::map<std::string, SummaryKind> kinds_;
  std::map<std::pair<std::string, std::string>, double> orders_;
  std::map<std::string, double> scales_;
};

struct Table;  // core/output.hpp

// Which part of f a Jacobian is requested for.
enum class RhsPart { full, explicit_part, implicit_part };

// How the native multistage integrator asks for f in one stage:
//   evaluate : the whole f (default everywhere else);
//   refresh  : the whole f, and the model stores its freezable part for this step;
//   reuse    : f with the freezable part taken from the last `refresh`.
enum class FreezeMode { evaluate, refresh, reuse };

// A model whose state is spread over MPI ranks (issue 15): each rank's state holds only the
// values it owns (ghosts are the model's own business), and the integrators build SUNDIALS'
// parallel vector over `comm` — an MPI_Comm*, opaque here so that core does not include MPI —
// so that norms, step control and stop criteria are global.
struct StateDistribution {
  const void* comm = nullptr;    // const MPI_Comm*
  std::int64_t global_size = 0;  // sum of the ranks' state sizes
  int rank = 0, ranks = 1;        // this process in the launch: its checkpoint piece
  std::string partition;          // one line naming this rank's part, kept in its checkpoint
};

// A field file of a model's state, for ParaView: `name`.vtu holding the VTK XML `text`.
struct FieldFile {
  std::string name;
  std::string text;
};

class Model {
 public:
  virtual ~Model() = default;

  // nullopt: the whole state is on this process (every model but a distributed one).
  virtual std::optional<StateDistribution> distribution() const { return std::nullopt; }

  virtual const StateLayout& layout() const = 0;
  std::size_t size() const { return layout().size(); }

  virtual void initial_state(std::span<double> y0) const = 0;

  // ydot = M^{-1} g(t, y)
  virtual void rhs(double t, std::span<const double> y, std::span<double> ydot) = 0;

  // --- IMEX split (explicit + implicit = rhs) -----------------------------------------
  virtual bool has_split() const { return false; }
  virtual void rhs_explicit(double t, std::span<const double> y, std::span<double> ydot);
  virtual void rhs_implicit(double t, std::span<const double> y, std::span<double> ydot);

  // --- Jacobian ----------------------------------------------------------------------
  // True if `jacobian(part)` is available. The pattern is fixed for the life of the model
  // and must contain the diagonal. A distributed model's (distribution()) is this rank's
  // diagonal block in local indices: nothing may couple two ranks (each factors its own block).
  virtual bool has_jacobian(RhsPart /*part*/) const { return false; }
  virtual CsrMatrix jacobian_pattern(RhsPart part) const;
  virtual void jacobian(RhsPart part, double t, std::span<const double> y, CsrMatrix& J);
  // True if rhs_implicit is affine in y, f_I = J y + g(t), with J = jacobian(implicit_part) the
  // same at every (t, y): IMEX then solves each stage with one Newton step.
  virtual bool implicit_part_is_linear() const { return false; }

  // --- Hints, diagnostics, monitors --------------------------------------------------
  virtual double stable_step(double /*t*/, std::span<const double> /*y*/) const {
    return std::numeric_limits<double>::infinity();
  }
  // The same hint for rhs_explicit alone (IMEX: what the explicit table must resolve, e.g. the
  // coupled model's fluid CFL without the implicit structure's frequency). The default, the
  // whole rhs's hint, is never less restrictive.
  virtual double explicit_stable_step(double t, std::span<const double> y) const { return stable_step(t, y); }
  // Name and unit of the time column of history.csv ("t [s]"; nondimensional models: "tau [-]").
  virtual std::string time_label() const { return "t [s]"; }
  // Column names for history.csv, each with its unit in brackets: "E_tot [J]".
  virtual std::vector<std::string> diagnostic_names() const { return {}; }
  virtual void diagnostics(double /*t*/, std::span<const double> /*y*/,
                           std::span<double> /*out*/) const {}
  // Scalars describing the final state (e.g. l2_error against an exact solution).
  virtual void summarize(double /*t*/, std::span<const double> /*y*/, Summary& /*s*/) const {}
  // Scalars derived from the recorded history (the rows a restart restored included), so a
  // restarted run reports the statistics of the uninterrupted one; called after summarize.
  virtual void summarize_history(const Table& /*history*/, Summary& /*s*/) const {}
  // Called after every accepted output step; may throw SolverError to stop the run.
  virtual void post_step(double /*t*/, std::span<const double> /*y*/) {}
  // The model's field files at (t, y) (the coupled model: its fluid and its plate), which the
  // transient analysis writes for the final (or last good) state and every run.fields_dt
  // (core/field_series.hpp); none by default. A distributed model's is collective: every rank
  // calls it with its part of y, and the files come back on the output rank (rank 0) only.
  virtual std::vector<FieldFile> field_files(double /*t*/, std::span<const double> /*y*/) const { return {}; }

  // --- Frozen part for the native multistage integrator ------------------------------
  virtual bool has_freezable_part() const { return false; }
  virtual void rhs_staged(double t, std::span<const double> y, std::span<double> ydot,
                          FreezeMode /*mode*/) {
    rhs(t, y, ydot);
  }
};

}  // namespace dela
