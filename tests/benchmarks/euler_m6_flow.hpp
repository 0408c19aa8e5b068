// The flow of the Euler benchmarks on the ONERA M6 meshes (Mach 0.8395, alpha 3.06 deg) with a
// smooth perturbation of the freestream, so that the pressure switch and the far-field branches
// see a non-uniform state; mesh groups wall / symmetry / farfield get their conditions.
#pragma once

#include <cmath>

#include "euler/euler_model.hpp"

namespace dela::euler {

inline void m6_flow(EulerSetup& s) {
  const double M = 0.8395, a = 3.06 * 3.14159265358979 / 180.0, u = M * std::cos(a), w = M * std::sin(a);
  s.w_inf = {1.0, u, 0.0, w, 1.0 / 1.4 / 0.4 + 0.5 * M * M};
  for (const auto& g : s.mesh.groups)
    if (g == "wall" || g == "symmetry" || g == "farfield") s.boundary[g] = g == "symmetry" ? "symmetry" : g;
  s.initial = [u, w](double, const double* x, double* W) {
    const double rho = 1.0 + 0.05 * std::sin(x[0]) * std::cos(0.5 * x[1] + x[2]);
    W[0] = rho, W[1] = rho * u, W[2] = 0.0, W[3] = rho * w;
    W[4] = 1.0 / 1.4 / 0.4 + 0.5 * rho * (u * u + w * w);
  };
}

}  // namespace dela::euler
