// SpringMesh: the Shepard guess and the Jacobi sweeps of the edge springs (spring_mesh.hpp).
#include "fem/spring_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/errors.hpp"
#include "fem/lanes2.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dela::fem {

namespace {

// Solves the symmetric d x d system M l = r (d = 2, 3) by Cramer's rule; false if singular.
bool solve_small(int d, const double* M, const double* r, double* l) {
  if (d == 2) {
    const double det = M[0] * M[3] - M[1] * M[2];
    if (!(std::abs(det) > 0)) return false;
    l[0] = (r[0] * M[3] - M[1] * r[1]) / det;
    l[1] = (M[0] * r[1] - r[0] * M[2]) / det;
    return true;
  }
  auto det3 = [](const double* a, const double* b, const double* c) {  // columns a, b, c
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1]) +
           c[0] * (a[1] * b[2] - a[2] * b[1]);
  };
  const double c0[3] = {M[0], M[3], M[6]}, c1[3] = {M[1], M[4], M[7]}, c2[3] = {M[2], M[5], M[8]};
  const double det = det3(c0, c1, c2);
  if (!(std::abs(det) > 0)) return false;
  l[0] = det3(r, c1, c2) / det;
  l[1] = det3(c0, r, c2) / det;
  l[2] = det3(c0, c1, r) / det;
  return true;
}

// Exact K-nearest search among a set of points (a k-d tree with bounding boxes). "Nearest" is
// the order of (squared distance, id), so ties go to the lower id and the answer is the one a
// brute-force scan in id order gives. The squared distance is summed over the coordinates in
// order, as the scan does, and a box is skipped only if its distance is strictly larger than
// the K-th best: a point on a box face has a distance >= the box's (rounding is monotone).
class NearestPoints {
 public:
  using Hit = std::pair<double, int>;  // (squared distance, id)

  // Points id = 0..n-1 at x[d * pos[id]]: `pos` maps ids to node numbers.
  NearestPoints(const double* x, int d, std::vector<int> pos) : x_(x), d_(d), pos_(std::move(pos)) {
    ids_.resize(pos_.size());
    for (std::size_t i = 0; i < ids_.size(); ++i) ids_[i] = int(i);
    if (!ids_.empty()) build(0, int(ids_.size()));
  }

  // The min(K, n) nearest points to q, nearest first, in `best`.
  void query(const double* q, std::size_t K, std::vector<Hit>& best) const {
    best.clear();
    if (!boxes_.empty()) search(0, q, K, best);
  }

 private:
  struct Box {
    int lo, hi, left = -1, right = -1;  // ids_[lo, hi); children (leaves: -1)
    double min[3], max[3];
  };
  static constexpr int kLeaf = 8;

  const double* at(int id) const { return x_ + std::size_t(d_) * std::size_t(pos_[std::size_t(id)]); }

  int build(int lo, int hi) {
    Box b;
    b.lo = lo, b.hi = hi;
    for (int k = 0; k < d_; ++k) b.min[k] = INFINITY, b.max[k] = -INFINITY;
    for (int i = lo; i < hi; ++i)
      for (int k = 0; k < d_; ++k) {
        const double c = at(ids_[std::size_t(i)])[k];
        b.min[k] = std::min(b.min[k], c), b.max[k] = std::max(b.max[k], c);
      }
    const int me = int(boxes_.size());
    boxes_.push_back(b);
    if (hi - lo <= kLeaf) return me;
    int axis = 0;
    for (int k = 1; k < d_; ++k)
      if (b.max[k] - b.min[k] > b.max[axis] - b.min[axis]) axis = k;
    const int mid = lo + (hi - lo) / 2;
    std::nth_element(ids_.begin() + lo, ids_.begin() + mid, ids_.begin() + hi,
                     [&](int a, int c) { return at(a)[axis] < at(c)[axis]; });
    const int l = build(lo, mid), r = build(mid, hi);
    boxes_[std::size_t(me)].left = l, boxes_[std::size_t(me)].right = r;
    return me;
  }

  double box_distance(const Box& b, const double* q) const {
    double r2 = 0;
    for (int k = 0; k < d_; ++k) {
      const double g = q[k] < b.min[k] ? b.min[k] - q[k] : (q[k] > b.max[k] ? q[k] - b.max[k] : 0.0);
      r2 += g * g;
    }
    return r2;
  }

