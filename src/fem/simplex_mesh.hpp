// Simplex meshes for the fluid: triangles (dim = 2) or tetrahedra (dim = 3) with named boundary
// groups and an optional periodic identification of nodes. Pure topology and positions; no
// physics. Node positions are stored flat, `dim` values per node.
//
// Periodic meshes: every geometric node keeps its own position (elements are never wrapped),
// and `dof[node]` names the unknown it carries; two nodes identified by a periodic constraint
// share one dof. Boundary faces whose dofs match another boundary face's dofs are interior
// faces of the periodic domain and are dropped by `finalize`.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace dela::fem {

struct SimplexMesh {
  int dim = 2;                         // 2: triangles, 3: tetrahedra
  std::vector<double> x;               // dim coordinates per node
  std::vector<int> cells;              // dim + 1 nodes per cell (positive orientation)
  std::vector<int> faces;              // dim nodes per boundary face
  std::vector<int> face_group;         // index into `groups` per face
  std::vector<std::string> groups;     // boundary group names
  std::vector<int> dof;                // unknown of each node (periodic identification)
  int num_dofs = 0;

  std::size_t num_nodes() const { return x.size() / std::size_t(dim); }
  std::size_t num_cells() const { return cells.size() / std::size_t(dim + 1); }
  std::size_t num_faces() const { return faces.size() / std::size_t(dim); }
  int nodes_per_cell() const { return dim + 1; }
  const int* cell(std::size_t c) const { return &cells[c * std::size_t(dim + 1)]; }
  const int* face(std::size_t f) const { return &faces[f * std::size_t(dim)]; }
  int group_index(const std::string& name) const;  // -1 if absent
};

// Signed measure (area, volume) of a simplex of dim + 1 points (pointers to dim coordinates).
double simplex_measure(int dim, const double* const* p);
// Signed measure of cell c with the positions `x` (dim per node).
double cell_measure(const SimplexMesh& m, const std::vector<double>& x, std::size_t c);

// Sorts out a freshly read mesh: flips negatively oriented cells, merges periodic dofs given as
// (node, master) pairs, numbers dofs 0..num_dofs-1, drops periodic interior faces.
// Returns one message per problem (degenerate cells with id and nodes, nodes in no cell,
// boundary faces of the cell complex in no group, group faces that are not boundary faces).
std::vector<std::string> finalize(SimplexMesh& m, const std::vector<std::pair<int, int>>& periodic);

// Degenerate (|measure| <= 1e-12 * mean) or inverted (measure < 0) cells for the positions x,
// one message each with the cell id and its nodes; at most `max_messages`.
std::vector<std::string> cell_problems(const SimplexMesh& m, const std::vector<double>& x,
                                       std::size_t max_messages = 5);

// Shape quality of the cells, the mean ratio: q = 1 for the regular simplex, q -> 0 for a
// degenerate one, independent of the cell's size:
//   3-D  q = 12 (3 |V|)^(2/3) / sum of the 6 squared edge lengths,
//   2-D  q = 4 sqrt(3) |A| / sum of the 3 squared edge lengths
// (Liu & Joe 1994's mean-ratio measure; right-angled corner simplex: 0.840 in 3-D, 0.866 in 2-D).
// A sliver (four nearly coplanar nodes with fair edges) has q near 0, which the measure test of
// cell_problems does not see; such cells are where an explicit Euler run fails first.
struct CellQuality {
  double worst = 1.0;         // smallest q
  std::size_t worst_cell = 0;
  std::size_t below = 0;      // cells with q < threshold
  double threshold = 0.1;
};
double cell_quality(const SimplexMesh& m, const std::vector<double>& x, std::size_t c);
CellQuality cell_quality(const SimplexMesh& m, double threshold = 0.1);

}  // namespace dela::fem
