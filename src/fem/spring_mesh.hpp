// Spring-analogy mesh motion as a function of (t, y), for the moving fluid mesh of the coupled
// aeroelastic system (Seber & Bendiksen 2008, Sec. II.C: Batina-type edge springs, stiffness
// from the current edge length, a few Jacobi sweeps per evaluation). Pure geometry: positions
// and velocities in, velocities out; no physics, no history.
//
// Node classes. Every node is either free (its position is part of the ODE state, block
// `mesh` of the owner) or prescribed with a class index c >= 0 (its position and velocity are
// given by the owner as functions of (t, y)): the deforming wall (c = 0 by convention, from
// the structure's shape functions) and the fixed far field / symmetry planes (c = 1, velocity
// zero), or any other boundary the owner moves.
//
// Formulation (why it is exact for what matters). With x_f the free positions in the state
// and (X_b, V_b) the prescribed positions and velocities,
//   dx_f/dt = v_f = J^n(g),   g_i = sum_b w_ib V_b,                                       (1)
// where
//   - g is a Shepard (inverse-distance) interpolation of the prescribed velocities, with
//     weights w_ib = d_ib^-p / sum d^-p over the K nearest prescribed nodes of each class
//     (d_ib = |x0_i - x0_b|, reference positions: the weights are constants, so g is a linear
//     function of y only and sum_b w_ib = 1: a uniform V_b gives g = V_b everywhere);
//   - J is one Jacobi sweep of the edge-spring equilibrium sum_j k_ij (v_j - v_i) = 0 at the
//     current positions,
//       J(v)_i = sum_j w_ij v_j / sum_j w_ij   (free i; prescribed v_j = V_j),
//       k_ij = 1 / |x_i - x_j|                  (Batina: the current length, nonlinear),
//     and, by default, the linear-precision correction
//       w_ij = k_ij (1 + lambda_i . d_ij),  d_ij = x_j - x_i,
//       lambda_i = -M_i^-1 b_i,  M_i = sum_j k_ij d_ij d_ij^T,  b_i = sum_j k_ij d_ij,
//     which makes sum_j w_ij d_ij = 0, so an affine velocity field v = A x + c is a fixed
//     point of J on any mesh (plain springs keep only constants; `linear_precision = false`).
// Consequences:
//   (a) the wall moves with the structure's surface velocity exactly (it is prescribed, never
//       smoothed), and the fluid sees positions whose time derivative is exactly the
//       velocities it is given (free: (1) is their ODE; wall: the owner's X_b(y) and V_b(y) =
//       dX_b/dt); the Euler model carries its nodal volumes in the state and integrates them
//       with that same velocity, so the discrete GCL holds whatever J^n(g) is;
//   (b) nothing depends on a previous evaluation: an adaptive step can be rejected and
//       retried (DESIGN.md). The paper's sweeps start from the previous step's displacement;
//       here the start g is a function of y and the positions integrate the result, so the
//       interior displacement is close to the Shepard interpolation of the boundary
//       displacements, smoothed by the springs (n = 3 as in the paper);
//   (c) a rigid translation of every prescribed node moves every free node with it (g is
//       that translation, and J keeps constants), exactly.
// Cost. The Shepard stencil is found once, at construction, by an exact K-nearest search in a
// k-d tree of each class's prescribed nodes (O(N log N); the same stencil, weights and
// summation order as a brute-force scan, ties going to the lower prescribed index). Per
// evaluation the spring weights depend on the positions only, so velocities() computes
// 1/|x_i - x_j| once per edge (the same number from either end), the weights once per free
// node (one gather of the neighbours per node, the first sweep fused in), then the remaining
// sweeps as weighted averages over the same CSR arrays: O(nodes x neighbours), about a fifth
// of the Euler residual's cost per node (M_i summed as its upper triangle, in 3-D in SSE2 pairs;
// the edge lengths two edges per packed square root). Every loop is over edges or free nodes, each writing
// only its own entries, so the result does not depend on the number of OpenMP threads (no
// reductions across nodes). The
// work buffers are members: one object is not to be used from two threads at once.
// An inverted or degenerate cell (measure <= 1e-12 of the mean reference measure) is a
// RecoverableStateError (the integrator retries with a smaller step).
#pragma once