  void search(int node, const double* q, std::size_t K, std::vector<Hit>& best) const {
    const Box& b = boxes_[std::size_t(node)];
    if (b.left < 0) {
      for (int i = b.lo; i < b.hi; ++i) {
        const int id = ids_[std::size_t(i)];
        const double* p = at(id);
        double r2 = 0;
        for (int k = 0; k < d_; ++k) r2 += (p[k] - q[k]) * (p[k] - q[k]);
        const Hit h{r2, id};
        if (best.size() < K || h < best.back()) {
          if (best.size() == K) best.pop_back();
          best.insert(std::upper_bound(best.begin(), best.end(), h), h);
        }
      }
      return;
    }
    const int c[2] = {b.left, b.right};
    const double dc[2] = {box_distance(boxes_[std::size_t(c[0])], q), box_distance(boxes_[std::size_t(c[1])], q)};
    const int first = dc[1] < dc[0] ? 1 : 0;
    for (int s : {first, 1 - first})
      if (best.size() < K || !(dc[s] > best.back().first)) search(c[s], q, K, best);
  }

  const double* x_;
  int d_;
  std::vector<int> pos_, ids_;
  std::vector<Box> boxes_;
};

}  // namespace

SpringMesh::SpringMesh(const SimplexMesh& m, std::vector<int> node_class, SpringMeshOptions o)
    : m_(&m), dim_(m.dim), o_(o), cls_(std::move(node_class)) {
  const std::size_t nn = m.num_nodes();
  const std::size_t d = std::size_t(dim_);
  if (cls_.size() != nn)
    throw std::invalid_argument("spring mesh: " + std::to_string(cls_.size()) + " node classes for " +
                                std::to_string(nn) + " nodes");
  free_index_.assign(nn, -1);
  pres_index_.assign(nn, -1);
  int num_classes = 0;
  for (std::size_t n = 0; n < nn; ++n) {
    if (cls_[n] < 0) {
      free_index_[n] = int(free_.size()), free_.push_back(int(n));
    } else {
      pres_index_[n] = int(pres_.size()), pres_.push_back(int(n));
      num_classes = std::max(num_classes, cls_[n] + 1);
    }
  }
  if (pres_.empty()) throw std::invalid_argument("spring mesh: no prescribed node");
  if (o_.sweeps < 0 || o_.guess_neighbours < 1 || o_.threads < 0)
    throw std::invalid_argument("spring mesh: sweeps >= 0, guess_neighbours >= 1 and threads >= 0 required");

  // Node adjacency from the cells (each pair once per node, sorted).
  std::vector<std::vector<int>> adj(nn);
  const int nc = m.nodes_per_cell();
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const int* cn = m.cell(c);
    for (int a = 0; a < nc; ++a)
      for (int b = 0; b < nc; ++b)
        if (a != b) adj[std::size_t(cn[a])].push_back(cn[b]);
  }
  nbr_ptr_.assign(1, 0);
  for (auto& l : adj) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    nbr_.insert(nbr_.end(), l.begin(), l.end());
    nbr_ptr_.push_back(int(nbr_.size()));
  }
  w_.assign(nbr_.size(), 0.0);
  // The edges with a free end, once each (a < b), and the edge of every adjacency entry of a
  // free node: 1/|x_a - x_b| is computed once per edge and evaluation, and it is the same
  // number from either end ((x_a - x_b)^2 = (x_b - x_a)^2 exactly).
  edge_of_.assign(nbr_.size(), -1);
  for (std::size_t a = 0; a < nn; ++a)
    for (int q = nbr_ptr_[a]; q < nbr_ptr_[a + 1]; ++q) {
      const int b = nbr_[std::size_t(q)];
      if (std::size_t(b) < a || (cls_[a] >= 0 && cls_[std::size_t(b)] >= 0)) continue;
      const int e = int(edge_a_.size());
      edge_a_.push_back(int(a)), edge_b_.push_back(b);
      edge_of_[std::size_t(q)] = e;
      const auto first = nbr_.begin() + nbr_ptr_[std::size_t(b)], last = nbr_.begin() + nbr_ptr_[std::size_t(b) + 1];
      edge_of_[std::size_t(std::lower_bound(first, last, int(a)) - nbr_.begin())] = e;
    }
  k_.assign(edge_a_.size(), 0.0);
  sw_.assign(free_.size(), 0.0);
  for (int f : free_) max_degree_ = std::max(max_degree_, nbr_ptr_[std::size_t(f) + 1] - nbr_ptr_[std::size_t(f)]);

  // Shepard stencils from the reference positions: the K nearest prescribed nodes of each
  // class, one k-d tree per class (ids: the class's prescribed indices in increasing order).
  const std::size_t K = std::size_t(o_.guess_neighbours);
  std::vector<std::vector<int>> members(static_cast<std::size_t>(num_classes));  // prescribed indices per class
  for (std::size_t p = 0; p < pres_.size(); ++p) members[std::size_t(cls_[std::size_t(pres_[p])])].push_back(int(p));
  std::vector<NearestPoints> trees;
  for (const auto& mem : members) {
    std::vector<int> pos(mem.size());
    for (std::size_t i = 0; i < mem.size(); ++i) pos[i] = pres_[std::size_t(mem[i])];
    trees.emplace_back(m.x.data(), dim_, std::move(pos));
    stencil_ += std::min(K, mem.size());
  }
  guess_node_.assign(free_.size() * stencil_, 0);
  guess_w_.assign(free_.size() * stencil_, 0.0);
  const long nf = long(free_.size());
