#include "butcher_tables.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <arkode/arkode_butcher.h>
#include <arkode/arkode_butcher_dirk.h>
#include <arkode/arkode_butcher_erk.h>

#include "core/config.hpp"
#include "core/errors.hpp"

namespace dela::butcher {

bool Table::is_explicit() const {
  for (int i = 0; i < stages; ++i)
    for (int j = i; j < stages; ++j)
      if (a(i, j) != 0.0) return false;
  return true;
}

const std::vector<std::string>& arkode_erk_names() {
  // In the order of ARKODE_ERKTableID (SUNDIALS 6.4.1, arkode_butcher_erk.h).
  static const std::vector<std::string> names = {
      "ARKODE_HEUN_EULER_2_1_2",     "ARKODE_BOGACKI_SHAMPINE_4_2_3",
      "ARKODE_ARK324L2SA_ERK_4_2_3", "ARKODE_ZONNEVELD_5_3_4",
      "ARKODE_ARK436L2SA_ERK_6_3_4", "ARKODE_SAYFY_ABURUB_6_3_4",
      "ARKODE_CASH_KARP_6_4_5",      "ARKODE_FEHLBERG_6_4_5",
      "ARKODE_DORMAND_PRINCE_7_4_5", "ARKODE_ARK548L2SA_ERK_8_4_5",
      "ARKODE_VERNER_8_5_6",         "ARKODE_FEHLBERG_13_7_8",
      "ARKODE_KNOTH_WOLKE_3_3",      "ARKODE_ARK437L2SA_ERK_7_3_4",
      "ARKODE_ARK548L2SAb_ERK_8_4_5"};
  return names;
}

const std::vector<std::string>& arkode_dirk_names() {
  static const std::vector<std::string> names = {
      "ARKODE_SDIRK_2_1_2",           "ARKODE_BILLINGTON_3_3_2",
      "ARKODE_TRBDF2_3_3_2",          "ARKODE_KVAERNO_4_2_3",
      "ARKODE_ARK324L2SA_DIRK_4_2_3", "ARKODE_CASH_5_2_4",
      "ARKODE_CASH_5_3_4",            "ARKODE_SDIRK_5_3_4",
      "ARKODE_KVAERNO_5_3_4",         "ARKODE_ARK436L2SA_DIRK_6_3_4",
      "ARKODE_KVAERNO_7_4_5",         "ARKODE_ARK548L2SA_DIRK_8_4_5",
      "ARKODE_ARK437L2SA_DIRK_7_3_4", "ARKODE_ARK548L2SAb_DIRK_8_4_5"};
  return names;
}

const std::vector<std::string>& arkode_imex_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& n : arkode_dirk_names())
      if (n.find("_DIRK_") != std::string::npos) v.push_back(n);
    return v;
  }();
  return names;
}

const std::vector<std::string>& dela_explicit_names() {
  static const std::vector<std::string> names = {"SEBER_BENDIKSEN_4STAGE", "CLASSICAL_RK4_4"};
  return names;
}

std::string imex_partner(const std::string& dirk_name) {
  std::string e = dirk_name;
  const auto pos = e.find("_DIRK_");
  if (pos == std::string::npos) return "";
  e.replace(pos, 6, "_ERK_");
  return e;
}

Table load_arkode(const std::string& name) {
  const bool erk = std::count(arkode_erk_names().begin(), arkode_erk_names().end(), name) > 0;
  const bool dirk = std::count(arkode_dirk_names().begin(), arkode_dirk_names().end(), name) > 0;
  if (!erk && !dirk) throw std::invalid_argument("not an ARKODE table: " + name);
  ARKodeButcherTable B = erk ? ARKodeButcherTable_LoadERKByName(name.c_str())
                             : ARKodeButcherTable_LoadDIRKByName(name.c_str());
  if (!B) throw std::runtime_error("ARKODE could not load table " + name);
  Table t;
  t.name = name;
  t.stages = B->stages;
  t.order = B->q;
  t.embedded_order = B->d ? B->p : 0;
  const int s = B->stages;
  t.A.resize(static_cast<std::size_t>(s * s));
  for (int i = 0; i < s; ++i)
    for (int j = 0; j < s; ++j) t.A[static_cast<std::size_t>(i * s + j)] = B->A[i][j];
  t.b.assign(B->b, B->b + s);
  t.c.assign(B->c, B->c + s);
  if (B->d) t.d.assign(B->d, B->d + s);
  ARKodeButcherTable_Free(B);
  return t;
}

