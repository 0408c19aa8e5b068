#include "fem/simplex_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace dela::fem {

int SimplexMesh::group_index(const std::string& name) const {
  for (std::size_t g = 0; g < groups.size(); ++g)
    if (groups[g] == name) return int(g);
  return -1;
}

double simplex_measure(int dim, const double* const* p) {
  if (dim == 2) {
    const double ax = p[1][0] - p[0][0], ay = p[1][1] - p[0][1];
    const double bx = p[2][0] - p[0][0], by = p[2][1] - p[0][1];
    return 0.5 * (ax * by - ay * bx);
  }
  double a[3], b[3], c[3];
  for (int k = 0; k < 3; ++k) a[k] = p[1][k] - p[0][k], b[k] = p[2][k] - p[0][k], c[k] = p[3][k] - p[0][k];
  return (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
          a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
}

double cell_measure(const SimplexMesh& m, const std::vector<double>& x, std::size_t c) {
  const double* p[4];
  const int* n = m.cell(c);
  for (int a = 0; a <= m.dim; ++a) p[a] = &x[std::size_t(n[a]) * std::size_t(m.dim)];
  return simplex_measure(m.dim, p);
}

double cell_quality(const SimplexMesh& m, const std::vector<double>& x, std::size_t c) {
  const int* n = m.cell(c);
  const std::size_t d = std::size_t(m.dim);
  double edges = 0.0;
  for (int a = 0; a <= m.dim; ++a)
    for (int b = a + 1; b <= m.dim; ++b)
      for (std::size_t k = 0; k < d; ++k) {
        const double e = x[std::size_t(n[a]) * d + k] - x[std::size_t(n[b]) * d + k];
        edges += e * e;
      }
  const double v = std::abs(cell_measure(m, x, c));
  if (!(edges > 0)) return 0.0;
  return m.dim == 2 ? 4.0 * std::sqrt(3.0) * v / edges : 12.0 * std::cbrt(9.0 * v * v) / edges;
}

CellQuality cell_quality(const SimplexMesh& m, double threshold) {
  CellQuality r;
  r.threshold = threshold;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const double q = cell_quality(m, m.x, c);
    if (q < r.worst) r.worst = q, r.worst_cell = c;
    if (q < threshold) ++r.below;
  }
  return r;
}

namespace {

std::string nodes_text(const int* n, int k) {
  std::string s;
  for (int a = 0; a < k; ++a) s += (a ? ", " : "") + std::to_string(n[a]);
  return s;
}

// Sorted dof tuple of a face, as a key.
std::vector<int> face_key(const std::vector<int>& dof, const int* n, int k) {
  std::vector<int> key(n, n + k);
  for (int& v : key) v = dof[std::size_t(v)];
  std::sort(key.begin(), key.end());
  return key;
}

}  // namespace

std::vector<std::string> cell_problems(const SimplexMesh& m, const std::vector<double>& x,
                                       std::size_t max_messages) {
  std::vector<std::string> r;
  const std::size_t nc = m.num_cells();
  if (nc == 0) return {"mesh has no cells"};
  double mean = 0.0;
  for (std::size_t c = 0; c < nc; ++c) mean += std::abs(cell_measure(m, x, c));
  mean /= double(nc);
  for (std::size_t c = 0; c < nc && r.size() < max_messages; ++c) {
    const double v = cell_measure(m, x, c);
    if (!(std::abs(v) > 1e-12 * mean) || v < 0)
      r.push_back(std::string(m.dim == 2 ? "triangle " : "tetrahedron ") + std::to_string(c) +
                  " (nodes " + nodes_text(m.cell(c), m.dim + 1) + ") is " +
                  (v < 0 && std::abs(v) > 1e-12 * mean ? "inverted" : "degenerate") +
                  " (measure " + std::to_string(v) + ")");
  }
  return r;
}