#pragma omp parallel num_threads(threads())
  {
    std::vector<NearestPoints::Hit> best;
#pragma omp for schedule(static)
    for (long f = 0; f < nf; ++f) {
      const double* xi = &m.x[std::size_t(free_[std::size_t(f)]) * d];
      int* node = &guess_node_[std::size_t(f) * stencil_];
      double* w = &guess_w_[std::size_t(f) * stencil_];
      std::size_t q = 0;
      double sum = 0;
      for (std::size_t c = 0; c < trees.size(); ++c) {
        trees[c].query(xi, K, best);
        for (const auto& [r2, id] : best) {
          node[q] = members[c][std::size_t(id)];
          w[q] = std::pow(std::sqrt(r2), -o_.guess_power);
          sum += w[q++];
        }
      }
      for (std::size_t k = 0; k < stencil_; ++k) w[k] /= sum;
    }
  }

  double mean = 0;
  for (std::size_t c = 0; c < m.num_cells(); ++c) mean += std::abs(cell_measure(m, m.x, c));
  degenerate_measure_ = 1e-12 * mean / double(std::max<std::size_t>(1, m.num_cells()));
}

int SpringMesh::threads() const {
#ifdef _OPENMP
  return o_.threads > 0 ? o_.threads : omp_get_max_threads();
#else
  return 1;
#endif
}

std::span<const int> SpringMesh::stencil_nodes(std::size_t f) const {
  return {guess_node_.data() + f * stencil_, stencil_};
}

std::span<const double> SpringMesh::stencil_weights(std::size_t f) const {
  return {guess_w_.data() + f * stencil_, stencil_};
}

void SpringMesh::guess(std::span<const double> v_pres, std::vector<double>& v) const {
  const std::size_t d = std::size_t(dim_);
  if (v_pres.size() != pres_.size() * d)
    throw std::invalid_argument("spring mesh: prescribed velocities of the wrong size");
  v.resize(m_->num_nodes() * d);
  for (std::size_t p = 0; p < pres_.size(); ++p)
    for (std::size_t k = 0; k < d; ++k) v[std::size_t(pres_[p]) * d + k] = v_pres[p * d + k];
  const long nf = long(free_.size());
#pragma omp parallel for schedule(static) num_threads(threads())
  for (long f = 0; f < nf; ++f) {
    double* vi = &v[std::size_t(free_[std::size_t(f)]) * d];
    const int* node = &guess_node_[std::size_t(f) * stencil_];
    const double* w = &guess_w_[std::size_t(f) * stencil_];
    double acc[3] = {0, 0, 0};
    for (std::size_t q = 0; q < stencil_; ++q)
      for (std::size_t k = 0; k < d; ++k) acc[k] += w[q] * v_pres[std::size_t(node[q]) * d + k];
    for (std::size_t k = 0; k < d; ++k) vi[k] = acc[k];
  }
}

namespace {

// The two per-evaluation loops, for a compile-time dimension D (the coordinate loops unrolled).
// Each free node f (node free[f]) reads its CSR neighbours and writes only its own entries.
struct Adjacency {
  const int* free;
  long nf;
  const int* ptr;
  const int* nbr;
  const int* edge;  // edge of each adjacency entry
};

// k_e = 1 / |x_b - x_a| per edge (Batina's stiffness at the current positions), two edges at a
// time in the lanes (fem/lanes2.hpp: the same numbers as one at a time); an odd last edge fills
// both lanes.
template <int D>
void edge_stiffness_d(long ne, const int* ea, const int* eb, const double* x, double* k, int threads) {
  const long pairs = (ne + 1) / 2;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long p = 0; p < pairs; ++p) {
    const long e0 = 2 * p, e1 = std::min(e0 + 1, ne - 1);
    const double* xa0 = x + std::size_t(ea[e0]) * D;
    const double* xb0 = x + std::size_t(eb[e0]) * D;
    const double* xa1 = x + std::size_t(ea[e1]) * D;
    const double* xb1 = x + std::size_t(eb[e1]) * D;
    Lanes2 len2 = {0, 0};
    for (int c = 0; c < D; ++c) {
      const Lanes2 d = Lanes2{xb0[c], xb1[c]} - Lanes2{xa0[c], xa1[c]};
      len2 += d * d;
    }
    const Lanes2 ke = Lanes2{1.0, 1.0} / sqrt2(len2);
    k[e0] = ke[0], k[e1] = ke[1];
  }
}