#include <span>
#include <vector>

#include "fem/simplex_mesh.hpp"

namespace dela::fem {

struct SpringMeshOptions {
  int sweeps = 3;                // Jacobi sweeps per evaluation (the paper: about three)
  int guess_neighbours = 4;      // K nearest prescribed nodes per class in the Shepard guess
  double guess_power = 3.0;      // p of the inverse-distance weights
  bool linear_precision = true;  // the correction of the spring weights (header)
  int threads = 0;               // OpenMP threads of the loops (0: the ambient setting)
};

class SpringMesh {
 public:
  // node_class: per node, -1 (free) or a class index >= 0 (prescribed). Throws
  // std::invalid_argument if there is no prescribed node or the sizes disagree.
  SpringMesh(const SimplexMesh& m, std::vector<int> node_class, SpringMeshOptions o = {});

  int dim() const { return dim_; }
  const std::vector<int>& free_nodes() const { return free_; }
  const std::vector<int>& prescribed_nodes() const { return pres_; }
  // Position of node n in free_nodes() / prescribed_nodes(), -1 if not there.
  int free_index(int n) const { return free_index_[std::size_t(n)]; }
  int prescribed_index(int n) const { return pres_index_[std::size_t(n)]; }

  // The Shepard guess g (dim per node; prescribed nodes get V) from the prescribed velocities
  // v_pres (dim per prescribed node, in prescribed_nodes() order).
  void guess(std::span<const double> v_pres, std::vector<double>& v) const;
  // One Jacobi sweep of the springs at positions x (dim per node) on v (dim per node):
  // free nodes updated, prescribed nodes kept.
  void sweep(const std::vector<double>& x, std::vector<double>& v) const;
  // The Shepard stencil of free node f (free_nodes() order): prescribed indices and weights
  // (sum 1), class by class, nearest first.
  std::span<const int> stencil_nodes(std::size_t f) const;
  std::span<const double> stencil_weights(std::size_t f) const;
  // v = J^n(g): all node velocities (dim per node) at positions x.
  void velocities(const std::vector<double>& x, std::span<const double> v_pres,
                  std::vector<double>& v) const;
  // Throws RecoverableStateError naming the cell and time if a cell of x is inverted or
  // degenerate; returns the smallest cell measure otherwise.
  double check_cells(const std::vector<double>& x, double t) const;

 private:
  // w_, sw_ at positions x; with v, also one sweep of v (vn_ holds v's prescribed values)
  void spring_weights(const std::vector<double>& x, std::vector<double>* v) const;
  void sweep_with_weights(std::vector<double>& v) const;     // one sweep; vn_ holds v's prescribed values
  int threads() const;

  const SimplexMesh* m_;
  int dim_;
  SpringMeshOptions o_;
  std::vector<int> cls_, free_, pres_, free_index_, pres_index_;
  std::vector<int> nbr_ptr_, nbr_;            // node adjacency (CSR, from the cells)
  std::vector<int> edge_of_, edge_a_, edge_b_;  // edge per adjacency entry; edges with a free end
  int max_degree_ = 0;                        // most neighbours of a free node
  std::size_t stencil_ = 0;                   // Shepard stencil size (the same for every free node)
  std::vector<int> guess_node_;               // stencil_ prescribed indices per free node
  std::vector<double> guess_w_;
  double degenerate_measure_ = 0.0;
  mutable std::vector<double> vn_;
  mutable std::vector<double> w_;             // spring weights per adjacency entry of the free nodes
  mutable std::vector<double> sw_;            // their sum per free node
  mutable std::vector<double> k_;             // 1 / length per edge
};

}  // namespace dela::fem
