// Simplex meshes, edge graph and P1 geometry (src/fem): identities that a wrong sign or factor
// breaks, on jittered 2-D and 3-D box meshes and on a gmsh periodic square.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numeric>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "fem/edge_graph.hpp"
#include "fem/gmsh_simplex.hpp"
#include "fem/p1_geometry.hpp"
#include "fem/simplex_box.hpp"

namespace dela::fem {
namespace {

SimplexMesh jittered(int dim, bool periodic = false) {
  BoxSpec b;
  b.dim = dim;
  b.n = dim == 2 ? std::array<int, 3>{7, 5, 1} : std::array<int, 3>{4, 3, 3};
  b.hi = {2.0, 1.5, 1.0};
  b.jitter = 0.25;
  b.periodic = {periodic, false, false};
  return box_mesh(b);
}

// A jittered mesh with its graph and P1 geometry.
struct Built {
  SimplexMesh m;
  EdgeGraph g;
  CellGeometry cg;
  EdgeGeometry eg;
  explicit Built(int d) : m(jittered(d)), g(build_edge_graph(m)) {
    cell_geometry(m, m.x, cg);
    edge_geometry(m, g, cg, eg);
  }
};

double box_volume(int) { return 3.0; }  // 2 x 1.5 (x 1)

class Geometry : public ::testing::TestWithParam<int> {};

TEST_P(Geometry, GradientsReproduceLinearFunctions) {
  const int d = GetParam();
  const SimplexMesh m = jittered(d);
  CellGeometry cg;
  cell_geometry(m, m.x, cg);
  const double a[3] = {0.3, -1.7, 2.1};
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    double g[3] = {0, 0, 0};
    for (int k = 0; k <= d; ++k) {
      const int n = m.cell(c)[k];
      double f = 0.5;
      for (int r = 0; r < d; ++r) f += a[r] * m.x[std::size_t(n * d + r)];
      for (int r = 0; r < d; ++r) g[r] += cg.grad[(c * std::size_t(d + 1) + std::size_t(k)) * std::size_t(d) + std::size_t(r)] * f;
    }
    for (int r = 0; r < d; ++r) ASSERT_NEAR(g[r], a[r], 1e-11);
    ASSERT_GT(cg.measure[c], 0.0);
  }
}

TEST_P(Geometry, MassSumsAreTheVolume) {
  const int d = GetParam();
  const Built b(d);
  const EdgeGraph& g = b.g;
  const CellGeometry& cg = b.cg;
  const EdgeGeometry& eg = b.eg;
  const double vol = box_volume(d);
  EXPECT_NEAR(std::accumulate(cg.measure.begin(), cg.measure.end(), 0.0), vol, 1e-12);
  EXPECT_NEAR(std::accumulate(eg.lumped.begin(), eg.lumped.end(), 0.0), vol, 1e-12);
  const double consistent = std::accumulate(eg.mass_diag.begin(), eg.mass_diag.end(), 0.0) +
                            2.0 * std::accumulate(eg.edge_mass.begin(), eg.edge_mass.end(), 0.0);
  EXPECT_NEAR(consistent, vol, 1e-12);
  // Row sums of the consistent mass are the lumped mass.
  for (int i = 0; i < g.num_dofs; ++i) {
    double row = eg.mass_diag[std::size_t(i)];
    for (int q = g.node_ptr[std::size_t(i)]; q < g.node_ptr[std::size_t(i) + 1]; ++q) row += eg.edge_mass[std::size_t(g.node_edge[std::size_t(q)])];
    ASSERT_NEAR(row, eg.lumped[std::size_t(i)], 1e-14);
  }
}

// sum_k eta_ik = (1/2) int_dOmega phi_i n: the edge form reproduces a constant flux.
TEST_P(Geometry, EdgeCoefficientsCloseWithTheBoundaryNormals) {
  const int d = GetParam();
  const Built b(d);
  const SimplexMesh& m = b.m;
  const EdgeGraph& g = b.g;
  const EdgeGeometry& eg = b.eg;
  std::vector<double> fn;
  face_normals(m, g, m.x, fn);
  std::vector<double> ni(std::size_t(g.num_dofs * d), 0.0), total(std::size_t(d), 0.0);
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    for (int a = 0; a < d; ++a)
      for (int r = 0; r < d; ++r) {
        ni[std::size_t(m.dof[std::size_t(m.face(f)[a])] * d + r)] += fn[f * std::size_t(d) + std::size_t(r)] / d;
        total[std::size_t(r)] += fn[f * std::size_t(d) + std::size_t(r)];
      }
  for (int r = 0; r < d; ++r) EXPECT_NEAR(total[std::size_t(r)], 0.0, 1e-12);
  // Outward: the x-normal on the face group xmax points to +x.
  const int gx = m.group_index("xmax");
  ASSERT_GE(gx, 0);
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    if (m.face_group[f] == gx) {
      EXPECT_GT(fn[f * std::size_t(d)], 0.0);
    }
  }
  for (int i = 0; i < g.num_dofs; ++i) {
    double s[3] = {0, 0, 0};
    for (int q = g.node_ptr[std::size_t(i)]; q < g.node_ptr[std::size_t(i) + 1]; ++q)
      for (int r = 0; r < d; ++r) s[r] += g.node_sign[std::size_t(q)] * eg.eta[std::size_t(g.node_edge[std::size_t(q)] * d + r)];
    for (int r = 0; r < d; ++r) ASSERT_NEAR(s[r], 0.5 * ni[std::size_t(i * d + r)], 1e-12) << "dof " << i;
  }
}