// w_ij = k_ij (1 + lambda_i . d_ij) for every free i and neighbour j, and their sums; with v,
// also the first sweep (vn_i = sum_j w_ij v_j / sum_j w_ij, as sweep_d) while w_i is at hand.
// One gather of the neighbours' positions per node: d_ij and k_ij are kept in a per-thread
// buffer (max_degree entries) for the correction, which is fused with the sum and the sweep;
// every sum runs over the neighbours in CSR order. M is summed as its upper triangle (in 3-D in
// SSE2 pairs) and mirrored: the matrix is symmetric, and a thread count cannot change it.
template <int D>
void spring_weights_d(const Adjacency& a, int max_degree, const double* x, const double* ke, bool linear_precision,
                      double* w, double* sw, const double* v, double* vn, int threads) {
  constexpr int S = D + 1;  // d_ij (D numbers), then k_ij
#pragma omp parallel num_threads(threads)
  {
    std::vector<double> buf(std::size_t(max_degree) * S);
#pragma omp for schedule(static)
    for (long f = 0; f < a.nf; ++f) {
      const std::size_t i = std::size_t(a.free[f]);
      const double* xi = x + i * D;
      const int b0 = a.ptr[i], b1 = a.ptr[i + 1];
      double M[D * D] = {}, b[3] = {}, lam[3] = {};
      [[maybe_unused]] Lanes2 m0 = {0, 0}, m1 = {0, 0}, m2 = {0, 0}, b01 = {0, 0};
      [[maybe_unused]] double b2 = 0;
      for (int q = b0; q < b1; ++q) {
        const double* xj = x + std::size_t(a.nbr[q]) * D;
        double* e = &buf[std::size_t(q - b0) * S];
        for (int k = 0; k < D; ++k) e[k] = xj[k] - xi[k];
        const double kij = ke[a.edge[q]];
        e[D] = kij;
        if constexpr (D == 3) {
          // The upper triangle and b in SSE2 pairs, each lane the scalar sum's own operations:
          // (M00, M01) += kd0 (e0, e1), (M02, M12) += (kd0, kd1) e2, (M11, M22) += (kd1, kd2) (e1, e2)
          const Lanes2 e01 = {e[0], e[1]}, e12 = {e[1], e[2]};
          const Lanes2 kd01 = kij * e01, kd12 = kij * e12;
          m0 += kd01[0] * e01;
          m1 += kd01 * e[2];
          m2 += kd12 * e12;
          b01 += kd01;
          b2 += kd12[1];
        } else {
          for (int r = 0; r < D; ++r) {
            const double kd = kij * e[r];
            b[r] += kd;
            for (int s = 0; s < D; ++s) M[r * D + s] += kd * e[s];
          }
        }
      }
      if constexpr (D == 3) {
        // M is symmetric: the lower triangle is the upper one
        M[0] = m0[0], M[1] = M[3] = m0[1], M[2] = M[6] = m1[0], M[5] = M[7] = m1[1], M[4] = m2[0], M[8] = m2[1];
        b[0] = b01[0], b[1] = b01[1], b[2] = b2;
      }
      const double mb[3] = {-b[0], -b[1], -b[2]};
      // else (collinear neighbours) plain springs
      const bool corrected = linear_precision && solve_small(D, M, mb, lam);
      double sum = 0, acc[D] = {};
      for (int q = b0; q < b1; ++q) {
        const double* e = &buf[std::size_t(q - b0) * S];
        double wq = e[D];
        if (corrected) {
          double c = 1.0;
          for (int k = 0; k < D; ++k) c += lam[k] * e[k];
          wq *= c;
        }
        w[q] = wq;
        sum += wq;
        if (!v) continue;
        const double* vj = v + std::size_t(a.nbr[q]) * D;
        for (int k = 0; k < D; ++k) acc[k] += wq * vj[k];
      }
      sw[f] = sum;
      if (v)
        for (int k = 0; k < D; ++k) vn[i * D + k] = acc[k] / sum;
    }
  }
}

