#include "fem/edge_graph.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace dela::fem {

void set_cell_blocks(EdgeGraph& g, int cell_block) {
  if (cell_block <= 0 || cell_block % 2) throw std::invalid_argument("edge graph: cell block size must be positive and even");
  g.cell_block = cell_block;
  const std::size_t ne = g.num_edges();
  g.straddle_edge.clear();
  g.slot_code.resize(g.edge_slot.size());
  g.straddle_ptr.assign(1, 0);
  for (std::size_t e = 0; e < ne; ++e) {
    const int q0 = g.edge_ptr[e], q1 = g.edge_ptr[e + 1];
    const auto block = [&](int q) { return std::size_t(g.edge_slot[std::size_t(q)]) / std::size_t(g.pairs_per_cell) / std::size_t(cell_block); };
    const bool straddles = block(q0) != block(q1 - 1);  // slots in increasing order: first and last cell
    if (straddles) g.straddle_edge.push_back(int(e));
    for (int q = q0; q < q1; ++q)
      g.slot_code[std::size_t(g.edge_slot[std::size_t(q)])] = straddles ? -1 - g.straddle_ptr.back() - (q - q0) : int(e);
    if (straddles) g.straddle_ptr.push_back(g.straddle_ptr.back() + (q1 - q0));
  }
}

