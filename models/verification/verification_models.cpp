#include "verification_models.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/options.hpp"
#include "core/registry.hpp"

namespace dela {

namespace {

using std::numbers::pi;

// CSR pattern of a dense n x n block.
CsrMatrix dense_pattern(std::int64_t n) {
  CsrMatrix J;
  J.rows = J.cols = n;
  J.row_ptr.push_back(0);
  for (std::int64_t i = 0; i < n; ++i) {
    for (std::int64_t j = 0; j < n; ++j) J.col_idx.push_back(j);
    J.row_ptr.push_back(J.nnz());
  }
  J.values.assign(static_cast<std::size_t>(J.nnz()), 0.0);
  return J;
}

// ------------------------------------------------------------------------------------------
struct OdeOptions {
  std::string problem = "nonlinear";
  double omega = 1.0, sigma = 0.0;
  template <class B>
  static void bind(B& b) {
    b.section("verification_ode", "ODE with a known solution (models/verification)")
        .choice("problem", &OdeOptions::problem, {"nonlinear", "linear_oscillator"},
                "manufactured nonlinear problem, or the linear oscillator")
        .real("omega", &OdeOptions::omega, "linear oscillator frequency [1/time]",
              Range::positive())
        .real("sigma", &OdeOptions::sigma,
              "damping (the freezable part): toward the exact solution (nonlinear), or "
              "-sigma y (linear oscillator) [1/time]",
              Range::non_negative());
  }
};

// The state is one entity of two named components (y1, y2; the oscillator's position and
// velocity); every access goes through the block's handle.
class VerificationOde final : public Model {
 public:
  explicit VerificationOde(const OdeOptions& o)
      : linear_(o.problem == "linear_oscillator"), omega_(o.omega), sigma_(o.sigma) {
    y_ = layout_.add("ode", 1, {"y1", "y2"});
    i1_ = y_.index(0, 0);
    i2_ = y_.index(0, 1);
  }

  const StateLayout& layout() const override { return layout_; }
  std::string time_label() const override { return "t [-]"; }

  // The exact solution (y1, y2) at t.
  std::array<double, 2> exact(double t) const {
    if (linear_) {
      const double d = std::exp(-sigma_ * t);
      return {d * std::cos(omega_ * t), -d * omega_ * std::sin(omega_ * t)};
    }
    return {1.0 + 0.5 * std::sin(t), std::cos(t)};
  }

  void initial_state(std::span<double> y0) const override {
    const auto ye = exact(0.0);
    y0[i1_] = ye[0];
    y0[i2_] = ye[1];
  }

  void rhs(double t, std::span<const double> y, std::span<double> f) override {
    rhs_staged(t, y, f, FreezeMode::evaluate);
  }

  bool has_freezable_part() const override { return sigma_ != 0.0; }

  void rhs_staged(double t, std::span<const double> y, std::span<double> f,
                  FreezeMode mode) override {
    const double y1 = y[i1_], y2 = y[i2_];
    if (linear_) {
      if (mode != FreezeMode::reuse) frozen_[0] = -sigma_ * y1, frozen_[1] = -sigma_ * y2;
      f[i1_] = y2 + frozen_[0];
      f[i2_] = -omega_ * omega_ * y1 + frozen_[1];
      return;
    }
    const auto ye = exact(t);
    const double dye[2] = {0.5 * std::cos(t), -std::sin(t)};
    f[i1_] = -y1 * y2 - (-ye[0] * ye[1]) + dye[0];
    f[i2_] = (y1 * y1 - y2 * y2 * y2) - (ye[0] * ye[0] - ye[1] * ye[1] * ye[1]) + dye[1];
    if (mode != FreezeMode::reuse) {
      frozen_[0] = -sigma_ * (y1 - ye[0]);
      frozen_[1] = -sigma_ * (y2 - ye[1]);
    }
    f[i1_] += frozen_[0];
    f[i2_] += frozen_[1];
  }