TEST_P(Geometry, LumpedMassRateIsTheTimeDerivativeOfTheVolumes) {
  const int d = GetParam();
  const SimplexMesh m = jittered(d);
  const EdgeGraph g = build_edge_graph(m);
  // A smooth velocity field, positions x(t) = x0 + t v(x0) (v constant in time per node).
  std::vector<double> v(m.x.size());
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    for (int r = 0; r < d; ++r)
      v[i * std::size_t(d) + std::size_t(r)] = std::sin(1.0 + r + m.x[i * std::size_t(d)]) * std::cos(0.7 * m.x[i * std::size_t(d) + 1]);
  auto lumped_at = [&](double t) {
    std::vector<double> x(m.x);
    for (std::size_t k = 0; k < x.size(); ++k) x[k] += t * v[k];
    CellGeometry cg;
    EdgeGeometry eg;
    cell_geometry(m, x, cg);
    edge_geometry(m, g, cg, eg);
    return eg.lumped;
  };
  const double t = 0.05, h = 1e-4;
  std::vector<double> x(m.x);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] += t * v[k];
  CellGeometry cg;
  cell_geometry(m, x, cg);
  std::vector<double> rate;
  lumped_mass_rate(m, g, cg, v, rate);
  const auto a = lumped_at(t + h), b = lumped_at(t - h);
  // The lumped volume is a polynomial of degree d in t: the central difference error is h^2 V'''.
  for (int i = 0; i < g.num_dofs; ++i) ASSERT_NEAR(rate[std::size_t(i)], (a[std::size_t(i)] - b[std::size_t(i)]) / (2 * h), 1e-8);
}

// The moving-mesh path (no gradients, per-slot eta) against cell_geometry + edge_geometry +
// lumped_mass_rate on a jittered, deformed mesh: the same numbers to round-off, an inverted cell
// found as the same smallest cell.
TEST_P(Geometry, MovingGeometryEqualsTheGradientPath) {
  const int d = GetParam();
  const SimplexMesh m = jittered(d);
  const EdgeGraph g = build_edge_graph(m);
  std::vector<double> x(m.x), v(m.x.size());
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    for (int r = 0; r < d; ++r) {
      const std::size_t k = i * std::size_t(d) + std::size_t(r);
      x[k] += 0.05 * std::sin(3.0 * m.x[i * std::size_t(d)] + r);
      v[k] = std::cos(1.0 + r + 2.0 * m.x[i * std::size_t(d) + 1]);
    }
  CellGeometry ca, cb;
  EdgeGeometry ea, eb;
  cell_geometry(m, x, v, ca);
  edge_geometry(m, g, ca, ea, true);
  std::vector<double> ra, rb;
  lumped_mass_rate(m, g, ca, ra);
  moving_geometry(m, g, x, v, cb, eb, true);
  lumped_mass_rate(m, g, cb, rb);
  auto same = [](const std::vector<double>& a, const std::vector<double>& b, const char* what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    double scale = 0.0;
    for (double u : a) scale = std::max(scale, std::abs(u));
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 1e-13 * scale) << what << " " << i;
  };
  same(ca.measure, cb.measure, "measure");
  same(ca.rate, cb.rate, "cell rate");
  same(ea.eta, eb.eta, "eta");
  same(ea.eta_norm, eb.eta_norm, "eta_norm");
  same(ea.edge_mass, eb.edge_mass, "edge_mass");
  same(ea.lumped, eb.lumped, "lumped");
  same(ea.mass_diag, eb.mass_diag, "mass_diag");
  same(ra, rb, "volume rate");
  EXPECT_EQ(ca.min_cell, cb.min_cell);
  // Invert one cell: swapping two nodes' positions of cell 5 makes it the smallest (negative).
  const int* n = m.cell(5);
  for (int r = 0; r < d; ++r) std::swap(x[std::size_t(n[0] * d + r)], x[std::size_t(n[1] * d + r)]);
  cell_geometry(m, x, v, ca);
  moving_geometry(m, g, x, v, cb, eb, false);
  EXPECT_LT(cb.min_measure, 0.0);
  EXPECT_EQ(ca.min_cell, cb.min_cell);
  EXPECT_NEAR(ca.min_measure, cb.min_measure, 1e-14);
}

