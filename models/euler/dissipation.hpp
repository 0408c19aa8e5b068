// Jameson–Mavriplis artificial dissipation on the edge graph (undivided, node based), the
// freezable part of the Euler rhs. Templates on the number of components so that the model
// (nv = d + 2) and the linear-stability test (nv = 1, frozen coefficients) run the same kernels.
//
//   L_i  = Σ_{k∈S(i)} (W_k − W_i)        S(i): all neighbours of an interior dof; at a boundary
//                                        dof those along boundary-face edges (`surface`) or none
//   ν_i  = |Σ_k (p_k − p_i)| / Σ_k (p_k + p_i)  (pressure switch, all neighbours)
//   c2_ab = λ_ab κ2 max(ν_a, ν_b),   s_i = (1/n_i) Σ_{e∋i} λ_e max(0, κ4 − κ2 max(ν_a, ν_b))
//   d_ab = c2_ab (W_b − W_a) − (χ_b s_b L_b − χ_a s_a L_a)    added to a, subtracted from b
// with χ_a = 1 if b ∈ S(a), else 0. Write L = −Q W (Q: row i is the graph Laplacian of the
// stencil S(i)); then the fourth difference is D = −Qᵀ S Q W, symmetric negative
// semi-definite for any frozen s ≥ 0, and −M⁻¹(K_c2 + Qᵀ S Q) has real eigenvalues ≤ 0 (M the
// lumped mass, K_c2 the c2-weighted graph Laplacian). Σ_i D_i = 0 since each flux d_ab is
// added to a and subtracted from b (conservative). Where c4 is uniform and S(i) is every
// neighbour it is the Jameson–Mavriplis edge form −c4 (L_b − L_a).
//
// Why (session 6). Session 5 used the edge form with L = 0 at boundary dofs: D = −K_c4 P K W
// (P the projection on interior dofs). For varying c4 this is neither symmetric nor similar to
// a semi-definite operator and it amplifies some modes (tests/euler/test_dissipation.cpp finds
// eigenvalues of positive real part on a small box); it also left the edges along a wall with
// no fourth difference at all, so odd-even modes along the surface were undamped. The full
// L at boundary dofs is O(h ∂W/∂n) there (the neighbours lie on one side), a first-order error
// in the boundary layer of nodes (euler/README.md); the surface stencil S(i) is one-sided only
// where surfaces meet (lines in 3-D, points in 2-D).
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