  bool has_jacobian(RhsPart part) const override { return part == RhsPart::full; }
  CsrMatrix jacobian_pattern(RhsPart) const override { return dense_pattern(2); }
  // Row-major over (y1, y2), the layout's component order (i1_ = 0, i2_ = 1).
  void jacobian(RhsPart, double, std::span<const double> y, CsrMatrix& J) override {
    if (linear_) {
      J.values = {-sigma_, 1.0, -omega_ * omega_, -sigma_};
    } else {
      const double y1 = y[i1_], y2 = y[i2_];
      J.values = {-y2 - sigma_, -y1, 2 * y1, -3 * y2 * y2 - sigma_};
    }
  }

  std::vector<std::string> diagnostic_names() const override {
    return {"y1 [-]", "y2 [-]", "error [-]"};
  }
  void diagnostics(double t, std::span<const double> y, std::span<double> out) const override {
    out[0] = y[i1_], out[1] = y[i2_], out[2] = error(t, y);
  }
  void summarize(double t, std::span<const double> y, Summary& s) const override {
    s["l2_error"] = error(t, y);
    s["y1"] = y[i1_];
    s["y2"] = y[i2_];
  }

 private:
  double error(double t, std::span<const double> y) const {
    const auto ye = exact(t);
    return std::hypot(y[i1_] - ye[0], y[i2_] - ye[1]);
  }

  StateLayout layout_;
  BlockHandle y_;
  bool linear_;
  double omega_, sigma_;
  std::size_t i1_ = 0, i2_ = 1;  // set from y_ in the constructor
  double frozen_[2] = {0.0, 0.0};  // the freezable part of the last refresh (within a step)
};

// ------------------------------------------------------------------------------------------
struct HeatOptions {
  long n = 49;
  double kappa = 1.0, reaction = 0.5;
  std::string source = "discrete";
  template <class B>
  static void bind(B& b) {
    b.section("heat1d", "1-D heat equation with reaction, exact solution e^-t sin(pi x)")
        .integer("n", &HeatOptions::n, "interior grid nodes", Range::at_least(3))
        .real("kappa", &HeatOptions::kappa, "diffusivity", Range::positive())
        .real("reaction", &HeatOptions::reaction, "coefficient c of the explicit reaction -c u^2",
              Range::non_negative())
        .choice("source", &HeatOptions::source, {"discrete", "continuous"},
                "manufactured source for the semi-discrete (temporal error only) or the "
                "continuous exact solution (spatial error O(h^2))");
  }
};

// The state is one block "u" of n nodes (component u): the nodal values, reached through the
// block's handle (node i at u_.index(i)).
class Heat1d final : public Model {
 public:
  explicit Heat1d(const HeatOptions& o)
      : n_(o.n), kappa_(o.kappa), c_(o.reaction), discrete_source_(o.source == "discrete") {
    u_ = layout_.add("u", static_cast<std::size_t>(n_), {"u"});
    h_ = 1.0 / static_cast<double>(n_ + 1);
    // Discrete Laplacian of sin(pi x) is -(4/h^2) sin^2(pi h / 2) sin(pi x) exactly.
    lap_factor_ = discrete_source_ ? -4.0 / (h_ * h_) * std::pow(std::sin(pi * h_ / 2), 2) : -pi * pi;
    sinx_.resize(static_cast<std::size_t>(n_));
    for (long i = 0; i < n_; ++i) sinx_[static_cast<std::size_t>(i)] = std::sin(pi * h_ * static_cast<double>(i + 1));
  }

  const StateLayout& layout() const override { return layout_; }
  std::string time_label() const override { return "t [-]"; }
  void initial_state(std::span<double> y0) const override {
    for (std::size_t i = 0; i < sinx_.size(); ++i) y0[u_.index(i)] = sinx_[i];
  }