std::vector<std::string> finalize(SimplexMesh& m, const std::vector<std::pair<int, int>>& periodic) {
  std::vector<std::string> r;
  const int k = m.dim + 1;
  const std::size_t nn = m.num_nodes(), nc = m.num_cells();
  // Orientation: every cell positive. Degenerate cells are reported, not flipped.
  for (std::size_t c = 0; c < nc; ++c)
    if (cell_measure(m, m.x, c) < 0) std::swap(m.cells[c * std::size_t(k)], m.cells[c * std::size_t(k) + 1]);
  auto deg = cell_problems(m, m.x, 5);
  r.insert(r.end(), deg.begin(), deg.end());

  // Periodic dofs: union-find over (node, master), the smallest node id represents a class.
  std::vector<int> parent(nn);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[std::size_t(a)] != a) a = parent[std::size_t(a)] = parent[std::size_t(parent[std::size_t(a)])];
    return a;
  };
  for (auto [a, b] : periodic) {
    const int ra = find(a), rb = find(b);
    if (ra != rb) parent[std::size_t(std::max(ra, rb))] = std::min(ra, rb);
  }
  std::vector<char> used(nn, 0);
  for (int v : m.cells) used[std::size_t(v)] = 1;
  for (std::size_t i = 0; i < nn && r.size() < 10; ++i)
    if (!used[i]) r.push_back("node " + std::to_string(i) + " belongs to no cell");
  m.dof.assign(nn, -1);
  std::vector<int> root_dof(nn, -1);
  m.num_dofs = 0;
  for (std::size_t i = 0; i < nn; ++i) {
    const int ri = find(int(i));
    if (root_dof[std::size_t(ri)] < 0) root_dof[std::size_t(ri)] = m.num_dofs++;
    m.dof[i] = root_dof[std::size_t(ri)];
  }
  for (std::size_t c = 0; c < nc; ++c) {
    const int* n = m.cell(c);
    for (int a = 0; a < k; ++a)
      for (int b = a + 1; b < k; ++b)
        if (m.dof[std::size_t(n[a])] == m.dof[std::size_t(n[b])])
          r.push_back("cell " + std::to_string(c) + " (nodes " + nodes_text(n, k) +
                      ") has two nodes identified by the periodic constraint: the mesh is too "
                      "coarse across the periodic direction");
  }

  // Faces of the cell complex used once (in dof space) are the domain boundary.
  std::map<std::vector<int>, int> count;
  int local[4];
  for (std::size_t c = 0; c < nc; ++c) {
    const int* n = m.cell(c);
    for (int skip = 0; skip < k; ++skip) {
      int j = 0;
      for (int a = 0; a < k; ++a)
        if (a != skip) local[j++] = n[a];
      ++count[face_key(m.dof, local, m.dim)];
    }
  }
  std::vector<int> faces, groups;
  std::map<std::vector<int>, int> covered;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    auto key = face_key(m.dof, m.face(f), m.dim);
    auto it = count.find(key);
    if (it == count.end()) {
      r.push_back("boundary face " + std::to_string(f) + " (nodes " + nodes_text(m.face(f), m.dim) +
                  ") of group '" + m.groups[std::size_t(m.face_group[f])] + "' is no face of a cell");
      continue;
    }
    if (it->second != 1) continue;  // periodic interior face
    if (covered.count(key)) continue;  // a face in two groups: first wins
    covered[key] = 1;
    faces.insert(faces.end(), m.face(f), m.face(f) + m.dim);
    groups.push_back(m.face_group[f]);
  }
  std::size_t missing = 0;
  for (const auto& [key, n] : count)
    if (n == 1 && !covered.count(key)) {
      if (missing++ < 3)
        r.push_back("a boundary face (dofs " + nodes_text(key.data(), m.dim) +
                    ") belongs to no boundary physical group");
    }
  m.faces = std::move(faces);
  m.face_group = std::move(groups);
  return r;
}

}  // namespace dela::fem