Table dela_table(const std::string& name) {
  Table t;
  t.name = name;
  if (name == "SEBER_BENDIKSEN_4STAGE") {
    t.stages = 4;
    t.order = 2;  // 4 on linear problems; see the header
    t.A = {0, 0, 0, 0,  //
           0.25, 0, 0, 0,  //
           0, 1.0 / 3.0, 0, 0,  //
           0, 0, 0.5, 0};
    t.b = {0, 0, 0, 1};
    t.c = {0, 0.25, 1.0 / 3.0, 0.5};
    t.note = "seed paper's 4-stage scheme (alpha = 1/4,1/3,1/2,1); order 4 linear, 2 nonlinear";
  } else if (name == "CLASSICAL_RK4_4") {
    t.stages = 4;
    t.order = 4;
    t.A = {0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0};
    t.b = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
    t.c = {0, 0.5, 0.5, 1};
    t.note = "Kutta's classical RK4";
  } else {
    throw std::invalid_argument("not a dela table: " + name);
  }
  return t;
}

Table user_table(const UserTable& u, const Config& cfg) {
  Table t;
  t.name = "user";
  t.b = u.b;
  t.c = u.c;
  t.A = u.A;
  t.d = u.d;
  t.stages = static_cast<int>(t.b.size());
  t.order = u.order;
  t.embedded_order = t.d.empty() ? 0 : u.embedded_order;
  const std::size_t s = t.b.size();
  ConfigErrors errors;
  const std::string where = cfg.origin("integrator.butcher_b");
  if (s == 0) errors.add(where, "integrator.butcher_b", "table 'user' needs the weights b");
  if (t.c.size() != s)
    errors.add(cfg.origin("integrator.butcher_c"), "integrator.butcher_c",
               "needs " + std::to_string(s) + " entries (one per stage, like butcher_b)");
  if (t.A.size() != s * s)
    errors.add(cfg.origin("integrator.butcher_A"), "integrator.butcher_A",
               "needs " + std::to_string(s * s) + " entries (stages x stages, row-major)");
  if (!t.d.empty() && t.d.size() != s)
    errors.add(cfg.origin("integrator.butcher_d"), "integrator.butcher_d",
               "needs " + std::to_string(s) + " entries or none");
  errors.throw_if_any();
  if (!t.is_explicit())
    cfg.fail("integrator.butcher_A", "must be strictly lower triangular (explicit table)");
  double sb = 0;
  for (double v : t.b) sb += v;
  if (std::abs(sb - 1.0) > 1e-12)
    cfg.fail("integrator.butcher_b", "weights must sum to 1 (consistency), they sum to " +
                                         std::to_string(sb));
  return t;
}

Table load_explicit(const std::string& name, const UserTable& user, const Config& cfg) {
  if (name == "user") return user_table(user, cfg);
  const auto& own = dela_explicit_names();
  if (std::count(own.begin(), own.end(), name)) return dela_table(name);
  return load_arkode(name);
}

std::complex<double> stability_function(const Table& t, std::complex<double> z) {
  std::vector<std::complex<double>> Y(static_cast<std::size_t>(t.stages));
  std::complex<double> R = 1.0;
  for (int i = 0; i < t.stages; ++i) {
    std::complex<double> y = 1.0;
    for (int j = 0; j < i; ++j) y += z * t.a(i, j) * Y[static_cast<std::size_t>(j)];
    Y[static_cast<std::size_t>(i)] = y;
    R += z * t.b[static_cast<std::size_t>(i)] * y;
  }
  return R;
}

double stability_radius(const Table& t, double theta, double r_max) {
  if (!t.is_explicit()) throw std::invalid_argument("stability_radius: " + t.name + " is not explicit");
  const std::complex<double> dir = std::polar(1.0, theta);
  auto unstable = [&](double r) { return std::abs(stability_function(t, r * dir)) > 1.0 + 1e-12; };
  constexpr int kScan = 20000;
  const double dr = r_max / kScan;
  double lo = 0.0, hi = 0.0;
  for (int k = 1; k <= kScan && hi == 0.0; ++k) {
    const double r = k * dr;
    if (unstable(r))
      hi = r;
    else
      lo = r;
  }
  if (hi == 0.0) return r_max;
  for (int k = 0; k < 60; ++k) {
    const double m = 0.5 * (lo + hi);
    (unstable(m) ? hi : lo) = m;
  }
  return lo;
}

}  // namespace dela::butcher
