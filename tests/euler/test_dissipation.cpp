// Linear stability of the artificial dissipation (euler/dissipation.hpp): the operator
// W -> D(W) for one scalar component with frozen coefficients, assembled column by column
// from the model's own kernels on a jittered 3-D box with boundary faces on all sides.
// A damping dissipation needs M⁻¹A with eigenvalues of non-positive real part (M the lumped
// mass) and, for a monotone energy W·MW, a negative semi-definite symmetric part of A.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <cmath>
#include <random>

#include "euler/dissipation.hpp"
#include "fem/p1_geometry.hpp"
#include "fem/simplex_box.hpp"

namespace dela::euler {
namespace {

struct Box {
  fem::SimplexMesh mesh;
  fem::EdgeGraph graph;
  fem::EdgeGeometry eg;
  std::vector<double> c2, c4, s;  // frozen coefficients: c2, c4 per edge, s per dof
};

// Coefficients λ_e r_e with λ_e = |η_e| (the geometric part of the spectral radius) and r_e
// random in [0.05, 1] (a varying flow speed and pressure switch).
Box box(double c2_scale) {
  fem::BoxSpec b;
  b.dim = 3;
  b.n = {4, 4, 4};
  b.lo = {0, 0, 0};
  b.hi = {1, 1, 1};
  b.jitter = 0.25;
  Box B;
  B.mesh = fem::box_mesh(b);
  B.graph = fem::build_edge_graph(B.mesh);
  fem::CellGeometry cg;
  fem::cell_geometry(B.mesh, B.mesh.x, cg);
  fem::edge_geometry(B.mesh, B.graph, cg, B.eg, true);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  const std::size_t ne = B.graph.num_edges();
  B.c2.resize(ne);
  B.c4.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    B.c4[e] = B.eg.eta_norm[e] * u(rng);
    B.c2[e] = c2_scale * B.eg.eta_norm[e] * u(rng);
  }
  // s_i as dissipation_coefficients forms it: the mean c4 of the dof's edges
  B.s.assign(std::size_t(B.graph.num_dofs), 0.0);
  for (int i = 0; i < B.graph.num_dofs; ++i) {
    const int q0 = B.graph.node_ptr[std::size_t(i)], q1 = B.graph.node_ptr[std::size_t(i) + 1];
    for (int q = q0; q < q1; ++q) B.s[std::size_t(i)] += B.c4[std::size_t(B.graph.node_edge[std::size_t(q)])];
    B.s[std::size_t(i)] /= (q1 - q0);
  }
  return B;
}

// A_ij = D_i(e_j), from the model's kernels: the symmetric form or the edge form.
Eigen::MatrixXd assemble(const Box& B, bool symmetric) {
  const int n = B.graph.num_dofs;
  Eigen::MatrixXd A(n, n);
  std::vector<double> W(static_cast<std::size_t>(n)), L, De;
  for (int j = 0; j < n; ++j) {
    std::fill(W.begin(), W.end(), 0.0);
    W[std::size_t(j)] = 1.0;
    undivided_laplacian<1>(B.graph, symmetric, W, L);
    dissipation_fluxes<1>(B.graph, symmetric, W, L, B.c2, B.c4, B.s, De);
    for (int i = 0; i < n; ++i) {
      double d = 0.0;
      gather_edges<1>(B.graph, De, i, &d);
      A(i, j) = d;
    }
  }
  return A;
}

double max_real_eigenvalue_over_mass(const Box& B, const Eigen::MatrixXd& A) {
  Eigen::MatrixXd MA = A;
  for (int i = 0; i < A.rows(); ++i) MA.row(i) /= B.eg.lumped[std::size_t(i)];
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(MA, false).eigenvalues();
  return ev.real().maxCoeff();
}

double max_symmetric_eigenvalue(const Eigen::MatrixXd& A) {
  const Eigen::MatrixXd S = 0.5 * (A + A.transpose());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
}

TEST(Dissipation, SymmetricFormIsNegativeSemiDefiniteAndConservative) {
  for (const double c2_scale : {0.0, 0.5}) {
    const Box B = box(c2_scale);
    ASSERT_GT(B.graph.bdofs.size(), 50u);  // the boundary stencils are exercised
    const Eigen::MatrixXd A = assemble(B, true);
    const double scale = A.cwiseAbs().maxCoeff();
    // conservative: Σ_i D_i(W) = 0 for every W
    EXPECT_LT(A.colwise().sum().cwiseAbs().maxCoeff(), 1e-14 * scale) << "c2 scale " << c2_scale;
    EXPECT_LT((A - A.transpose()).cwiseAbs().maxCoeff(), 1e-14 * scale) << "c2 scale " << c2_scale;
    EXPECT_LT(max_symmetric_eigenvalue(A), 1e-12 * scale) << "c2 scale " << c2_scale;
    // the eigenvalues scale like the operator over the mass: compare with that
    const double mscale = scale / *std::min_element(B.eg.lumped.begin(), B.eg.lumped.end());
    EXPECT_LT(max_real_eigenvalue_over_mass(B, A), 1e-12 * mscale) << "c2 scale " << c2_scale;
  }
}

// The edge form (the default, `[euler] dissipation = edge`): −K_c4 P K, the coefficients
// outside the projected Laplacian. Conservative too; its
// eigenvalues over the mass stay in the left half plane on this box (measured: max real part
// 1e-14 of the scale, round-off), so the suspicion that it has growing modes is not confirmed
// here; but its symmetric part is indefinite, so W·MW can grow (a non-normal transient), and
// the test above is not passed by just any dissipation.
TEST(Dissipation, EdgeFormIsNotEnergyStable) {
  const Box B = box(0.0);
  const Eigen::MatrixXd A = assemble(B, false);
  const double scale = A.cwiseAbs().maxCoeff();
  EXPECT_LT(A.colwise().sum().cwiseAbs().maxCoeff(), 1e-14 * scale);
  const double sym = max_symmetric_eigenvalue(A);
  const double mscale = scale / *std::min_element(B.eg.lumped.begin(), B.eg.lumped.end());
  const double re = max_real_eigenvalue_over_mass(B, A);
  std::printf("edge form: max eig of the symmetric part %.3e (scale %.3e), max real eig of M^-1 A %.3e (scale %.3e)\n",
              sym, scale, re, mscale);
  EXPECT_GT(sym, 1e-3 * scale);
  EXPECT_GT((A - A.transpose()).cwiseAbs().maxCoeff(), 1e-3 * scale);
}

}  // namespace
}  // namespace dela::euler
