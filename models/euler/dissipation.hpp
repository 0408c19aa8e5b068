// Jameson–Mavriplis artificial dissipation on the edge graph (undivided, node based), the
// freezable part of the Euler rhs, in two forms ([euler] dissipation). Templates on the number
// of components so that the model (nv = d + 2) and the linear-stability test
// (tests/euler/test_dissipation.cpp: nv = 1, frozen coefficients) run the same kernels.
//
//   ν_i  = |Σ_k (p_k − p_i)| / Σ_k (p_k + p_i)               (pressure switch, all neighbours)
//   c2_ab = λ_ab κ2 max(ν_a, ν_b),  c4_ab = λ_ab max(0, κ4 − κ2 max(ν_a, ν_b))
//   L_i  = Σ_{k∈S(i)} (W_k − W_i)
// edge (default): S(i) = all neighbours of an interior dof, none at a boundary dof (L_i = 0);
//   d_ab = c2_ab (W_b − W_a) − c4_ab (L_b − L_a)
// symmetric: S(i) = all neighbours of an interior dof, the neighbours along boundary-face
//   edges at a boundary dof; s_i = mean of c4 over the dof's edges, χ_a = 1 if b ∈ S(a);
//   d_ab = c2_ab (W_b − W_a) − (χ_b s_b L_b − χ_a s_a L_a)
// d_ab is added to a and subtracted from b: both forms are conservative (Σ_i D_i = 0).
//
// Writing L = −Q W (row i of Q: the graph Laplacian of S(i)), the symmetric form's fourth
// difference is −Qᵀ S Q W: symmetric negative semi-definite for any frozen s ≥ 0, so
// −M⁻¹(K_c2 + Qᵀ S Q) has real eigenvalues ≤ 0 (M the lumped mass) and W·MW cannot grow. The
// edge form is −K_c4 P K (P the projection on interior dofs): its eigenvalues stayed in the
// left half plane in the test, but its symmetric part is indefinite (not energy-stable), and
// the edges along a wall carry no fourth difference, which the ONERA M6 needs
// (validation/euler_onera_m6/README.md). The edge form's L = 0 at boundary dofs keeps the
// bump second order (the full L there is O(h ∂W/∂n), the neighbours lying on one side); the
// symmetric form's surface stencil is one-sided only where surfaces meet, and its node
// coefficient costs the bump accuracy on the finest mesh (euler/README.md), so the edge form
// stays the default.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "fem/edge_graph.hpp"

namespace dela::euler {

// The pressure switch ν per dof (all neighbours).
inline void pressure_switch(const fem::EdgeGraph& g, const std::vector<double>& p, std::vector<double>& nu) {
  const long nd = g.num_dofs;
  nu.resize(std::size_t(nd));
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nd; ++i) {
    double num = 0.0, den = 0.0;
    for (int q = g.node_ptr[std::size_t(i)]; q < g.node_ptr[std::size_t(i) + 1]; ++q) {
      const long j = g.node_nbr[std::size_t(q)];
      num += p[std::size_t(j)] - p[std::size_t(i)];
      den += p[std::size_t(j)] + p[std::size_t(i)];
    }
    nu[std::size_t(i)] = den > 0.0 ? std::abs(num) / den : 0.0;
  }
}

// c2_e = λ_e κ2 max(ν_a, ν_b), c4_e = λ_e max(0, κ4 − κ2 max(ν_a, ν_b)) per edge and, for the
// symmetric form, s_i = the mean c4 of the dof's edges.
inline void dissipation_coefficients(const fem::EdgeGraph& g, bool symmetric, const std::vector<double>& nu,
                                     const std::vector<double>& lam, double kappa2, double kappa4,
                                     std::vector<double>& c2, std::vector<double>& c4, std::vector<double>& s) {
  const long ne = long(g.num_edges()), nd = g.num_dofs;
  c2.resize(std::size_t(ne));
  c4.resize(std::size_t(ne));
#pragma omp parallel for schedule(static)
  for (long e = 0; e < ne; ++e) {
    const auto [a, b] = g.edges[std::size_t(e)];
    const double e2 = kappa2 * std::max(nu[std::size_t(a)], nu[std::size_t(b)]);
    c2[std::size_t(e)] = lam[std::size_t(e)] * e2;
    c4[std::size_t(e)] = lam[std::size_t(e)] * std::max(0.0, kappa4 - e2);
  }
  if (!symmetric) return;
  s.resize(std::size_t(nd));
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nd; ++i) {
    double sum = 0.0;
    const int q0 = g.node_ptr[std::size_t(i)], q1 = g.node_ptr[std::size_t(i) + 1];
    for (int q = q0; q < q1; ++q) sum += c4[std::size_t(g.node_edge[std::size_t(q)])];
    s[std::size_t(i)] = q1 > q0 ? sum / (q1 - q0) : 0.0;
  }
}

