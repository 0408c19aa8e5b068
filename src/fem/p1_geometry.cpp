#include "fem/p1_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fem/lanes2.hpp"

namespace dela::fem {

namespace {

// The smallest cell measure and its cell, NaN counting as smallest and ties going to the lower
// index: a total order, so that the answer does not depend on how the cells were split among
// the threads (each thread offers its cells, the threads' results are merged).
struct MinMeasure {
  double value = std::numeric_limits<double>::infinity();
  long cell = -1;
  void offer(double a, long ia) {
    const bool first = std::isnan(a) != std::isnan(value) ? std::isnan(a) : a < value || (!(a > value) && ia < cell);
    if (cell < 0 || first) value = a, cell = ia;
  }
  void merge(const MinMeasure& o) {
    if (o.cell >= 0) offer(o.value, o.cell);
  }
};

void find_min_measure(CellGeometry& g) {
  const long nc = long(g.measure.size());
  MinMeasure best;
#pragma omp parallel
  {
    MinMeasure mine;
#pragma omp for schedule(static) nowait
    for (long c = 0; c < nc; ++c) mine.offer(g.measure[std::size_t(c)], c);
#pragma omp critical
    best.merge(mine);
  }
  g.min_measure = best.value;
  g.min_cell = best.cell;
}

// |c| grad(phi_a), a = 0..D, of one cell from its node positions P[a]: the cofactors of the
// Jacobian J = [p_1 - p_0, ..., p_D - p_0] divided by D! (grad(phi_a) = row a-1 of J^-1 =
// cof^T / det); returns |c| (signed). T = double (one cell) or Lanes2 (two cells).
template <int D, class T>
[[gnu::always_inline]] inline T scaled_gradients(const T (&P)[D + 1][D], T (&S)[D + 1][D]) {
  if constexpr (D == 2) {
    const T j00 = P[1][0] - P[0][0], j01 = P[2][0] - P[0][0];
    const T j10 = P[1][1] - P[0][1], j11 = P[2][1] - P[0][1];
    S[1][0] = 0.5 * j11, S[1][1] = -0.5 * j01;
    S[2][0] = -0.5 * j10, S[2][1] = 0.5 * j00;
    for (int r = 0; r < 2; ++r) S[0][r] = -S[1][r] - S[2][r];
    return 0.5 * (j00 * j11 - j01 * j10);
  } else {
    T J[3][3];
    for (int a = 0; a < 3; ++a)
      for (int r = 0; r < 3; ++r) J[r][a] = P[a + 1][r] - P[0][r];
    constexpr double s6 = 1.0 / 6.0;
    const T c00 = J[1][1] * J[2][2] - J[1][2] * J[2][1];
    const T c01 = J[1][2] * J[2][0] - J[1][0] * J[2][2];
    const T c02 = J[1][0] * J[2][1] - J[1][1] * J[2][0];
    S[1][0] = c00 * s6, S[2][0] = c01 * s6, S[3][0] = c02 * s6;
    S[1][1] = (J[0][2] * J[2][1] - J[0][1] * J[2][2]) * s6;
    S[2][1] = (J[0][0] * J[2][2] - J[0][2] * J[2][0]) * s6;
    S[3][1] = (J[0][1] * J[2][0] - J[0][0] * J[2][1]) * s6;
    S[1][2] = (J[0][1] * J[1][2] - J[0][2] * J[1][1]) * s6;
    S[2][2] = (J[0][2] * J[1][0] - J[0][0] * J[1][2]) * s6;
    S[3][2] = (J[0][0] * J[1][1] - J[0][1] * J[1][0]) * s6;
    for (int r = 0; r < 3; ++r) S[0][r] = -(S[1][r] + S[2][r] + S[3][r]);
    return (J[0][0] * c00 + J[0][1] * c01 + J[0][2] * c02) * s6;
  }
}

// The scalar form for cell_geometry: |c| and |c| grad(phi_a) into Sf ((D + 1) * D values).
template <int D>
double scaled_gradients_of(const double* x, const int* n, double* Sf) {
  double P[D + 1][D], S[D + 1][D];
  for (int a = 0; a <= D; ++a)
    for (int r = 0; r < D; ++r) P[a][r] = x[std::size_t(n[a]) * D + std::size_t(r)];
  const double meas = scaled_gradients<D>(P, S);
  for (int a = 0; a <= D; ++a)
    for (int r = 0; r < D; ++r) Sf[a * D + r] = S[a][r];
  return meas;
}

void cell_geometry_impl(const SimplexMesh& m, const std::vector<double>& x, const std::vector<double>* v,
                        CellGeometry& g) {
  const int d = m.dim, k = d + 1;
  const long nc = long(m.num_cells());
  g.measure.resize(std::size_t(nc));
  g.grad.resize(std::size_t(nc * k * d));
  if (v) g.rate.resize(std::size_t(nc));
#pragma omp parallel for schedule(static)
  for (long c = 0; c < nc; ++c) {
    const int* n = m.cell(std::size_t(c));
    double* gr = &g.grad[std::size_t(c * k * d)];
    // grad(phi_a) = (|c| grad(phi_a)) / |c|: the cofactor form shared with moving_geometry
    double Sf[12];
    const double meas = d == 2 ? scaled_gradients_of<2>(x.data(), n, Sf) : scaled_gradients_of<3>(x.data(), n, Sf);
    g.measure[std::size_t(c)] = meas;
    const double inv = 1.0 / meas;
    for (int q = 0; q < k * d; ++q) gr[q] = Sf[q] * inv;
    if (v) {
      double div = 0.0;
      for (int a = 0; a < k; ++a)
        for (int r = 0; r < d; ++r) div += gr[a * d + r] * (*v)[std::size_t(n[a] * d + r)];
      g.rate[std::size_t(c)] = g.measure[std::size_t(c)] * div / k;
    }
  }
  find_min_measure(g);
}

}  // namespace

void cell_geometry(const SimplexMesh& m, const std::vector<double>& x, CellGeometry& g) {
  cell_geometry_impl(m, x, nullptr, g);
}

void cell_geometry(const SimplexMesh& m, const std::vector<double>& x, const std::vector<double>& v,
                   CellGeometry& g) {
  cell_geometry_impl(m, x, &v, g);
}

namespace {

// Lumped mass and consistent diagonal per dof: sums of the measures of its cells, gathered in
// the dof's corner order.
template <int D>
void dof_masses(const EdgeGraph& graph, const std::vector<double>& measure, EdgeGeometry& eg) {
  constexpr int k = D + 1;
  const double cm = 1.0 / (k * (k + 1.0));
  const long nd = graph.num_dofs;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nd; ++i) {
    double v = 0.0;
    for (int q = graph.dof_ptr[std::size_t(i)]; q < graph.dof_ptr[std::size_t(i) + 1]; ++q)
      v += measure[unsigned(graph.dof_corner[std::size_t(q)]) / k];
    eg.lumped[std::size_t(i)] = v / k;
    eg.mass_diag[std::size_t(i)] = 2.0 * v * cm;
  }
}

// The dimension as a template parameter: the slot and corner arithmetic (s / pairs, s % pairs,
// corner / (d + 1)) then divides by constants instead of issuing integer divisions.
template <int D>
void edge_geometry_impl(const EdgeGraph& graph, const CellGeometry& cg, EdgeGeometry& eg, bool with_mass) {
  constexpr int k = D + 1, np = D * (D + 1) / 2;
  const long ne = long(graph.num_edges()), nd = graph.num_dofs;
  eg.eta.resize(std::size_t(ne * D));
  eg.eta_norm.resize(std::size_t(ne));
  if (with_mass) {
    eg.edge_mass.resize(std::size_t(ne));
    eg.mass_diag.resize(std::size_t(nd));
    eg.lumped.resize(std::size_t(nd));
  }
  const double ce = 1.0 / (2.0 * k), cm = 1.0 / (k * (k + 1.0));
#pragma omp parallel for schedule(static)
  for (long e = 0; e < ne; ++e) {
    double eta[D] = {}, mass = 0.0;
    for (int q = graph.edge_ptr[std::size_t(e)]; q < graph.edge_ptr[std::size_t(e) + 1]; ++q) {
      const unsigned s = unsigned(graph.edge_slot[std::size_t(q)]);
      const std::size_t c = s / np;
      const auto [a, b] = graph.local_pairs[s % np];
      const double w = cg.measure[c] * ce * graph.slot_sign[s];
      const double* gr = &cg.grad[c * k * D];
      for (int r = 0; r < D; ++r) eta[r] += w * (gr[a * D + r] - gr[b * D + r]);
      mass += cg.measure[c] * cm;
    }
    double n2 = 0.0;
    for (int r = 0; r < D; ++r) eg.eta[std::size_t(e * D + r)] = eta[r], n2 += eta[r] * eta[r];
    eg.eta_norm[std::size_t(e)] = std::sqrt(n2);
    if (with_mass) eg.edge_mass[std::size_t(e)] = mass;
  }
  if (with_mass) dof_masses<D>(graph, cg.measure, eg);
}

}  // namespace

