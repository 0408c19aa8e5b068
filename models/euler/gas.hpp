// Pointwise relations of a perfect gas for the Euler equations in D = 2 or 3 dimensions
// (Seber & Bendiksen 2008, Eqs. 11-12), on the conservative nodal unknowns
//   W = (rho, rho u_1, .., rho u_D, rho E),   p = (gamma - 1) (rho E - rho |u|^2 / 2),
// and the ALE flux tensor relative to a mesh moving with velocity U (Eq. 11 with sigma = -p I):
//   G_r(W, U) = f_r(W) - W U_r,   f_r = (rho u_r, rho u u_r + p e_r, (rho E + p) u_r).
// Nondimensionalization used by the model: freestream rho = 1, sound speed c = 1, so
// p_inf = 1 / gamma and |u_inf| = Mach.
#pragma once

#include <cmath>

namespace dela::euler {

// p of W in `dim` dimensions chosen at run time (summaries and post-processing; the kernels use
// Gas<D>::pressure, the same expression with D fixed).
inline double pressure(int dim, double gamma, const double* W) {
  double m2 = 0.0;
  for (int r = 0; r < dim; ++r) m2 += W[1 + r] * W[1 + r];
  return (gamma - 1.0) * (W[dim + 1] - 0.5 * m2 / W[0]);
}

template <int D>
struct Gas {
  static constexpr int nvar = D + 2;
  double gamma = 1.4;

  double pressure(const double* W) const {
    double m2 = 0.0;
    for (int r = 0; r < D; ++r) m2 += W[1 + r] * W[1 + r];
    return (gamma - 1.0) * (W[D + 1] - 0.5 * m2 / W[0]);
  }
  double sound_speed(double rho, double p) const { return std::sqrt(gamma * p / rho); }

  // G[k * D + r]: component k of the flux in direction r.
  void ale_flux(const double* W, const double* U, double p, double* G) const {
    const double inv = 1.0 / W[0];
    double u[D];
    for (int r = 0; r < D; ++r) u[r] = W[1 + r] * inv;
    for (int r = 0; r < D; ++r) {
      const double rel = u[r] - U[r];
      G[0 * D + r] = W[0] * rel;
      for (int s = 0; s < D; ++s) G[(1 + s) * D + r] = W[1 + s] * rel + (s == r ? p : 0.0);
      G[(D + 1) * D + r] = W[D + 1] * rel + p * u[r];
    }
  }

  // Conservative state from rho, velocity and p.
  void conservative(double rho, const double* u, double p, double* W) const {
    W[0] = rho;
    double k = 0.0;
    for (int r = 0; r < D; ++r) W[1 + r] = rho * u[r], k += u[r] * u[r];
    W[D + 1] = p / (gamma - 1.0) + 0.5 * rho * k;
  }
};

}  // namespace dela::euler