// vn_i = sum_j w_ij v_j / sum_j w_ij for every free i.
template <int D>
void sweep_d(const Adjacency& a, const double* w, const double* sw, const double* v, double* vn, int threads) {
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long f = 0; f < a.nf; ++f) {
    const std::size_t i = std::size_t(a.free[f]);
    double acc[D] = {};
    for (int q = a.ptr[i]; q < a.ptr[i + 1]; ++q) {
      const double* vj = v + std::size_t(a.nbr[q]) * D;
      for (int k = 0; k < D; ++k) acc[k] += w[q] * vj[k];
    }
    for (int k = 0; k < D; ++k) vn[i * D + k] = acc[k] / sw[f];
  }
}

}  // namespace

void SpringMesh::spring_weights(const std::vector<double>& x, std::vector<double>* v) const {
  const double* vi = v ? v->data() : nullptr;
  double* vo = v ? vn_.data() : nullptr;
  const Adjacency a{free_.data(), long(free_.size()), nbr_ptr_.data(), nbr_.data(), edge_of_.data()};
  const long ne = long(edge_a_.size());
  if (dim_ == 2) {
    edge_stiffness_d<2>(ne, edge_a_.data(), edge_b_.data(), x.data(), k_.data(), threads());
    spring_weights_d<2>(a, max_degree_, x.data(), k_.data(), o_.linear_precision, w_.data(), sw_.data(), vi, vo, threads());
  } else {
    edge_stiffness_d<3>(ne, edge_a_.data(), edge_b_.data(), x.data(), k_.data(), threads());
    spring_weights_d<3>(a, max_degree_, x.data(), k_.data(), o_.linear_precision, w_.data(), sw_.data(), vi, vo, threads());
  }
  if (v) std::swap(*v, vn_);
}

void SpringMesh::sweep_with_weights(std::vector<double>& v) const {
  const Adjacency a{free_.data(), long(free_.size()), nbr_ptr_.data(), nbr_.data(), edge_of_.data()};
  if (dim_ == 2)
    sweep_d<2>(a, w_.data(), sw_.data(), v.data(), vn_.data(), threads());
  else
    sweep_d<3>(a, w_.data(), sw_.data(), v.data(), vn_.data(), threads());
  std::swap(v, vn_);
}

void SpringMesh::sweep(const std::vector<double>& x, std::vector<double>& v) const {
  vn_ = v;
  spring_weights(x, &v);
}

void SpringMesh::velocities(const std::vector<double>& x, std::span<const double> v_pres,
                            std::vector<double>& v) const {
  guess(v_pres, v);
  if (o_.sweeps == 0) return;
  vn_ = v;  // the prescribed entries, which no sweep changes
  spring_weights(x, &v);  // and the first sweep
  for (int s = 1; s < o_.sweeps; ++s) sweep_with_weights(v);
}

double SpringMesh::check_cells(const std::vector<double>& x, double t) const {
  // The smallest measure, NaN counting as smallest and ties going to the lower cell index, so
  // that the cell named does not depend on the thread count.
  auto before = [](double a, long ia, double b, long ib) {
    if (std::isnan(a) != std::isnan(b)) return std::isnan(a);
    return a < b || (!(a > b) && ia < ib);
  };
  const long nc = long(m_->num_cells());
  double vmin = std::numeric_limits<double>::infinity();
  long cmin = -1;
#pragma omp parallel num_threads(threads())
  {
    double vm = std::numeric_limits<double>::infinity();
    long cm = -1;
#pragma omp for schedule(static) nowait
    for (long c = 0; c < nc; ++c) {
      const double vol = cell_measure(*m_, x, std::size_t(c));
      if (cm < 0 || before(vol, c, vm, cm)) vm = vol, cm = c;
    }
#pragma omp critical
    if (cm >= 0 && (cmin < 0 || before(vm, cm, vmin, cmin))) vmin = vm, cmin = cm;
  }
  if (cmin >= 0 && !(vmin > degenerate_measure_)) {
    const int* n = m_->cell(std::size_t(cmin));
    std::string nodes;
    for (int a = 0; a <= dim_; ++a) nodes += (a ? ", " : "") + std::to_string(n[a]);
    throw RecoverableStateError("spring mesh: cell " + std::to_string(cmin) + " (nodes " + nodes + ") " +
                                (vmin < 0 ? "inverted" : "degenerate") + " at t = " + std::to_string(t) +
                                " (measure " + std::to_string(vmin) + ")");
  }
  return vmin;
}

}  // namespace dela::fem