// Is edge e in the stencil S(i) of its end i? Interior dofs: always; boundary dofs: along the
// surface in the symmetric form, never in the edge form.
inline bool in_stencil(const fem::EdgeGraph& g, bool symmetric, long i, long e) {
  return g.bdof_index[std::size_t(i)] < 0 || (symmetric && g.surface_edge[std::size_t(e)]);
}

// L_i = Σ_{k∈S(i)} (W_k − W_i).
template <int nv>
void undivided_laplacian(const fem::EdgeGraph& g, bool symmetric, const std::vector<double>& W, std::vector<double>& L) {
  const long nd = g.num_dofs;
  L.resize(std::size_t(nd * nv));
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nd; ++i) {
    double Li[nv] = {};
    const double* Wi = &W[std::size_t(i * nv)];
    for (int q = g.node_ptr[std::size_t(i)]; q < g.node_ptr[std::size_t(i) + 1]; ++q) {
      if (!in_stencil(g, symmetric, i, g.node_edge[std::size_t(q)])) continue;
      const double* Wj = &W[std::size_t(g.node_nbr[std::size_t(q)] * nv)];
      for (int k = 0; k < nv; ++k) Li[k] += Wj[k] - Wi[k];
    }
    for (int k = 0; k < nv; ++k) L[std::size_t(i * nv + k)] = Li[k];
  }
}

// d_e = c2_e (W_b − W_a) − (χ_b s_b L_b − χ_a s_a L_a) (symmetric form) or
// c2_e (W_b − W_a) − c4_e (L_b − L_a) (edge form), per edge; the caller gathers them per node.
template <int nv>
void dissipation_fluxes(const fem::EdgeGraph& g, bool symmetric, const std::vector<double>& W,
                        const std::vector<double>& L, const std::vector<double>& c2, const std::vector<double>& c4,
                        const std::vector<double>& s, std::vector<double>& De) {
  const long ne = long(g.num_edges());
  De.resize(std::size_t(ne * nv));
#pragma omp parallel for schedule(static)
  for (long e = 0; e < ne; ++e) {
    const auto [a, b] = g.edges[std::size_t(e)];
    const double ce = c2[std::size_t(e)];
    double xa = c4[std::size_t(e)], xb = xa;
    if (symmetric) {
      xa = in_stencil(g, true, a, e) ? s[std::size_t(a)] : 0.0;
      xb = in_stencil(g, true, b, e) ? s[std::size_t(b)] : 0.0;
    }
    for (int k = 0; k < nv; ++k)
      De[std::size_t(e * nv + k)] = ce * (W[std::size_t(b * nv + k)] - W[std::size_t(a * nv + k)]) -
                                    (xb * L[std::size_t(b * nv + k)] - xa * L[std::size_t(a * nv + k)]);
  }
}

// s_k += Σ over the edges q of node i of sign_q E[edge_q · nv + k], in the node's CSR order (the
// sum does not depend on the thread count).
template <int nv>
inline void gather_edges(const fem::EdgeGraph& g, const std::vector<double>& E, long i, double* s) {
  for (int q = g.node_ptr[std::size_t(i)]; q < g.node_ptr[std::size_t(i) + 1]; ++q) {
    const double sg = g.node_sign[std::size_t(q)];
    const double* Ee = &E[std::size_t(g.node_edge[std::size_t(q)] * nv)];
    for (int k = 0; k < nv; ++k) s[k] += sg * Ee[k];
  }
}

}  // namespace dela::euler
