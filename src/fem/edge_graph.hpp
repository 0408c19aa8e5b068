// The edge graph of a simplex mesh, built once from its topology (no positions): the edges
// between dofs, the node CSR of each dof's edges, the incidence lists that let geometric
// coefficients be gathered per edge and per dof in a fixed order, and the boundary faces with
// the boundary dofs. Every list is a plain local array so that a later partition of the mesh
// adds halo exchange without touching the loops that use them.
//
// Determinism: contributions of cells (or faces) are first written into per-slot arrays by a
// parallel loop, then gathered by the owner (edge or dof) over its CSR list in a fixed order.
// Sums therefore never depend on the number of threads.
#pragma once

#include <array>
#include <vector>

#include "fem/simplex_mesh.hpp"

namespace dela::fem {

struct EdgeGraph {
  int dim = 2;
  int num_dofs = 0;
  int pairs_per_cell = 3;                 // (dim + 1) dim / 2
  std::vector<std::array<int, 2>> edges;  // dof pairs, edges[e][0] < edges[e][1]

  // Node CSR: edges of dof i are node_edge[node_ptr[i] .. node_ptr[i+1]), with the neighbour
  // dof and the sign (+1 if i == edges[e][0]) of the edge seen from i.
  std::vector<int> node_ptr, node_edge, node_nbr;
  std::vector<signed char> node_sign;

  // Cell pair slots: slot s = c * pairs_per_cell + p for the local pair p = (a, b), a < b
  // (local_pairs); slot_edge[s] is its edge and slot_sign[s] = +1 if dof(a) == edges[e][0].
  std::vector<std::array<int, 2>> local_pairs;
  std::vector<int> slot_edge;
  std::vector<signed char> slot_sign;
  // Edge -> its cell slots (CSR, each edge's slots in increasing order), for gathering
  // per-edge coefficients.
  std::vector<int> edge_ptr, edge_slot;
  // Cell blocks of cell_block cells (a fixed size, not the thread count): a cell loop that runs
  // each block in one thread, in increasing cell order, can add a slot's term straight into its
  // edge when all the edge's cells lie in one block (slot_code[s] = e >= 0): the terms then
  // arrive in edge_slot order. The other edges ("straddling", straddle_edge, increasing) take
  // their terms from a buffer, slot_code[s] = -1 - position, the positions of each straddling
  // edge's slots consecutive in edge_slot order (CSR straddle_ptr).
  int cell_block = 8192;
  std::vector<int> slot_code, straddle_edge, straddle_ptr;
  // Dof -> its cell corners (CSR of c * (dim + 1) + a), for gathering per-dof quantities.
  std::vector<int> dof_ptr, dof_corner;

  // Boundary faces (from the mesh): their nodes, the node of the owning cell opposite each face
  // (orients the normal outwards) and group.
  std::vector<int> face_opposite;
  // Boundary dofs (sorted) and, per boundary dof, its face corners f * dim + a (CSR).
  std::vector<int> bdofs, bdof_ptr, bdof_corner;
  // Position of each dof in bdofs, -1 if interior.
  std::vector<int> bdof_index;
  // 1 for the edges of boundary faces (both ends on the boundary, along the surface), else 0.
  std::vector<unsigned char> surface_edge;

  std::size_t num_edges() const { return edges.size(); }
};

EdgeGraph build_edge_graph(const SimplexMesh& m);
// Sets the cell blocks (cell_block > 0, even: a two-cell batch never straddles two blocks) and
// their slot codes; build_edge_graph uses the default size. Any size gives the same geometry.
void set_cell_blocks(EdgeGraph& g, int cell_block);

}  // namespace dela::fem
