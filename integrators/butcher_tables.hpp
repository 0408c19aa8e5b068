// Butcher tables by name: every ARKODE explicit (ERK), diagonally implicit (DIRK) and
// additive (ARK IMEX pair) table of SUNDIALS 6.4, plus dela's own explicit tables:
//
//   SEBER_BENDIKSEN_4STAGE  the seed paper's 4-stage scheme (Seber & Bendiksen 2008, Sec. II.D,
//                           after Jameson): Y_k = y_n + alpha_k h f(Y_{k-1}),
//                           alpha = 1/4, 1/3, 1/2, 1. As a Butcher table: a_{k+1,k} = alpha_k,
//                           b = (0, 0, 0, 1), c = (0, 1/4, 1/3, 1/2). Its stability polynomial
//                           is the degree-4 Taylor polynomial (order 4 on linear problems) but it
//                           violates sum b c^2 = 1/3 (c_4^2 = 1/4), so it is order 2 on
//                           nonlinear problems.
//   CLASSICAL_RK4_4         Kutta's classical 4th-order method.
//   user                    A, b, c (and optionally the embedding d) from [integrator].
#pragma once

#include <complex>
#include <string>
#include <vector>

namespace dela {
class Config;
class Schema;
}  // namespace dela

namespace dela::butcher {

struct Table {
  std::string name;
  int stages = 0;
  int order = 0;           // q
  int embedded_order = 0;  // p (0: no embedding)
  std::vector<double> A;   // stages x stages, row-major
  std::vector<double> b, c, d;  // d: embedding weights (empty if none)
  std::string note;

  double a(int i, int j) const { return A[static_cast<std::size_t>(i * stages + j)]; }
  bool is_explicit() const;
};

const std::vector<std::string>& arkode_erk_names();
const std::vector<std::string>& arkode_dirk_names();
// DIRK tables that have an ERK partner forming an ARK IMEX pair ("_DIRK_" -> "_ERK_").
const std::vector<std::string>& arkode_imex_names();
const std::vector<std::string>& dela_explicit_names();  // SEBER_BENDIKSEN_4STAGE, ...

// Loads an ARKODE table by name (ERK or DIRK) into a plain Table.
Table load_arkode(const std::string& name);
// The user table as given in [integrator] butcher_* (checked by user_table).
struct UserTable {
  std::vector<double> A, b, c, d;
  int order = 1, embedded_order = 0;
};
// An explicit table by name: ARKODE ERK names, dela's own, or "user" (`user`; `cfg` only
// names the keys of its errors).
Table load_explicit(const std::string& name, const UserTable& user, const Config& cfg);
// dela's own explicit tables and the user table.
Table dela_table(const std::string& name);
Table user_table(const UserTable& user, const Config& cfg);
// ERK partner of an ARK DIRK table name.
std::string imex_partner(const std::string& dirk_name);

// Linear stability of an explicit table on y' = lambda y: one step multiplies y by
//   R(z) = 1 + z b^T (I - z A)^-1 1,   z = h lambda,
// evaluated stage by stage (Y_i = 1 + z sum_{j<i} a_ij Y_j, R = 1 + z sum_i b_i Y_i).
std::complex<double> stability_function(const Table& t, std::complex<double> z);
// The boundary of the stability region along the ray z = r e^{i theta}: the first r > 0 at
// which |R| > 1 + 1e-12, found by a scan in steps of r_max / 2e4 and 60 bisections; r_max if
// |R| <= 1 up to r_max. A table only marginally stable on that ray (Dormand-Prince near the
// imaginary axis, where |R| - 1 ~ r^6) can give a small r. std::invalid_argument if the table
// is not explicit.
double stability_radius(const Table& t, double theta, double r_max = 20.0);

}  // namespace dela::butcher