  bool has_split() const override { return true; }

  // Both act on the block's views (u_.view(y)); u has one component, so node i is u[i].
  void diffusion(std::span<const double> u, std::span<double> f) const {
    const double a = kappa_ / (h_ * h_);
    const std::size_t n = u.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double ul = i > 0 ? u[i - 1] : 0.0, ur = i + 1 < n ? u[i + 1] : 0.0;
      f[i] = a * (ul - 2.0 * u[i] + ur);
    }
  }
  void reaction_source(double t, std::span<const double> u, std::span<double> f) const {
    const double e = std::exp(-t);
    for (std::size_t i = 0; i < u.size(); ++i) {
      const double ue = e * sinx_[i];
      // s = u_e,t - kappa * (Laplacian u_e) + c u_e^2
      const double s = -ue - kappa_ * lap_factor_ * ue + c_ * ue * ue;
      f[i] = -c_ * u[i] * u[i] + s;
    }
  }

  void rhs(double t, std::span<const double> y, std::span<double> ydot) override {
    const auto u = u_.view(y);
    const auto f = u_.view(ydot);
    diffusion(u, f);
    const double e = std::exp(-t);
    for (std::size_t i = 0; i < u.size(); ++i) {
      const double ue = e * sinx_[i];
      f[i] += -c_ * u[i] * u[i] + (-ue - kappa_ * lap_factor_ * ue + c_ * ue * ue);
    }
  }
  void rhs_implicit(double, std::span<const double> y, std::span<double> ydot) override {
    diffusion(u_.view(y), u_.view(ydot));
  }
  void rhs_explicit(double t, std::span<const double> y, std::span<double> ydot) override {
    reaction_source(t, u_.view(y), u_.view(ydot));
  }

  bool has_jacobian(RhsPart part) const override { return part != RhsPart::explicit_part; }
  CsrMatrix jacobian_pattern(RhsPart) const override {
    CsrMatrix J;
    J.rows = J.cols = n_;
    J.row_ptr.push_back(0);
    for (long i = 0; i < n_; ++i) {
      for (long j = std::max(0L, i - 1); j <= std::min(n_ - 1, i + 1); ++j) J.col_idx.push_back(j);
      J.row_ptr.push_back(J.nnz());
    }
    J.values.assign(static_cast<std::size_t>(J.nnz()), 0.0);
    return J;
  }
  // Rows and columns are the nodes of block u, which is the whole state.
  void jacobian(RhsPart part, double, std::span<const double> y, CsrMatrix& J) override {
    const auto u = u_.view(y);
    const double a = kappa_ / (h_ * h_);
    for (long i = 0; i < n_; ++i)
      for (auto k = J.row_ptr[i]; k < J.row_ptr[i + 1]; ++k) {
        const bool diag = J.col_idx[k] == i;
        J.values[k] = diag ? -2.0 * a : a;
        if (diag && part == RhsPart::full) J.values[k] += -2.0 * c_ * u[static_cast<std::size_t>(i)];
      }
  }

  double stable_step(double, std::span<const double>) const override {
    return h_ * h_ / (2.0 * kappa_);
  }
  // The explicit part alone, the reaction -c u^2 (Jacobian -2 c u): forward Euler's limit
  // 2 / (2 c max|u|), the convention of stable_step (h^2 / (2 kappa) = 2 / lambda_max).
  double explicit_stable_step(double, std::span<const double> y) const override {
    double umax = 0.0;
    for (const double v : u_.view(y)) umax = std::max(umax, std::abs(v));
    return c_ * umax > 0 ? 1.0 / (c_ * umax) : std::numeric_limits<double>::infinity();
  }