void edge_geometry(const SimplexMesh& m, const EdgeGraph& graph, const CellGeometry& cg,
                   EdgeGeometry& eg, bool with_mass) {
  if (m.dim == 2)
    edge_geometry_impl<2>(graph, cg, eg, with_mass);
  else
    edge_geometry_impl<3>(graph, cg, eg, with_mass);
}

namespace {

template <int D>
void moving_geometry_impl(const SimplexMesh& m, const EdgeGraph& graph, const std::vector<double>& x,
                          const std::vector<double>& v, CellGeometry& g, EdgeGeometry& eg, bool with_mass) {
  constexpr int k = D + 1, np = D * (D + 1) / 2;
  const long nc = long(m.num_cells()), ne = long(graph.num_edges()), nd = graph.num_dofs;
  g.measure.resize(std::size_t(nc));
  g.rate.resize(std::size_t(nc));
  g.grad.clear();
  const double ce = 1.0 / (2.0 * k), cm = 1.0 / (k * (k + 1.0));
  // The local pairs (a, b) of a cell's slots as build_edge_graph numbers them, as constants so
  // that S stays in registers.
  constexpr std::array<int, 6> pa = D == 2 ? std::array<int, 6>{0, 0, 1} : std::array<int, 6>{0, 0, 0, 1, 1, 2};
  constexpr std::array<int, 6> pb = D == 2 ? std::array<int, 6>{1, 2, 2} : std::array<int, 6>{1, 2, 3, 2, 3, 3};
  for (int q = 0; q < np; ++q)
    if (graph.local_pairs[std::size_t(q)] != std::array<int, 2>{pa[std::size_t(q)], pb[std::size_t(q)]})
      throw std::logic_error("moving_geometry: unexpected local pair order of the edge graph");
  const int* cells = m.cells.data();
  const double* xp = x.data();
  const double* vp = v.data();
  const signed char* sign = graph.slot_sign.data();
  const int* code = graph.slot_code.data();
  const std::size_t nst = std::size_t(graph.straddle_ptr.back());
  g.slot_eta.resize(nst * D);
  eg.eta.assign(std::size_t(ne * D), 0.0);
  eg.eta_norm.resize(std::size_t(ne));
  if (with_mass) eg.edge_mass.assign(std::size_t(ne), 0.0), g.slot_mass.resize(nst);
  double* buf = g.slot_eta.data();
  double* buf_mass = g.slot_mass.data();
  double* eta = eg.eta.data();
  double* edge_mass = eg.edge_mass.data();
  double* measure = g.measure.data();
  double* rate_out = g.rate.data();
  // One pass over the cells, block by block (graph.cell_block, one thread per block, cells
  // in increasing order) and two cells at a time in the lanes (an odd last cell fills both lanes
  // and writes once): measure (with the smallest one), volume rate, and each pair slot's part of
  // eta (and of the edge mass), added straight into its edge if the edge lies in the block, else
  // kept in the straddling edges' buffer. Each edge's terms are thus summed from 0 in edge_slot
  // order, as an edge loop over edge_slot would: the same numbers, whatever the thread count.
  const long nblocks = (nc + graph.cell_block - 1) / graph.cell_block;
  MinMeasure best;
#pragma omp parallel
  {
    MinMeasure mine;
#pragma omp for schedule(static) nowait
    for (long blk = 0; blk < nblocks; ++blk) {
      const long cend = std::min(nc, (blk + 1) * long(graph.cell_block));
      for (long c0 = blk * long(graph.cell_block); c0 < cend; c0 += 2) {
        const long c1 = std::min(c0 + 1, nc - 1);
        const int* n0 = cells + c0 * k;
        const int* n1 = cells + c1 * k;
        Lanes2 P[k][D], U[k][D], S[k][D];
        for (int a = 0; a < k; ++a)
          for (int r = 0; r < D; ++r) {
            const std::size_t i0 = std::size_t(n0[a]) * D + std::size_t(r), i1 = std::size_t(n1[a]) * D + std::size_t(r);
            P[a][r] = Lanes2{xp[i0], xp[i1]};
            U[a][r] = Lanes2{vp[i0], vp[i1]};
          }
        const Lanes2 meas = scaled_gradients<D>(P, S);
        Lanes2 rate = {0.0, 0.0};
        for (int a = 0; a < k; ++a)
          for (int r = 0; r < D; ++r) rate += S[a][r] * U[a][r];
        rate = rate / double(k);
        const Lanes2 mc = meas * cm;
        Lanes2 e[np][D];
#pragma GCC unroll 6
        for (int q = 0; q < np; ++q) {
          const Lanes2 w = {ce * sign[c0 * np + q], ce * sign[c1 * np + q]};
          for (int r = 0; r < D; ++r) e[q][r] = w * (S[pa[std::size_t(q)]][r] - S[pb[std::size_t(q)]][r]);
        }
        for (int l = 0; l < (c1 > c0 ? 2 : 1); ++l) {
          const long c = l ? c1 : c0;
          measure[c] = meas[l];
          rate_out[c] = rate[l];
          mine.offer(meas[l], c);
#pragma GCC unroll 6
          for (int q = 0; q < np; ++q) {
            const int to = code[c * np + q];
            if (to >= 0) {
              double* o = eta + std::size_t(to) * D;
              for (int r = 0; r < D; ++r) o[r] += e[q][r][l];
              if (with_mass) edge_mass[to] += mc[l];
            } else {
              double* o = buf + std::size_t(-1 - to) * D;
              for (int r = 0; r < D; ++r) o[r] = e[q][r][l];
              if (with_mass) buf_mass[-1 - to] = mc[l];
            }
          }
        }
      }
    }
#pragma omp critical
    best.merge(mine);
  }
  g.min_measure = best.value;
  g.min_cell = best.cell;
  // The straddling edges: their terms from the buffer, in edge_slot order.
  const long ns = long(graph.straddle_edge.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < ns; ++i) {
    const std::size_t e = std::size_t(graph.straddle_edge[std::size_t(i)]);
    double se[D] = {}, mass = 0.0;
    for (int q = graph.straddle_ptr[std::size_t(i)]; q < graph.straddle_ptr[std::size_t(i) + 1]; ++q) {
      for (int r = 0; r < D; ++r) se[r] += buf[std::size_t(q) * D + std::size_t(r)];
      if (with_mass) mass += buf_mass[q];
    }
    for (int r = 0; r < D; ++r) eta[e * D + std::size_t(r)] = se[r];
    if (with_mass) edge_mass[e] = mass;
  }
  double* norm_out = eg.eta_norm.data();
#pragma omp parallel for schedule(static)
  for (long e = 0; e < ne; ++e) {
    double n2 = 0.0;
    for (int r = 0; r < D; ++r) n2 += eta[e * D + r] * eta[e * D + r];
    norm_out[e] = std::sqrt(n2);
  }
  if (with_mass) {
    eg.mass_diag.resize(std::size_t(nd));
    eg.lumped.resize(std::size_t(nd));
    dof_masses<D>(graph, g.measure, eg);
  }
}

}  // namespace

