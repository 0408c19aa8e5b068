// The stability function R(z) of an explicit Runge-Kutta table on y' = (i omega - sigma) y,
// computed from the Butcher coefficients themselves (independently of the integrators), with
// the freezable part -sigma y treated as the native scheme does: evaluated in stages < F and
// reused from stage F-1 afterwards (F = 0: every stage evaluates it). One step multiplies the
// eigencomponent by R; used by the stable-step (|R| = 1) and work-precision (R^N against
// e^{lambda T}) tests.
#pragma once

#include <complex>
#include <vector>

#include "integrators/butcher_tables.hpp"

namespace dela::test {

inline std::complex<double> stability_function(const butcher::Table& t, int F, double omega,
                                               double sigma, double h) {
  using cplx = std::complex<double>;
  const cplx zc(0.0, omega * h);
  const double zd = -sigma * h;
  std::vector<cplx> Y(static_cast<std::size_t>(t.stages)), K(Y.size());
  cplx R = 1.0;
  for (int i = 0; i < t.stages; ++i) {
    cplx y = 1.0;
    for (int j = 0; j < i; ++j) y += t.a(i, j) * K[static_cast<std::size_t>(j)];
    Y[static_cast<std::size_t>(i)] = y;
    const int r = (F == 0 || i < F) ? i : F - 1;
    K[static_cast<std::size_t>(i)] = zc * y + zd * Y[static_cast<std::size_t>(r)];
    R += t.b[static_cast<std::size_t>(i)] * K[static_cast<std::size_t>(i)];
  }
  return R;
}

}  // namespace dela::test
