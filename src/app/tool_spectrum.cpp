// dela spectrum: see tools.hpp for the operator, the scaling and the step limits.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/plot.hpp"
#include "core/transient.hpp"
#include "integrators/butcher_tables.hpp"
#include "tool_common.hpp"
#include "tools.hpp"

namespace dela::tools {

namespace {

constexpr double kEps = 1e-7;  // relative perturbation of the largest scaled entry
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_spec(const SpectrumSpec& s) {
  if (s.part != "whole" && s.part != "explicit")
    throw InputError("command line", "--part", "must be whole or explicit, not '" + s.part + "'");
  if (s.krylov < 2 || s.krylov > 1000)
    throw InputError("command line", "--krylov", "must be an integer in [2, 1000]");
  if (s.restarts < 1 || s.restarts > 100)
    throw InputError("command line", "--restarts", "must be an integer in [1, 100]");
  if (s.count < 1 || s.count > s.krylov)
    throw InputError("command line", "--count",
                     "must be an integer in [1, krylov = " + std::to_string(s.krylov) + "]");
}

// The explicit table of a table name: ERK and dela's own as they are, an IMEX DIRK by its
// ERK partner.
butcher::Table explicit_table(const std::string& name) {
  const auto& own = butcher::dela_explicit_names();
  if (std::count(own.begin(), own.end(), name)) return butcher::dela_table(name);
  const auto& erk = butcher::arkode_erk_names();
  if (std::count(erk.begin(), erk.end(), name)) return butcher::load_arkode(name);
  const auto& imex = butcher::arkode_imex_names();
  if (std::count(imex.begin(), imex.end(), name))
    return butcher::load_arkode(butcher::imex_partner(name));
  throw InputError(
      "command line", "--tables",
      "'" + name +
          "' is not an explicit table (ARKODE ERK, SEBER_BENDIKSEN_4STAGE, CLASSICAL_RK4_4) "
          "or an IMEX pair's DIRK name (dela tables lists them)");
}

// Typical size of each state entry: the largest |y| over its block component, 1 if zero.
std::vector<double> entry_scales(const StateLayout& layout, const std::vector<double>& y) {
  std::vector<double> s(y.size(), 1.0);
  for (const auto& b : layout.blocks()) {
    const std::size_t nc = b.components.empty() ? 1 : b.components.size();
    for (std::size_t c = 0; c < nc; ++c) {
      double m = 0;
      for (std::size_t i = b.offset + c; i < b.offset + b.size; i += nc)
        m = std::max(m, std::abs(y[i]));
      for (std::size_t i = b.offset + c; i < b.offset + b.size; i += nc) s[i] = m > 0 ? m : 1.0;
    }
  }
  return s;
}

class ScaledJacobian {
 public:
  ScaledJacobian(Model& model, bool explicit_part, double t, std::vector<double> y)
      : model_(model),
        explicit_(explicit_part),
        t_(t),
        y_(std::move(y)),
        yp_(y_),
        f0_(y_.size()),
        f1_(y_.size()) {
    s_ = entry_scales(model.layout(), y_);
    eval(y_, f0_);
    for (double v : f0_)
      if (!std::isfinite(v))
        throw SolverError("spectrum: the right-hand side at the state is not finite", t_);
  }
  // w = S^-1 J S v
  void apply(const Eigen::VectorXd& v, Eigen::VectorXd& w) {
    const double vmax = v.cwiseAbs().maxCoeff();
    w.setZero(v.size());
    if (!(vmax > 0)) return;
    const double h = kEps / vmax;
    for (std::size_t i = 0; i < y_.size(); ++i) yp_[i] = y_[i] + h * s_[i] * v(Eigen::Index(i));
    eval(yp_, f1_);
    for (std::size_t i = 0; i < y_.size(); ++i)
      w(Eigen::Index(i)) = (f1_[i] - f0_[i]) / (h * s_[i]);
  }
  long evals() const { return evals_; }

