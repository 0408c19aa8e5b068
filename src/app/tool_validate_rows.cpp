// The row kinds of reference.csv (tool_validate_rows.hpp): parsing and the value of a quantity
// on a run.
#include "tool_validate_rows.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "tool_common.hpp"

namespace dela::tools::rows {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kPencilOrder = 8;  // pencil_sigma: as the M6 search (README of coupled_onera_m6)

std::string trim(const std::string& x) {
  const auto a = x.find_first_not_of(" \t"), b = x.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : x.substr(a, b - a + 1);
}

std::vector<std::string> split_overrides(const std::string& text) {
  std::vector<std::string> out;
  for (const auto& o : split_list(text, ';'))
    if (!trim(o).empty()) out.push_back(trim(o));
  return out;
}

double number(const std::string& text, const std::string& where, const std::string& what) {
  double v = 0;
  if (!parse_real(trim(text), v) || !std::isfinite(v))
    throw InputError(where, what, "must be a number, not '" + text + "'");
  return v;
}

Quantity parse_quantity(const std::string& text, const std::string& where) {
  Quantity q;
  const auto parts = split_list(text, ':');
  if (parts.size() == 1) {
    q.key = text;
    return q;
  }
  const std::string& f = parts[0];
  if (parts.size() != 3 || (f != "max_abs" && f != "rise" && f != "pencil_sigma") || parts[1].empty())
    throw InputError(where, "quantity",
                     "'" + text + "': allowed forms KEY, max_abs:COL:T, rise:COL:T, pencil_sigma:COL:T0, ratio:Q, "
                     "neutral_point");
  q.kind = f == "max_abs" ? Kind::max_abs : f == "rise" ? Kind::rise : Kind::pencil_sigma;
  q.key = parts[1];
  q.t = number(parts[2], where, "quantity (time of " + f + ")");
  return q;
}

void set_search(NeutralPointSpec& s, const std::string& key, const std::string& v, const std::string& where) {
  const std::string w = "overrides (neutral." + key + ")";
  auto count = [&](int& n) {
    const double x = number(v, where, w);
    if (x != std::floor(x) || x < 1 || x > 1000) throw InputError(where, w, "must be an integer 1..1000");
    n = static_cast<int>(x);
  };
  if (key == "parameter") s.parameter = v;
  else if (key == "history") s.history = v;
  else if (key == "fit") s.fit = v;
  else if (key == "settle") s.settle = number(v, where, w);
  else if (key == "rel_tol") s.rel_tol = number(v, where, w);
  else if (key == "cycles") count(s.cycles);
  else if (key == "order") count(s.order);
  else if (key == "max_iter") count(s.max_iter);
  else if (key == "bracket") {
    const auto b = split_list(v, ':');
    if (b.size() != 2) throw InputError(where, w, "must be LO:HI, not '" + v + "'");
    s.lo = number(b[0], where, w), s.hi = number(b[1], where, w);
  } else {
    throw InputError(where, "overrides", "unknown neutral." + key +
                                             "; allowed: parameter, bracket, history, settle, cycles, fit, order, "
                                             "rel_tol, max_iter");
  }
}

}  // namespace

std::string join(const std::vector<std::string>& overrides) {
  std::string s;
  for (const auto& o : overrides) s += (s.empty() ? "" : ";") + o;
  return s;
}

RowSpec parse(const std::string& quantity, const std::string& overrides, const std::string& where) {
  RowSpec r;
  if (quantity == "neutral_point") {
    r.neutral = true;
    for (const auto& o : split_overrides(overrides)) {
      if (o.rfind("neutral.", 0) != 0) {
        r.a.push_back(o);
        continue;
      }
      const auto eq = o.find('=');
      if (eq == std::string::npos) throw InputError(where, "overrides", "'" + o + "' must be neutral.KEY=VALUE");
      set_search(r.search, trim(o.substr(8, eq - 8)), trim(o.substr(eq + 1)), where);
    }
    if (r.search.parameter.empty() || r.search.history.empty() || !(r.search.lo < r.search.hi))
      throw InputError(where, "overrides", "a neutral_point row needs neutral.parameter, neutral.history and neutral.bracket=LO:HI");
    r.search.overrides = r.a;
    return r;
  }
  std::string q = quantity;
  if (q.rfind("ratio:", 0) == 0) {
    r.ratio = true;
    q = q.substr(6);
    const auto bar = overrides.find('|');
    if (bar == std::string::npos || overrides.find('|', bar + 1) != std::string::npos)
      throw InputError(where, "overrides", "a ratio row needs the two runs' overrides as 'A | B'");
    r.a = split_overrides(overrides.substr(0, bar));
    r.b = split_overrides(overrides.substr(bar + 1));
  } else {
    if (overrides.find('|') != std::string::npos)
      throw InputError(where, "overrides", "'|' separates two runs only in a ratio:Q row");
    r.a = split_overrides(overrides);
  }
  r.q = parse_quantity(q, where);
  return r;
}

double value(const Quantity& q, const CaseResult& r, const std::string& run_error, std::string& why) {
  if (q.kind == Kind::summary) {
    if (!run_error.empty()) return why = run_error, kNaN;
    if (auto it = r.summary.find(q.key); it != r.summary.end()) return it->second;
    return why = "the run produced no '" + q.key + "'", kNaN;
  }
  const Table& h = r.history;
  std::size_t j = h.columns.size();
  for (std::size_t k = 0; k < h.columns.size(); ++k)
    if (h.columns[k].rfind(q.key, 0) == 0) { j = k; break; }
  if (h.rows.empty() || j == h.columns.size())
    return why = (run_error.empty() ? "" : run_error + "; ") + "no history column '" + q.key + "'", kNaN;
  const std::vector<double> t = h.column(0), x = h.column(j);
  if (q.kind == Kind::pencil_sigma) {
    const GrowthFit f = fit_growth_pencil(t, x, q.t, kPencilOrder);
    if (!std::isfinite(f.sigma)) why = "no oscillatory mode in '" + q.key + "' after t = " + fmt(q.t);
    return f.sigma;
  }
  if (t.back() < q.t * (1 - 1e-9))
    return why = "the history ends at t = " + fmt(t.back()) + " before " + fmt(q.t) +
                 (run_error.empty() ? "" : " (" + run_error + ")"),
           kNaN;
  double m = -INFINITY;
  for (std::size_t i = 0; i < t.size() && t[i] <= q.t * (1 + 1e-12); ++i)
    m = std::max(m, q.kind == Kind::max_abs ? std::abs(x[i]) : x[i]);
  return q.kind == Kind::max_abs ? m : m - x.front();
}

}  // namespace dela::tools::rows