void moving_geometry(const SimplexMesh& m, const EdgeGraph& graph, const std::vector<double>& x,
                     const std::vector<double>& v, CellGeometry& g, EdgeGeometry& eg, bool mass) {
  if (m.dim == 2)
    moving_geometry_impl<2>(m, graph, x, v, g, eg, mass);
  else
    moving_geometry_impl<3>(m, graph, x, v, g, eg, mass);
}

void face_normals(const SimplexMesh& m, const EdgeGraph& graph, const std::vector<double>& x,
                  std::vector<double>& n) {
  const int d = m.dim;
  const long nf = long(m.num_faces());
  n.resize(std::size_t(nf * d));
#pragma omp parallel for schedule(static)
  for (long f = 0; f < nf; ++f) {
    const int* v = m.face(std::size_t(f));
    const double* a = &x[std::size_t(v[0] * d)];
    const double* o = &x[std::size_t(graph.face_opposite[std::size_t(f)] * d)];
    double nn[3] = {0, 0, 0};
    if (d == 2) {
      const double* b = &x[std::size_t(v[1] * d)];
      nn[0] = b[1] - a[1], nn[1] = -(b[0] - a[0]);
    } else {
      const double* b = &x[std::size_t(v[1] * d)];
      const double* c = &x[std::size_t(v[2] * d)];
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      nn[0] = 0.5 * (u[1] * w[2] - u[2] * w[1]);
      nn[1] = 0.5 * (u[2] * w[0] - u[0] * w[2]);
      nn[2] = 0.5 * (u[0] * w[1] - u[1] * w[0]);
    }
    double dot = 0.0;
    for (int r = 0; r < d; ++r) dot += (o[r] - a[r]) * nn[r];
    const double s = dot > 0 ? -1.0 : 1.0;
    for (int r = 0; r < d; ++r) n[std::size_t(f * d + r)] = s * nn[r];
  }
}