 private:
  void eval(const std::vector<double>& y, std::vector<double>& f) {
    ++evals_;
    if (explicit_)
      model_.rhs_explicit(t_, y, f);
    else
      model_.rhs(t_, y, f);
  }
  Model& model_;
  bool explicit_;
  double t_;
  std::vector<double> y_, yp_, f0_, f1_, s_;
  long evals_ = 0;
};

struct Ritz {
  std::complex<double> lambda;
  double residual = 0;
  Eigen::VectorXcd vector;  // in the scaled variables
};

// One Arnoldi cycle of m steps from v0 (modified Gram-Schmidt, applied twice); the Ritz pairs
// by decreasing |lambda|. A breakdown (invariant subspace) ends the cycle early, exactly.
std::vector<Ritz> arnoldi(ScaledJacobian& J, const Eigen::VectorXd& v0, int m) {
  const Eigen::Index n = v0.size();
  Eigen::MatrixXd V(n, m + 1);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m + 1, m);
  V.col(0) = v0.normalized();
  Eigen::VectorXd w;
  int k = m;
  for (int j = 0; j < m; ++j) {
    J.apply(V.col(j), w);
    for (int pass = 0; pass < 2; ++pass)
      for (int i = 0; i <= j; ++i) {
        const double h = V.col(i).dot(w);
        H(i, j) += h;
        w -= h * V.col(i);
      }
    H(j + 1, j) = w.norm();
    if (!(H(j + 1, j) > 1e-14 * H.col(j).norm())) {
      k = j + 1;
      H(j + 1, j) = 0.0;
      break;
    }
    V.col(j + 1) = w / H(j + 1, j);
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(H.topLeftCorner(k, k));
  if (es.info() != Eigen::Success)
    throw SolverError("spectrum: the Hessenberg eigenproblem did not converge", 0);
  std::vector<Ritz> out;
  for (int q = 0; q < k; ++q) {
    Ritz r;
    r.lambda = es.eigenvalues()(q);
    const Eigen::VectorXcd u = es.eigenvectors().col(q);
    const double un = u.norm();
    r.residual = std::abs(H(k, k - 1) * u(k - 1)) / (un * std::max(std::abs(r.lambda), 1e-300));
    r.vector = V.leftCols(k).cast<std::complex<double>>() * (u / un);
    out.push_back(std::move(r));
  }
  std::stable_sort(out.begin(), out.end(), [](const Ritz& a, const Ritz& b) {
    return std::abs(a.lambda) > std::abs(b.lambda);
  });
  return out;
}

// Where an eigenvector lives: the block and entity with the largest share of |u|^2.
void locate(const StateLayout& layout, const Eigen::VectorXcd& u, SpectrumEigen& e) {
  const double total = u.squaredNorm();
  double best = -1;
  for (const auto& b : layout.blocks()) {
    const std::size_t nc = b.components.empty() ? 1 : b.components.size();
    for (std::size_t ent = 0; ent * nc < b.size; ++ent) {
      double w = 0;
      for (std::size_t c = 0; c < nc; ++c) w += std::norm(u(Eigen::Index(b.offset + ent * nc + c)));
      if (w > best) best = w, e.block = b.name, e.entity = ent;
    }
  }
  e.share = total > 0 ? best / total : kNaN;
}

void write_outputs(const SpectrumSpec& spec, const SpectrumResult& r, const std::vector<butcher::Table>& tables) {
  std::ostringstream csv;
  csv << "# dela spectrum " << spec.case_file.string()
      << (spec.restart.empty() ? "" : " at " + spec.restart.string()) << ", t = " << fmt(r.t, 10)
      << "\n"
      << "# Jacobian of the "
      << (spec.part == "explicit" ? "explicit part" : "whole right-hand side")
      << "; restarted Arnoldi, " << spec.krylov << " vectors x " << spec.restarts << " cycles, "
      << r.rhs_evals << " evaluations; hint: " << r.hint_how << "\n"
      << "rank,re,im,abs,re_x_hint,im_x_hint,abs_x_hint,residual,block,entity,share\n";
  for (std::size_t k = 0; k < r.eigen.size(); ++k) {
    const auto& e = r.eigen[k];
    const double a = std::hypot(e.re, e.im), h = r.hint > 0 ? r.hint : kNaN;
    csv << k << "," << fmt(e.re, 10) << "," << fmt(e.im, 10) << "," << fmt(a, 10) << ","
        << fmt(e.re * h, 8) << "," << fmt(e.im * h, 8) << "," << fmt(a * h, 8) << ","
        << fmt(e.residual, 3) << "," << e.block << "," << e.entity << "," << fmt(e.share, 4)
        << "\n";
  }
  write_file_atomic(spec.output_dir / "spectrum.csv", csv.str());
  std::ostringstream lim;
  lim << "# largest stable step of each explicit table on the eigenvalues of spectrum.csv: h_max = "
         "min_k r(theta_k) / "
         "|lambda_k|, r the stability boundary along the eigenvalue's ray; cfl = h_max / hint\n"
      << "table,explicit_table,stages,h_max,cfl,cfl_per_stage,limiting_rank,theta_deg,radius\n";
  for (const auto& l : r.limits)
    lim << l.table << "," << l.erk << "," << l.stages << "," << fmt(l.h_max, 8) << ","
        << fmt(l.cfl, 6) << "," << fmt(l.cfl / l.stages, 6) << "," << l.limiting << ","
        << fmt(l.theta * 180.0 / M_PI, 6) << "," << fmt(l.radius, 6) << "\n";
  write_file_atomic(spec.output_dir / "stability_limits.csv", lim.str());
  if (!spec.plots || r.limits.empty()) return;
  // The eigenvalues times the step h_max of each table, with that table's stability boundary:
  // the limiting eigenvalue sits on it.
  PlotSpec p;
  p.title = "largest eigenvalues x h_max: " + spec.case_file.filename().string();
  p.xlabel = "Re(h lambda)";
  p.ylabel = "Im(h lambda)";
  for (std::size_t i = 0; i < r.limits.size(); ++i) {
    const SpectrumLimit& l = r.limits[i];
    PlotSeries eig{"eigenvalues x h_max(" + l.erk + ")", {}, {}, "o"};
    for (const auto& e : r.eigen) eig.x.push_back(e.re * l.h_max), eig.y.push_back(e.im * l.h_max);
    const butcher::Table& t = tables[i];
    PlotSeries edge{"stability boundary " + l.erk, {}, {}, "-"};
    for (int k = 0; k <= 180; ++k) {
      const double th = M_PI / 2 + M_PI * k / 180.0;
      const double rad = butcher::stability_radius(t, th);
      edge.x.push_back(rad * std::cos(th)), edge.y.push_back(rad * std::sin(th));
    }
    p.series.push_back(std::move(eig));
    p.series.push_back(std::move(edge));
  }
  plot_png(spec.output_dir / "spectrum.png", p);
}

}  // namespace

SpectrumResult spectrum(const SpectrumSpec& spec) {
  check_spec(spec);
  std::vector<butcher::Table> tables;
  for (const auto& t : spec.tables) tables.push_back(explicit_table(t));
  const Config cfg = load_study_case(spec.case_file, spec.overrides);
  const auto model = registry().models().at(cfg.text("case.model")).make(cfg);
  const bool explicit_part = spec.part == "explicit";
  if (explicit_part && !model->has_split())
    throw InputError(
        spec.case_file.string(), "case.model",
        "model '" + cfg.text("case.model") + "' has no IMEX split here: use --part whole");
  SpectrumResult res;
  std::vector<double> y(model->size());
  if (spec.restart.empty()) {
    res.t = cfg.real("run.t0");
    model->initial_state(y);
  } else {
    const Checkpoint c = Checkpoint::load(spec.restart, *model);
    // The same physics as the case (the time window does not matter: one state is analysed).
    TransientOptions window = TransientOptions::from(cfg);
    window.t0 = std::min(window.t0, c.t);
    window.t_end = std::max(window.t_end, c.t) + 1.0;
    check_restart(c, cfg, window, spec.restart.string());
    res.t = c.t;
    y = c.y;
  }
  const double hint =
      explicit_part ? model->explicit_stable_step(res.t, y) : model->stable_step(res.t, y);
  res.hint = std::isfinite(hint) && hint > 0 ? hint : 0.0;
  res.hint_how = res.hint > 0 ? std::string("the model's ") +
                                    (explicit_part ? "explicit_stable_step" : "stable_step") +
                                    " = " + fmt(res.hint, 6)
                              : "none (the model gives no stable-step hint)";
  ScaledJacobian J(*model, explicit_part, res.t, y);
  const Eigen::Index n = Eigen::Index(y.size());
  // A start vector with every entry nonzero and no structure (a fixed linear congruential
  // sequence: the same numbers on every run and thread count).
  Eigen::VectorXd v0(n);
  std::uint64_t state = 88172645463325252ull;
  for (Eigen::Index i = 0; i < n; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    v0(i) = 0.5 + double(state >> 11) * (1.0 / 9007199254740992.0);
  }
  const int m = int(std::min<Eigen::Index>(spec.krylov, n));
  StudyLog log("spectrum", std::size_t(spec.restarts));
  std::vector<Ritz> ritz;
  for (int cycle = 0; cycle < spec.restarts; ++cycle) {
    log.start(std::size_t(cycle), "Arnoldi cycle of " + std::to_string(m) + " vectors");
    ritz = arnoldi(J, v0, m);
    log.done(std::size_t(cycle), "|lambda_1| = " + fmt(std::abs(ritz.front().lambda), 6) +
                                     ", residual " + fmt(ritz.front().residual, 2));
    if (int(ritz.size()) < m || m == n) break;  // an invariant subspace or the whole space: exact
    v0 = ritz.front().vector.real() + ritz.front().vector.imag();
  }
  res.rhs_evals = J.evals();
  for (int k = 0; k < std::min<int>(spec.count, int(ritz.size())); ++k) {
    SpectrumEigen e;
    e.re = ritz[std::size_t(k)].lambda.real();
    e.im = ritz[std::size_t(k)].lambda.imag();
    e.residual = ritz[std::size_t(k)].residual;
    locate(model->layout(), ritz[std::size_t(k)].vector, e);
    res.eigen.push_back(e);
  }
  for (std::size_t i = 0; i < tables.size(); ++i) {
    SpectrumLimit l;
    l.table = spec.tables[i];
    l.erk = tables[i].name;
    l.stages = tables[i].stages;
    l.h_max = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < res.eigen.size(); ++k) {
      const std::complex<double> lam(res.eigen[k].re, res.eigen[k].im);
      if (std::abs(lam) == 0) continue;
      const double th = std::arg(lam), rad = butcher::stability_radius(tables[i], th);
      const double h = rad / std::abs(lam);
      if (h < l.h_max) l.h_max = h, l.limiting = int(k), l.theta = th, l.radius = rad;
    }
    l.cfl = res.hint > 0 ? l.h_max / res.hint : kNaN;
    res.limits.push_back(l);
  }
  if (!spec.output_dir.empty()) write_outputs(spec, res, tables);
  return res;
}

}  // namespace dela::tools