EdgeGraph build_edge_graph(const SimplexMesh& m) {
  EdgeGraph g;
  g.dim = m.dim;
  g.num_dofs = m.num_dofs;
  const int k = m.dim + 1;
  for (int a = 0; a < k; ++a)
    for (int b = a + 1; b < k; ++b) g.local_pairs.push_back({a, b});
  g.pairs_per_cell = int(g.local_pairs.size());
  const std::size_t nc = m.num_cells();

  // Edges: unique dof pairs, numbered in sorted order (deterministic).
  std::vector<std::array<int, 2>> all;
  all.reserve(nc * std::size_t(g.pairs_per_cell));
  for (std::size_t c = 0; c < nc; ++c) {
    const int* n = m.cell(c);
    for (auto [a, b] : g.local_pairs) {
      int i = m.dof[std::size_t(n[a])], j = m.dof[std::size_t(n[b])];
      all.push_back({std::min(i, j), std::max(i, j)});
    }
  }
  g.edges = all;
  std::sort(g.edges.begin(), g.edges.end());
  g.edges.erase(std::unique(g.edges.begin(), g.edges.end()), g.edges.end());
  const std::size_t ne = g.edges.size();

  g.slot_edge.resize(all.size());
  g.slot_sign.resize(all.size());
  for (std::size_t c = 0; c < nc; ++c) {
    const int* n = m.cell(c);
    for (int p = 0; p < g.pairs_per_cell; ++p) {
      const std::size_t s = c * std::size_t(g.pairs_per_cell) + std::size_t(p);
      const auto e = std::lower_bound(g.edges.begin(), g.edges.end(), all[s]) - g.edges.begin();
      g.slot_edge[s] = int(e);
      g.slot_sign[s] = m.dof[std::size_t(n[g.local_pairs[std::size_t(p)][0]])] == g.edges[std::size_t(e)][0] ? 1 : -1;
    }
  }
  auto csr = [](std::size_t n, const std::vector<int>& owner, std::vector<int>& ptr,
                std::vector<int>& items) {
    ptr.assign(n + 1, 0);
    for (int o : owner) ++ptr[std::size_t(o) + 1];
    for (std::size_t i = 0; i < n; ++i) ptr[i + 1] += ptr[i];
    items.resize(owner.size());
    std::vector<int> fill(ptr.begin(), ptr.end() - 1);
    for (std::size_t s = 0; s < owner.size(); ++s) items[std::size_t(fill[std::size_t(owner[s])]++)] = int(s);
  };
  csr(ne, g.slot_edge, g.edge_ptr, g.edge_slot);
  set_cell_blocks(g, g.cell_block);
  std::vector<int> corner_dof(nc * std::size_t(k));
  for (std::size_t s = 0; s < corner_dof.size(); ++s) corner_dof[s] = m.dof[std::size_t(m.cells[s])];
  csr(std::size_t(g.num_dofs), corner_dof, g.dof_ptr, g.dof_corner);

  // Node CSR of edges.
  std::vector<int> owner(2 * ne);
  for (std::size_t e = 0; e < ne; ++e) owner[2 * e] = g.edges[e][0], owner[2 * e + 1] = g.edges[e][1];
  std::vector<int> items;
  csr(std::size_t(g.num_dofs), owner, g.node_ptr, items);
  g.node_edge.resize(items.size());
  g.node_nbr.resize(items.size());
  g.node_sign.resize(items.size());
  for (std::size_t q = 0; q < items.size(); ++q) {
    const std::size_t e = std::size_t(items[q]) / 2, end = std::size_t(items[q]) % 2;
    g.node_edge[q] = int(e);
    g.node_nbr[q] = g.edges[e][1 - end];
    g.node_sign[q] = end == 0 ? 1 : -1;
  }

  // Boundary faces: the opposite node of the owning cell (faces matched by their node ids).
  std::map<std::vector<int>, int> face_cell_opp;
  for (std::size_t c = 0; c < nc; ++c) {
    const int* n = m.cell(c);
    for (int skip = 0; skip < k; ++skip) {
      std::vector<int> key;
      for (int a = 0; a < k; ++a)
        if (a != skip) key.push_back(n[a]);
      std::sort(key.begin(), key.end());
      face_cell_opp[key] = n[skip];
    }
  }
  const std::size_t nf = m.num_faces();
  g.face_opposite.resize(nf);
  std::vector<int> fdof(nf * std::size_t(m.dim));
  for (std::size_t f = 0; f < nf; ++f) {
    std::vector<int> key(m.face(f), m.face(f) + m.dim);
    std::sort(key.begin(), key.end());
    auto it = face_cell_opp.find(key);
    if (it == face_cell_opp.end())
      throw std::logic_error("build_edge_graph: boundary face " + std::to_string(f) + " is no face of a cell");
    g.face_opposite[f] = it->second;
    for (int a = 0; a < m.dim; ++a) fdof[f * std::size_t(m.dim) + std::size_t(a)] = m.dof[std::size_t(m.face(f)[a])];
  }
  g.bdofs = fdof;
  std::sort(g.bdofs.begin(), g.bdofs.end());
  g.bdofs.erase(std::unique(g.bdofs.begin(), g.bdofs.end()), g.bdofs.end());
  g.bdof_index.assign(std::size_t(g.num_dofs), -1);
  for (std::size_t b = 0; b < g.bdofs.size(); ++b) g.bdof_index[std::size_t(g.bdofs[b])] = int(b);
  std::vector<int> fowner(fdof.size());
  for (std::size_t s = 0; s < fdof.size(); ++s) fowner[s] = g.bdof_index[std::size_t(fdof[s])];
  csr(g.bdofs.size(), fowner, g.bdof_ptr, g.bdof_corner);

  // Edges of boundary faces (the surface graph).
  g.surface_edge.assign(ne, 0);
  for (std::size_t f = 0; f < nf; ++f)
    for (int a = 0; a < m.dim; ++a)
      for (int b = a + 1; b < m.dim; ++b) {
        const int i = fdof[f * std::size_t(m.dim) + std::size_t(a)], j = fdof[f * std::size_t(m.dim) + std::size_t(b)];
        if (i == j) continue;
        const std::array<int, 2> key{std::min(i, j), std::max(i, j)};
        const auto e = std::lower_bound(g.edges.begin(), g.edges.end(), key) - g.edges.begin();
        g.surface_edge[std::size_t(e)] = 1;
      }
  return g;
}

}  // namespace dela::fem
