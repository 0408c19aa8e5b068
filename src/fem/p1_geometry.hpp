// P1 (linear simplex) geometric terms as pure functions of the node positions (and velocities):
// cell measures and shape-function gradients, the edge coefficients of the Galerkin flux
// integral, the consistent and lumped mass matrices, boundary face normals and the rate of the
// lumped mass on a moving mesh. No physics.
//
// For a cell c of measure |c| in dim dimensions, with P1 shape functions phi_a:
//   int_c phi_b grad(phi_a)      = |c| / (d+1) grad(phi_a)                       (C_ab)
//   eta_ab = (C_ab - C_ba) / 2   = |c| / (2 (d+1)) (grad(phi_a) - grad(phi_b))   (antisymmetric)
//   int_c phi_a phi_b            = |c| (1 + delta_ab) / ((d+1)(d+2))            (consistent mass)
//   sum_b int_c phi_a phi_b      = |c| / (d+1)                                   (lumped mass)
//   d/dt (|c| / (d+1))           = |c| div(v)_c / (d+1),  div(v)_c = sum_a grad(phi_a).v_a
// the last one exact for a P1 velocity field (d|c|/dt = |c| tr(J^-1 dJ/dt)): the discrete
// geometric conservation law of the lumped volumes. Edge quantities are sums over the cells
// of the edge, taken in the fixed order of EdgeGraph::edge_slot (thread-count independent).
#pragma once

#include <vector>

#include "fem/edge_graph.hpp"
#include "fem/simplex_mesh.hpp"

namespace dela::fem {

struct CellGeometry {
  std::vector<double> measure;  // per cell (signed: negative = inverted)
  std::vector<double> grad;     // (dim + 1) * dim per cell: grad(phi_a), a = 0..dim
  double min_measure = 0.0;
  long min_cell = -1;           // the cell of smallest measure
  std::vector<double> rate;     // d/dt (|c| / (d+1)) per cell (only from the overload with v)
  // moving_geometry only: the terms of the edges that straddle cell blocks (EdgeGraph::slot_code):
  // dim per slot of eta, one of the edge mass, at the slot's position in straddle_ptr.
  std::vector<double> slot_eta, slot_mass;
};

struct EdgeGeometry {
  std::vector<double> eta;        // dim per edge (oriented from edges[e][0] to edges[e][1])
  std::vector<double> eta_norm;   // |eta| per edge
  std::vector<double> edge_mass;  // consistent mass m_ab per edge (a != b)
  std::vector<double> mass_diag;  // consistent mass m_aa per dof
  std::vector<double> lumped;     // lumped mass (row sums) per dof
};

void cell_geometry(const SimplexMesh& m, const std::vector<double>& x, CellGeometry& g);
// The same, plus g.rate from the node velocities v (dim per node) in the same pass.
void cell_geometry(const SimplexMesh& m, const std::vector<double>& x, const std::vector<double>& v,
                   CellGeometry& g);
// eta and eta_norm; with `mass` also edge_mass, mass_diag and lumped (a moving mesh with the
// lumped mass needs only eta: its volumes are carried in the state).
void edge_geometry(const SimplexMesh& m, const EdgeGraph& graph, const CellGeometry& cg,
                   EdgeGeometry& eg, bool mass = true);
// What a moving mesh needs per step, without shape-function gradients (g.grad is left empty):
// g.measure, g.min_measure/min_cell and g.rate, and eta, eta_norm (with `mass` also the mass
// terms) of edge_geometry, equal to cell_geometry + edge_geometry to round-off. It uses
// |c| grad(phi_a) = cofactors of the Jacobian / d! (no division), two cells per SSE2 register;
// the cell pass adds each pair slot's part of eta, |c| (grad(phi_a) - grad(phi_b)) / (2 (d+1))
// with the slot's sign, straight into its edge (in the edges' own slot order: EdgeGraph's cell
// blocks), so that no per-slot array is written and read back but for the few edges that
// straddle two blocks (half of a deforming residual was this geometry; README of the model).
void moving_geometry(const SimplexMesh& m, const EdgeGraph& graph, const std::vector<double>& x,
                     const std::vector<double>& v, CellGeometry& g, EdgeGeometry& eg, bool mass);
// Outward face normals scaled by the face measure (dim per boundary face).
void face_normals(const SimplexMesh& m, const EdgeGraph& graph, const std::vector<double>& x,
                  std::vector<double>& n);
// d/dt of the lumped mass per dof for node velocities v (dim per node).
void lumped_mass_rate(const SimplexMesh& m, const EdgeGraph& graph, const CellGeometry& cg,
                      const std::vector<double>& v, std::vector<double>& rate);
// The same from cg.rate (cell_geometry with velocities).
void lumped_mass_rate(const SimplexMesh& m, const EdgeGraph& graph, const CellGeometry& cg,
                      std::vector<double>& rate);

}  // namespace dela::fem