namespace {

template <unsigned K>
void gather_cell_rate_k(const EdgeGraph& graph, const std::vector<double>& cell_rate, std::vector<double>& rate) {
  const long nd = graph.num_dofs;
  rate.resize(std::size_t(nd));
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nd; ++i) {
    double s = 0.0;
    for (int q = graph.dof_ptr[std::size_t(i)]; q < graph.dof_ptr[std::size_t(i) + 1]; ++q)
      s += cell_rate[unsigned(graph.dof_corner[std::size_t(q)]) / K];
    rate[std::size_t(i)] = s;
  }
}

void gather_cell_rate(const EdgeGraph& graph, int k, const std::vector<double>& cell_rate, std::vector<double>& rate) {
  if (k == 3)
    gather_cell_rate_k<3>(graph, cell_rate, rate);
  else
    gather_cell_rate_k<4>(graph, cell_rate, rate);
}

}  // namespace

void lumped_mass_rate(const SimplexMesh& m, const EdgeGraph& graph, const CellGeometry& cg,
                      std::vector<double>& rate) {
  gather_cell_rate(graph, m.dim + 1, cg.rate, rate);
}

void lumped_mass_rate(const SimplexMesh& m, const EdgeGraph& graph, const CellGeometry& cg,
                      const std::vector<double>& v, std::vector<double>& rate) {
  const int d = m.dim, k = d + 1;
  const long nc = long(m.num_cells());
  std::vector<double> cell_rate(static_cast<std::size_t>(nc));
#pragma omp parallel for schedule(static)
  for (long c = 0; c < nc; ++c) {
    const int* n = m.cell(std::size_t(c));
    const double* gr = &cg.grad[std::size_t(c * k * d)];
    double div = 0.0;
    for (int a = 0; a < k; ++a)
      for (int r = 0; r < d; ++r) div += gr[a * d + r] * v[std::size_t(n[a] * d + r)];
    cell_rate[std::size_t(c)] = cg.measure[std::size_t(c)] * div / k;
  }
  gather_cell_rate(graph, k, cell_rate, rate);
}

}  // namespace dela::fem
