#include "tool_common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/case_runner.hpp"
#include "core/errors.hpp"

namespace dela::tools {

std::string fmt(double v, int prec) { return format_real(v, prec); }

double rel_l2(const std::vector<double>& a, const std::vector<double>& ref) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    num += (a[i] - ref[i]) * (a[i] - ref[i]);
    den += ref[i] * ref[i];
  }
  return den > 0 ? std::sqrt(num / den) : std::sqrt(num);
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<std::string> table_overrides(const std::string& spec) {
  std::string method, table;
  if (const auto colon = spec.find(':'); colon != std::string::npos) {
    method = spec.substr(0, colon);
    table = spec.substr(colon + 1);
  } else if (spec.rfind("cvode-", 0) == 0) {
    method = spec;
  } else {
    table = spec;
    const auto& rows = registry().integrators().tables();
    auto it = std::find_if(rows.begin(), rows.end(), [&](const TableInfo& r) { return r.name == table; });
    method = (it != rows.end() && it->kind.rfind("dirk", 0) == 0) ? "dirk" : "erk";
  }
  std::vector<std::string> o{"integrator.method=" + method};
  if (!table.empty()) o.push_back("integrator.table=" + table);
  return o;
}

std::vector<std::string> spec_overrides(const std::string& spec) {
  std::vector<std::string> parts;
  std::stringstream ss(spec);
  for (std::string p; std::getline(ss, p, '@');) parts.push_back(p);
  if (parts.empty() || parts.front().empty())
    throw InputError("command line", "--tables", "empty table spec in '" + spec + "'");
  std::vector<std::string> o = table_overrides(parts.front());
  for (std::size_t i = 1; i < parts.size(); ++i) {
    if (parts[i].find('=') == std::string::npos)
      throw InputError("command line", "--tables",
                       "'" + parts[i] + "' in '" + spec + "' is not an integrator option key=value");
    o.push_back("integrator." + parts[i]);
  }
  return o;
}

std::optional<int> table_order(const std::string& description) {
  std::optional<int> order;
  std::size_t best = 0;
  for (const auto& t : registry().integrators().tables())
    if (t.name.size() > best && description.find(t.name) != std::string::npos)
      best = t.name.size(), order = t.order;
  return order;
}

namespace {

// rho(J) by power iteration on J^2: the eigenvalues of an undamped structure come in pairs
// +-i omega, for which J alone does not converge in direction but J^2 (-omega^2) does.
double spectral_radius(const CsrMatrix& J) {
  const auto n = static_cast<std::size_t>(J.rows);
  std::vector<double> v(n), w(n), u(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = 1.0 + 0.37 * std::sin(1.0 + static_cast<double>(i));
  auto mult = [&](const std::vector<double>& x, std::vector<double>& y) {
    for (std::size_t i = 0; i < n; ++i) {
      double s = 0;
      for (auto k = J.row_ptr[i]; k < J.row_ptr[i + 1]; ++k) s += J.values[k] * x[J.col_idx[k]];
      y[i] = s;
    }
  };
  auto norm = [](const std::vector<double>& x) {
    double s = 0;
    for (double a : x) s += a * a;
    return std::sqrt(s);
  };
  double rho = 0;
  for (int it = 0; it < 200; ++it) {
    const double nv = norm(v);
    if (!(nv > 0)) return 0;
    for (double& a : v) a /= nv;
    mult(v, w);
    mult(w, u);
    const double r = std::sqrt(norm(u));
    if (it > 20 && std::abs(r - rho) <= 1e-3 * r) return r;
    rho = r;
    v.swap(u);
  }
  return rho;
}

}  // namespace

StepHint stable_step_hint(Model& model, double t0, std::span<const double> y0) {
  StepHint s;
  const double h = model.stable_step(t0, y0);
  if (std::isfinite(h) && h > 0) {
    s.h = h;
    s.from_model = true;
    s.how = "the model's stable-step hint " + fmt(h, 3);
  } else if (model.has_jacobian(RhsPart::full)) {
    CsrMatrix J = model.jacobian_pattern(RhsPart::full);
    J.values.assign(J.col_idx.size(), 0.0);
    model.jacobian(RhsPart::full, t0, y0, J);
    const double rho = spectral_radius(J);
    if (!(rho > 0)) {
      s.how = "the Jacobian at t0 is zero: assumed non-stiff";
      return s;
    }
    s.h = 3.0 / rho;
    s.how = "3/rho(J) = " + fmt(s.h, 3) + " from the spectral radius of the model's Jacobian at t0";
  } else {
    s.how = "no stable-step hint and no Jacobian: assumed non-stiff";
  }
  return s;
}

Config load_study_case(const std::filesystem::path& case_file, const std::vector<std::string>& overrides) {
  RawConfig raw = RawConfig::from_file(case_file);
  raw.apply_overrides(overrides);
  return load_case(raw);
}

void StudyLog::start(std::size_t i, const std::string& what) const {
  std::fprintf(stderr, "[dela] %s %zu/%zu: %s ...\n", tool_.c_str(), i + 1, runs_, what.c_str());
}

void StudyLog::done(std::size_t i, const std::string& what) const {
  std::fprintf(stderr, "[dela] %s %zu/%zu: %s (study: %.1f s)\n", tool_.c_str(), i + 1, runs_,
               what.c_str(), elapsed_s());
}

void StudyLog::note(const std::string& line) const {
  std::fprintf(stderr, "[dela] %s: %s\n", tool_.c_str(), line.c_str());
}

double StudyLog::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

}  // namespace dela::tools