  double l2_error(double t, std::span<const double> y) const {
    const auto u = u_.view(y);
    double s = 0.0;
    const double e = std::exp(-t);
    for (std::size_t i = 0; i < u.size(); ++i) s += std::pow(u[i] - e * sinx_[i], 2);
    return std::sqrt(h_ * s);
  }
  std::vector<std::string> diagnostic_names() const override { return {"l2_error [-]", "u_mid [-]"}; }
  void diagnostics(double t, std::span<const double> u, std::span<double> out) const override {
    out[0] = l2_error(t, u);
    out[1] = u[u_.index(sinx_.size() / 2)];
  }
  void summarize(double t, std::span<const double> y, Summary& s) const override {
    s["l2_error"] = l2_error(t, y);
    const auto u = u_.view(y);
    double m = 0.0;
    const double e = std::exp(-t);
    for (std::size_t i = 0; i < u.size(); ++i) m = std::max(m, std::abs(u[i] - e * sinx_[i]));
    s["max_error"] = m;
  }

 private:
  StateLayout layout_;
  BlockHandle u_;
  long n_;
  double kappa_, c_, h_, lap_factor_;
  bool discrete_source_;
  std::vector<double> sinx_;
};


// ------------------------------------------------------------------------------------------
struct BlowupOptions {
  double limit = 0.0, fatal_after = 0.0;
  template <class B>
  static void bind(B& b) {
    b.section("blowup", "y' = y^2, y(0) = 1: solution 1/(1-t) is infinite at t = 1")
        .real("limit", &BlowupOptions::limit, "|y| above this is a non-physical state (0: no limit)",
              Range::non_negative())
        .real("fatal_after", &BlowupOptions::fatal_after,
              "throw a fatal error for t above this (0: never)", Range::non_negative());
  }
};

class Blowup final : public Model {
 public:
  explicit Blowup(const BlowupOptions& o) : limit_(o.limit), fatal_after_(o.fatal_after) {
    iy_ = layout_.add("y", 1, {"y"}).index(0);
  }
  const StateLayout& layout() const override { return layout_; }
  std::string time_label() const override { return "t [-]"; }
  void initial_state(std::span<double> y0) const override { y0[iy_] = 1.0; }
  void rhs(double t, std::span<const double> y, std::span<double> f) override {
    if (fatal_after_ > 0.0 && t > fatal_after_)
      throw std::runtime_error("blowup: deliberate fatal error at t = " + std::to_string(t));
    if (limit_ > 0.0 && std::abs(y[iy_]) > limit_)
      throw RecoverableStateError("blowup: |y| = " + std::to_string(std::abs(y[iy_])) +
                                  " exceeds the limit " + std::to_string(limit_));
    f[iy_] = y[iy_] * y[iy_];
  }
  std::vector<std::string> diagnostic_names() const override { return {"y [-]"}; }
  void diagnostics(double, std::span<const double> y, std::span<double> out) const override {
    out[0] = y[iy_];
  }
  void summarize(double t, std::span<const double> y, Summary& s) const override {
    s["y"] = y[iy_];
    s["l2_error"] = std::abs(y[iy_] - 1.0 / (1.0 - t));
  }

 private:
  StateLayout layout_;
  double limit_, fatal_after_;
  std::size_t iy_ = 0;  // the one state value, from the layout
};


}  // namespace

void register_module_verification(Registry& r) {
  r.add_model({"verification_ode", "two-component ODE with a known solution (nonlinear or linear)",
               declare_options<OdeOptions>,
               [](const Config& c) { return std::make_unique<VerificationOde>(read_options<OdeOptions>(c)); }});
  r.add_model({"heat1d", "1-D heat equation with reaction, manufactured exact solution",
               declare_options<HeatOptions>,
               [](const Config& c) { return std::make_unique<Heat1d>(read_options<HeatOptions>(c)); }});
  r.add_model({"blowup", "y' = y^2 (finite-time blow-up) for failure handling",
               declare_options<BlowupOptions>,
               [](const Config& c) { return std::make_unique<Blowup>(read_options<BlowupOptions>(c)); }});
}

}  // namespace dela
