// The threaded operations of threaded_vector.hpp.
#include "threaded_vector.hpp"

#include <cmath>
#include <vector>

#include "sundials_util.hpp"

namespace dela::sundials {

namespace {

using Index = sunindextype;

Index length(N_Vector v) { return NV_LENGTH_S(v); }
double* data(N_Vector v) { return NV_DATA_S(v); }

// z_i = f(i) for every entry, shared among the threads.
template <class F>
void for_each(Index n, F&& f) {
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) f(i);
}

// sum_i term(i) as partial sums over blocks of kBlock entries (each in index order), added in
// block order: the same bits whatever the number of threads.
template <class Term>
double block_sum(Index n, Term&& term) {
  const Index nb = (n + kBlock - 1) / kBlock;
  thread_local std::vector<double> part;
  part.assign(std::size_t(nb), 0.0);
  double* p = part.data();
#pragma omp parallel for schedule(static)
  for (Index b = 0; b < nb; ++b) {
    const Index end = std::min(n, (b + 1) * kBlock);
    double s = 0.0;
    for (Index i = b * kBlock; i < end; ++i) s += term(i);
    p[b] = s;
  }
  double total = 0.0;
  for (Index b = 0; b < nb; ++b) total += p[b];
  return total;
}

// z = a x + b y with the serial vector's special cases (N_VLinearSum_Serial), so that every
// entry has the serial vector's bits.
void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  const Index n = length(z);
  if (a == 1.0 && b == 1.0) return for_each(n, [=](Index i) { zd[i] = xd[i] + yd[i]; });
  if (a == 1.0 && b == -1.0) return for_each(n, [=](Index i) { zd[i] = xd[i] - yd[i]; });
  if (a == -1.0 && b == 1.0) return for_each(n, [=](Index i) { zd[i] = yd[i] - xd[i]; });
  if (a == 1.0) return for_each(n, [=](Index i) { zd[i] = b * yd[i] + xd[i]; });
  if (b == 1.0) return for_each(n, [=](Index i) { zd[i] = a * xd[i] + yd[i]; });
  if (a == -1.0) return for_each(n, [=](Index i) { zd[i] = b * yd[i] - xd[i]; });
  if (b == -1.0) return for_each(n, [=](Index i) { zd[i] = a * xd[i] - yd[i]; });
  if (a == b) return for_each(n, [=](Index i) { zd[i] = a * (xd[i] + yd[i]); });
  if (a == -b) return for_each(n, [=](Index i) { zd[i] = a * (xd[i] - yd[i]); });
  for_each(n, [=](Index i) { zd[i] = a * xd[i] + b * yd[i]; });
}

void constant(double c, N_Vector z) {
  double* zd = data(z);
  for_each(length(z), [=](Index i) { zd[i] = c; });
}

void prod(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for_each(length(z), [=](Index i) { zd[i] = xd[i] * yd[i]; });
}

void div(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for_each(length(z), [=](Index i) { zd[i] = xd[i] / yd[i]; });
}

void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  const Index n = length(z);
  if (c == 1.0) return for_each(n, [=](Index i) { zd[i] = xd[i]; });
  if (c == -1.0) return for_each(n, [=](Index i) { zd[i] = -xd[i]; });
  for_each(n, [=](Index i) { zd[i] = c * xd[i]; });
}

void abs_value(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for_each(length(z), [=](Index i) { zd[i] = std::abs(xd[i]); });
}

void inverse(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for_each(length(z), [=](Index i) { zd[i] = 1.0 / xd[i]; });
}

void add_const(N_Vector x, double b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for_each(length(z), [=](Index i) { zd[i] = xd[i] + b; });
}

double dot(N_Vector x, N_Vector y) {
  const double *xd = data(x), *yd = data(y);
  return block_sum(length(x), [=](Index i) { return xd[i] * yd[i]; });
}

double weighted_square_sum(N_Vector x, N_Vector w) {
  const double *xd = data(x), *wd = data(w);
  return block_sum(length(x), [=](Index i) {
    const double p = xd[i] * wd[i];
    return p * p;
  });
}

double wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / double(length(x)));
}

double weighted_square_sum_mask(N_Vector x, N_Vector w, N_Vector id) {
  const double *xd = data(x), *wd = data(w), *md = data(id);
  return block_sum(length(x), [=](Index i) {
    const double p = md[i] > 0.0 ? xd[i] * wd[i] : 0.0;
    return p * p;
  });
}

double wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weighted_square_sum_mask(x, w, id) / double(length(x)));
}

double max_norm(N_Vector x) {
  const double* xd = data(x);
  const Index n = length(x);
  double m = 0.0;
#pragma omp parallel for schedule(static) reduction(max : m)
  for (Index i = 0; i < n; ++i) m = std::max(m, std::abs(xd[i]));
  return m;  // a maximum does not depend on the order
}

double l1_norm(N_Vector x) {
  const double* xd = data(x);
  return block_sum(length(x), [=](Index i) { return std::abs(xd[i]); });
}

// z = sum_k c_k X_k in one pass; each entry summed in k order, as the generic N_VLinearCombination
// (a scale, then linear sums into z) does, so with the same bits.
int linear_combination(int nvec, double* c, N_Vector* X, N_Vector z) {
  if (nvec == 1) return scale(c[0], X[0], z), 0;
  if (nvec == 2) return linear_sum(c[0], X[0], c[1], X[1], z), 0;
  constexpr int kMax = 32;
  if (nvec > kMax) return N_VLinearCombination_Serial(nvec, c, X, z);
  const double* xd[kMax];
  for (int k = 0; k < nvec; ++k) xd[k] = data(X[k]);
  double* zd = data(z);
  for_each(length(z), [&](Index i) {
    double s = c[0] == 1.0 ? xd[0][i] : c[0] * xd[0][i];
    for (int k = 1; k < nvec; ++k) s = c[k] == 1.0 ? s + xd[k][i] : s + c[k] * xd[k][i];
    zd[i] = s;
  });
  return 0;
}

// Z_j = a_j x + Y_j, j < nvec.
int scale_add_multi(int nvec, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  for (int j = 0; j < nvec; ++j) linear_sum(a[j], x, 1.0, Y[j], Z[j]);
  return 0;
}

}  // namespace

void make_threaded(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = constant;
  o->nvprod = prod;
  o->nvdiv = div;
  o->nvscale = scale;
  o->nvabs = abs_value;
  o->nvinv = inverse;
  o->nvaddconst = add_const;
  o->nvdotprod = dot;
  o->nvmaxnorm = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwrmsnormmask = wrms_norm_mask;
  o->nvl1norm = l1_norm;
  o->nvdotprodlocal = dot;
  o->nvmaxnormlocal = max_norm;
  o->nvl1normlocal = l1_norm;
  o->nvwsqrsumlocal = weighted_square_sum;
  o->nvwsqrsummasklocal = weighted_square_sum_mask;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
}

N_Vector new_state_vector_serial(sunindextype n, SUNContext ctx) {
  N_Vector v = check_ptr(N_VNew_Serial(n, ctx), "N_VNew_Serial");
  if (n >= kParallelMin) make_threaded(v);
  return v;
}

}  // namespace dela::sundials