// moving_geometry adds each slot's term straight into its edge when the edge lies in one cell
// block, else through the straddling edges' buffer (EdgeGraph::set_cell_blocks): any block size
// and thread count must give the same bits, on an odd number of cells (the last two-cell batch
// holds one cell). One interior cell is dropped from the box (no boundary face is its own).
TEST_P(Geometry, MovingGeometryDoesNotDependOnCellBlocksOrThreads) {
  const int d = GetParam(), k = d + 1;
  SimplexMesh m = jittered(d);
  auto on_boundary = [&](int node) {
    for (int r = 0; r < d; ++r) {
      const double u = m.x[std::size_t(node * d + r)];
      if (u == 0.0 || u == (std::array<double, 3>{2.0, 1.5, 1.0})[std::size_t(r)]) return true;
    }
    return false;
  };
  std::size_t drop = m.num_cells();
  for (std::size_t c = 0; c < m.num_cells() && drop == m.num_cells(); ++c) {
    bool inside = true;
    for (int a = 0; a < k; ++a) inside = inside && !on_boundary(m.cell(c)[a]);
    if (inside) drop = c;
  }
  ASSERT_LT(drop, m.num_cells()) << "no interior cell";
  m.cells.erase(m.cells.begin() + std::ptrdiff_t(drop * std::size_t(k)), m.cells.begin() + std::ptrdiff_t((drop + 1) * std::size_t(k)));
  ASSERT_EQ(m.num_cells() % 2, 1u);
  EdgeGraph g = build_edge_graph(m);
  std::vector<double> x(m.x), v(m.x.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += 0.03 * std::sin(double(i)), v[i] = std::cos(2.0 * double(i));
  CellGeometry c0;
  EdgeGeometry e0;
  moving_geometry(m, g, x, v, c0, e0, true);  // the default block: the whole mesh is one block
  ASSERT_TRUE(g.straddle_edge.empty());
#ifdef _OPENMP
  const int saved = omp_get_max_threads();
#endif
  for (int block : {2, 6, 40})
    for (int threads : {1, 2}) {
      set_cell_blocks(g, block);
      EXPECT_FALSE(g.straddle_edge.empty()) << block;
#ifdef _OPENMP
      omp_set_num_threads(threads);
#endif
      CellGeometry c1;
      EdgeGeometry e1;
      moving_geometry(m, g, x, v, c1, e1, true);
      EXPECT_EQ(c1.measure, c0.measure) << block << " " << threads;
      EXPECT_EQ(c1.rate, c0.rate) << block << " " << threads;
      EXPECT_EQ(c1.min_cell, c0.min_cell) << block << " " << threads;
      EXPECT_EQ(e1.eta, e0.eta) << block << " " << threads;
      EXPECT_EQ(e1.eta_norm, e0.eta_norm) << block << " " << threads;
      EXPECT_EQ(e1.edge_mass, e0.edge_mass) << block << " " << threads;
      EXPECT_EQ(e1.lumped, e0.lumped) << block << " " << threads;
    }
#ifdef _OPENMP
  omp_set_num_threads(saved);
#endif
  EXPECT_THROW(set_cell_blocks(g, 3), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Dim, Geometry, ::testing::Values(2, 3));

TEST(SimplexMesh, PeriodicBoxSharesDofsAndDropsFaces) {
  BoxSpec b;
  b.n = {6, 4, 1};
  b.periodic = {true, true, false};
  const SimplexMesh m = box_mesh(b);
  EXPECT_EQ(m.num_dofs, 24);
  EXPECT_EQ(m.num_faces(), 0u);
  const EdgeGraph g = build_edge_graph(m);
  // Every dof of a periodic Kuhn mesh has 6 neighbours.
  for (int i = 0; i < g.num_dofs; ++i) EXPECT_EQ(g.node_ptr[std::size_t(i) + 1] - g.node_ptr[std::size_t(i)], 6);
}

TEST(SimplexMesh, InvertedCellIsReportedWithItsNodes) {
  SimplexMesh m = jittered(2);
  std::vector<double> x = m.x;
  const int* c = m.cell(3);
  // Move node 0 of cell 3 through its opposite edge.
  const int n0 = c[0], n1 = c[1], n2 = c[2];
  for (int r = 0; r < 2; ++r)
    x[std::size_t(n0 * 2 + r)] = x[std::size_t(n1 * 2 + r)] + x[std::size_t(n2 * 2 + r)] - x[std::size_t(n0 * 2 + r)];
  const auto p = cell_problems(m, x, 20);
  ASSERT_FALSE(p.empty());
  bool found = false;
  for (const auto& s : p) found = found || s.find("triangle 3 (nodes " + std::to_string(n0)) != std::string::npos;
  EXPECT_TRUE(found) << p.front();
}

// The mean ratio on cells whose value is known in closed form: 1 for the regular simplex at any
// size, 12 (1/2)^(2/3) / 9 = 0.83995 for the right-angled corner tetrahedron (edges 1, 1, 1,
// sqrt2 x 3), 4 sqrt3 (1/2) / 4 = 0.86603 for the right isosceles triangle; a sliver (a unit
// square's corners lifted alternately by eps: V = eps / 3, edges 4 (1 + eps^2) + 2 x 2) has
// 12 eps^(2/3) / (8 + 4 eps^2), to 0 as eps^(2/3); the worst cell and the count below the
// threshold are found among them.
TEST(SimplexMesh, CellQualityIsTheMeanRatio) {
  SimplexMesh t;
  t.dim = 3;
  const double s = 2.5, eps = 1e-3;
  t.x = {s, s, s, s, -s, -s, -s, s, -s, -s, -s, s,  // regular: alternate corners of a cube
         0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1,          // right-angled corner
         0, 0, 0, 1, 0, eps, 1, 1, 0, 0, 1, eps};     // sliver
  t.cells = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  EXPECT_NEAR(cell_quality(t, t.x, 0), 1.0, 1e-14);
  EXPECT_NEAR(cell_quality(t, t.x, 1), 12.0 * std::cbrt(0.25) / 9.0, 1e-14);
  const double sliver = cell_quality(t, t.x, 2);
  EXPECT_NEAR(sliver, 12.0 * std::cbrt(eps * eps) / (8.0 + 4.0 * eps * eps), 1e-14);
  const CellQuality q = cell_quality(t, 0.5);
  EXPECT_EQ(q.worst_cell, 2u);
  EXPECT_EQ(q.worst, sliver);
  EXPECT_EQ(q.below, 1u);
  SimplexMesh tri;
  tri.dim = 2;
  tri.x = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0.5, std::sqrt(3.0) / 2};
  tri.cells = {0, 1, 2, 3, 4, 5};
  EXPECT_NEAR(cell_quality(tri, tri.x, 0), std::sqrt(3.0) / 2, 1e-14);
  EXPECT_NEAR(cell_quality(tri, tri.x, 1), 1.0, 1e-14);
}

TEST(GmshSimplex, PeriodicSquareFromGeo) {
  const auto geo = std::filesystem::path(DELA_SOURCE_DIR) / "input/periodic_square.geo";
  const auto cache = std::filesystem::path(DELA_BINARY_DIR) / "tests/mesh_cache";
  const auto msh = cached_gmsh(geo, {{"h", 2.0}}, cache);
  const MshRead r = read_simplex_msh(msh);
  ASSERT_TRUE(r.problems.empty()) << r.problems.front();
  const SimplexMesh& m = r.mesh;
  EXPECT_EQ(m.dim, 2);
  EXPECT_EQ(m.num_faces(), 0u);  // every boundary face is periodic
  // Periodic identification: boundary nodes of a 10 x 10 square merge in pairs (corners: 4 -> 1).
  int boundary = 0;
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    if (std::abs(std::abs(m.x[2 * i]) - 5) < 1e-12 || std::abs(std::abs(m.x[2 * i + 1]) - 5) < 1e-12) ++boundary;
  EXPECT_EQ(int(m.num_nodes()) - m.num_dofs, (boundary - 4) / 2 + 3);
  CellGeometry cg;
  cell_geometry(m, m.x, cg);
  EXPECT_NEAR(std::accumulate(cg.measure.begin(), cg.measure.end(), 0.0), 100.0, 1e-10);
  EXPECT_THROW(read_simplex_msh(cache / "does_not_exist.msh"), std::runtime_error);
}

}  // namespace
}  // namespace dela::fem
